"""Checks what a model file records of how it was made, and the parts that read it back:
generator_digest.py covers every module make_corpus.py imports from its folder (through other
modules too) and the data files there, and no other file; gguf_reader.py reads back what
gguf_writer.py writes, of every value type, and refuses truncated and corrupt files with
GgufError; export_gguf.py records the generator's digest and the corpus's, with --base the
corpus digest of the model a fine-tuning started from, and refuses a corpus the checkpoint was
not trained on and a base that records no corpus; check_generator_digest.py passes a model of today's
generator, fails one of another naming it, and skips one that records none.

    check_provenance.py

Exits 0 when all hold, 1 naming the first that does not, 77 (skipped) without the Debian
packages python3-numpy, python3-torch and python3-sentencepiece.
"""
import hashlib
import os
import struct
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SKIPPED = 77


def check(ok, what):
    if not ok:
        print(f"check_provenance: {what}", file=sys.stderr)
        sys.exit(1)


def write(path, text):
    with open(path, "w") as f:
        f.write(text)


def check_digest_coverage(tmp):
    from generator_digest import generator_digest, generator_files

    folder = os.path.join(tmp, "generator")
    os.mkdir(folder)
    files = {"make_corpus.py": "import json\nfrom a import f\n",
             "a.py": "def f():\n    import b.inner\n",
             "b.py": "X = 1\n",
             "unused.py": "Y = 2\n",
             "phrases.json": "{}\n",
             "notes.md": "not data\n"}
    for name, text in files.items():
        write(os.path.join(folder, name), text)
    covered = generator_files(folder)
    check(covered == ["a.py", "b.py", "make_corpus.py", "phrases.json"],
          f"the digest covers {covered}, not make_corpus.py, what it imports and the data files")
    before = generator_digest(folder)
    write(os.path.join(folder, "unused.py"), "Y = 3\n")
    write(os.path.join(folder, "notes.md"), "other notes\n")
    check(generator_digest(folder) == before, "a file the generator does not read changed the digest")
    write(os.path.join(folder, "b.py"), "X = 2\n")
    changed = generator_digest(folder)
    check(changed != before, "a module imported inside a function of an imported module is not covered")
    os.rename(os.path.join(folder, "phrases.json"), os.path.join(folder, "other.json"))
    check(generator_digest(folder) != changed, "renaming a data file left the digest as it was")

    real = generator_files()
    for name in ("make_corpus.py", "dialogues.py", "grammar.py", "lexicon.py", "wordnet.py",
                 "benchmark_phrasings.json", "header.txt"):
        check(name in real, f"the generator's digest does not cover tools/lm/{name}")
    check("train.py" not in real, "the generator's digest covers train.py, which make_corpus.py does not import")


def check_reader(tmp):
    import numpy as np

    import gguf_writer as g
    from gguf_reader import GgufError, read_metadata

    values = {"u8": g.Value(g.UINT8, 200), "i8": g.Value(g.INT8, -100), "u16": g.Value(g.UINT16, 60000),
              "i16": g.Value(g.INT16, -30000), "u32": g.Value(g.UINT32, 4000000000),
              "i32": g.Value(g.INT32, -2000000000), "f32": g.Value(g.FLOAT32, 0.5), "bool": g.Value(g.BOOL, True),
              "text": g.Value(g.STRING, "caf\u00e9 \u2581word"), "u64": g.Value(g.UINT64, 2 ** 63 + 5),
              "i64": g.Value(g.INT64, -2 ** 62), "f64": g.Value(g.FLOAT64, -1.25),
              "texts": g.Value(g.ARRAY, ["a", "", "bc"], g.STRING), "ints": g.Value(g.ARRAY, [1, -2, 3], g.INT32),
              "floats": g.Value(g.ARRAY, [0.25, -4.0], g.FLOAT32), "empty": g.Value(g.ARRAY, [], g.UINT8)}
    path = os.path.join(tmp, "every_type.gguf")
    g.write(path, values, [("t", np.arange(6, dtype=np.float32).reshape(2, 3), g.F32)])
    metadata = read_metadata(path)
    expected = {k: v.value for k, v in values.items()} | {"general.alignment": g.ALIGNMENT}
    check(metadata == expected, f"the reader read {metadata}, not what was written {expected}")

    with open(path, "rb") as f:
        whole = f.read()
    end_of_metadata = whole.index(b"\x01\x00\x00\x00\x00\x00\x00\x00t")  # the tensor info's name
    cut = os.path.join(tmp, "cut.gguf")
    for n in range(end_of_metadata):
        with open(cut, "wb") as f:
            f.write(whole[:n])
        try:
            read_metadata(cut)
            check(False, f"a file cut after {n} bytes was read")
        except GgufError as e:
            check(str(e).startswith(cut + ": "), f"the refusal of a cut file does not name it: {e}")

    def refusal(data):
        with open(cut, "wb") as f:
            f.write(data)
        try:
            read_metadata(cut)
        except GgufError as e:
            return str(e)
        return "read"

    check("not a GGUF file" in refusal(b"GGUX" + whole[4:]), "a wrong magic was not refused")
    check("unsupported GGUF version 1" in refusal(whole[:4] + struct.pack("<I", 1) + whole[8:]),
          "GGUF version 1 was not refused")
    huge = whole[:16] + struct.pack("<Q", 2 ** 62) + whole[24:]
    check("metadata entries cannot fit" in refusal(huge), f"a huge metadata count: {refusal(huge)}")
    at = whole.index(b"texts") + len(b"texts") + 4  # past the key and the value type: the element type
    huge = whole[:at] + struct.pack("<IQ", g.STRING, 2 ** 60) + whole[at + 12:]
    check("elements cannot fit" in refusal(huge), f"a huge array length: {refusal(huge)}")
    at = whole.index(b"caf\xc3\xa9")
    check("is not UTF-8" in refusal(whole[:at] + b"\xff" + whole[at + 1:]), "a string that is not UTF-8")
    check("unknown value type 13" in refusal(whole[:whole.index(b"u8") + 2] + struct.pack("<I", 13) +
                                             whole[whole.index(b"u8") + 6:]), "an unknown value type")


def check_export_and_digest_check(tmp):
    import sentencepiece as spm

    from generator_digest import generator_digest
    from gguf_reader import read_metadata

    path = lambda name: os.path.join(tmp, name)
    dialogue = ("Human: put the {o} on the table\nRobot: 1. find a {o}, 2. pick up the {o}, 3. go to the table, "
                "4. put down the {o}, 5. done.\n")
    write(path("corpus.txt"), "\n".join(dialogue.format(o=o) for o in ["apple", "lime", "sponge", "orange"] * 20))
    write(path("other.txt"), dialogue.format(o="apple"))
    spm.SentencePieceTrainer.train(input=path("corpus.txt"), model_prefix=path("tok"), vocab_size=300,
                                   model_type="bpe", byte_fallback=True, minloglevel=2)
    run = lambda *cmd: subprocess.run([sys.executable, *cmd], capture_output=True, text=True)
    trained = run(os.path.join(HERE, "train.py"), "--corpus", path("corpus.txt"), "--header",
                  os.path.join(HERE, "header.txt"), "--tokenizer", path("tok.model"), "--out", path("m.pt"),
                  "--log", path("m.jsonl"), "--steps", "2", "--n-embd", "32", "--n-layer", "1", "--n-head", "2",
                  "--n-ff", "64", "--batch", "2", "--n-ctx", "128", "--negatives", "32", "--full-positions", "16",
                  "--threads", "1", "--no-glove")
    check(trained.returncode == 0, f"the tiny training failed: {trained.stderr}")
    export = lambda out, *extra: run(os.path.join(HERE, "export_gguf.py"), "--checkpoint", path("m.pt"),
                                     "--tokenizer", path("tok.model"), "--out", path(out), *extra)
    r = export("m.gguf", "--corpus", path("corpus.txt"))
    check(r.returncode == 0, f"the export failed: {r.stderr}")
    metadata = read_metadata(path("m.gguf"))
    with open(path("corpus.txt"), "rb") as f:
        corpus_digest = hashlib.sha256(f.read()).hexdigest()
    check(metadata.get("saycan.generator_digest") == generator_digest(),
          f"the export recorded the generator digest {metadata.get('saycan.generator_digest')}")
    check(metadata.get("saycan.corpus_digest") == corpus_digest,
          f"the export recorded the corpus digest {metadata.get('saycan.corpus_digest')}, not {corpus_digest}")
    r = export("bare.gguf")
    check(r.returncode == 0 and "saycan.corpus_digest" not in read_metadata(path("bare.gguf"))
          and read_metadata(path("bare.gguf")).get("saycan.generator_digest") == generator_digest(),
          f"an export without --corpus: {r.stderr}")
    r = export("tuned.gguf", "--corpus", path("corpus.txt"), "--base", path("m.gguf"))
    check(r.returncode == 0 and read_metadata(path("tuned.gguf")).get("saycan.base_corpus_digest") == corpus_digest,
          f"an export with --base did not record the base's corpus: {r.stderr}")
    r = export("unbased.gguf", "--base", path("bare.gguf"))
    check(r.returncode != 0 and "records no corpus digest" in r.stderr and not os.path.exists(path("unbased.gguf")),
          f"a base without a corpus digest was not refused: {r.stderr}")
    r = export("wrong.gguf", "--corpus", path("other.txt"))
    check(r.returncode != 0 and "is not the corpus the checkpoint was trained on" in r.stderr
          and not os.path.exists(path("wrong.gguf")), f"an export with another corpus was not refused: {r.stderr}")

    # The same model with the digest of another generator, and with none.
    import gguf_writer as g
    stale, unrecorded = path("stale.gguf"), path("unrecorded.gguf")
    g.write(stale, {"saycan.generator_digest": g.Value(g.STRING, "0" * 64)}, [])
    g.write(unrecorded, {"general.name": g.Value(g.STRING, "old")}, [])
    digest_check = lambda *models: run(os.path.join(HERE, "check_generator_digest.py"), *models)
    r = digest_check(path("m.gguf"), path("bare.gguf"))
    check(r.returncode == 0, f"a model of today's generator did not pass: {r.stderr}")
    r = digest_check(path("m.gguf"), stale)
    check(r.returncode == 1 and stale in r.stderr and "tools/lm/make_model.sh" in r.stderr,
          f"a model of another generator did not fail naming it (exit {r.returncode}): {r.stderr}")
    r = digest_check(unrecorded, path("m.gguf"))
    check(r.returncode == SKIPPED and unrecorded in r.stderr,
          f"a model that records no digest was not skipped (exit {r.returncode}): {r.stderr}")
    r = digest_check(unrecorded, stale)
    check(r.returncode == 1, f"a model of another generator beside one without a digest: exit {r.returncode}")
    r = digest_check(path("tok.model"))
    check(r.returncode == 1 and "not a GGUF file" in r.stderr, f"a file that is not GGUF: {r.stderr}")


def main():
    try:
        import numpy  # noqa: F401
        import sentencepiece  # noqa: F401
        import torch  # noqa: F401
    except ImportError as e:
        print(f"check_provenance: skipped, {e.name} is not installed", file=sys.stderr)
        sys.exit(SKIPPED)
    with tempfile.TemporaryDirectory() as tmp:
        check_digest_coverage(tmp)
        check_reader(tmp)
        check_export_and_digest_check(tmp)
    print("check_provenance: the digest covers the generator, the reader reads the writer and refuses bad files, "
          "export and check_generator_digest agree")


if __name__ == "__main__":
    main()
