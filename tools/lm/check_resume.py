"""Checks that train.py resumes: a tiny training stopped by SIGTERM and continued with --resume
ends with the same weights and the same loss log as one run straight through, and a resume with
other settings or of no checkpoint is refused by name, and one of a finished training says so.
A fine-tuning (--init) starts from the checkpoint's weights and refuses one of another shape; stopped
and resumed it ends as one run straight through, and a resume from another --init is refused.

    check_resume.py            without GloVe vectors (train.py --no-glove): needs only the Debian
                               packages python3-torch, python3-numpy, python3-sentencepiece
    check_resume.py --glove    with the recipe's cached GloVe vectors, as make_model.sh trains

Exits 0 when all hold, 1 naming the first that does not, 77 (skipped) where the Debian packages
or, with --glove, the cached GloVe vectors (tools/lm/README.md) are missing.
"""
import argparse
import json
import os
import signal
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def check(ok, what):
    if not ok:
        print(f"check_resume: {what}", file=sys.stderr)
        sys.exit(1)


def corpus():
    """A few hundred dialogues of the corpus's form."""
    objects = ["apple", "orange", "lime", "sponge", "coke can", "pepsi can", "energy bar", "rice chips"]
    places = ["table", "far counter", "close counter", "trash can"]
    out = []
    for o in objects:
        for p in places:
            out.append(f"Human: put the {o} on the {p}\nRobot: 1. find a {o}, 2. pick up the {o}, "
                       f"3. go to the {p}, 4. put down the {o}, 5. done.\n")
            out.append(f"Scene: at the {p}, holding the {o}, drawer closed.\nHuman: give it to me\n"
                       f"Robot: 1. go to the user, 2. put down the {o}, 3. done.\n")
    return "\n".join(out * 4)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--glove", action="store_true", help="train with the cached GloVe vectors")
    args = ap.parse_args()
    try:
        import sentencepiece as spm
        import torch
        import material
    except ImportError as e:
        print(f"check_resume: skipped, {e.name} is not installed", file=sys.stderr)
        sys.exit(77)
    if args.glove and not os.path.exists(os.path.join(material.CACHE, "glove-100d.npy")):
        print(f"check_resume: skipped, no GloVe vectors in {material.CACHE}", file=sys.stderr)
        sys.exit(77)
    glove = [] if args.glove else ["--no-glove"]

    with tempfile.TemporaryDirectory() as tmp:
        path = lambda name: os.path.join(tmp, name)
        with open(path("corpus.txt"), "w") as f:
            f.write(corpus())
        spm.SentencePieceTrainer.train(input=path("corpus.txt"), model_prefix=path("tok"), vocab_size=400,
                                       model_type="bpe", byte_fallback=True, minloglevel=2)

        def train(name, *extra):
            return [sys.executable, os.path.join(HERE, "train.py"), "--corpus", path("corpus.txt"),
                    "--header", os.path.join(HERE, "header.txt"), "--tokenizer", path("tok.model"),
                    "--out", path(name + ".pt"), "--log", path(name + ".jsonl"), "--steps", "600",
                    "--n-embd", "32", "--n-layer", "1", "--n-head", "2", "--n-ff", "64", "--batch", "2",
                    "--n-ctx", "128", "--negatives", "32", "--full-positions", "16", "--threads", "1",
                    "--save-every", "100", *glove, *extra]

        def run(cmd):
            return subprocess.run(cmd, capture_output=True, text=True)

        def stop_and_resume(straight, stopped, *extra):
            """Trains `straight` through and `stopped` stopped by SIGTERM and resumed, alike;
            returns the step it stopped after."""
            r = run(train(straight, *extra))
            check(r.returncode == 0, f"the straight training {straight} failed: {r.stderr}")
            proc = subprocess.Popen(train(stopped, *extra), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                                    text=True)
            while not (os.path.exists(path(stopped + ".jsonl")) and os.path.getsize(path(stopped + ".jsonl")) > 0):
                check(proc.poll() is None, f"the training {stopped} ended before its first step")
                time.sleep(0.01)
            proc.send_signal(signal.SIGTERM)
            _, err = proc.communicate()
            check(proc.returncode == 1 and "continue with --resume" in err,
                  f"SIGTERM did not stop {stopped} with a checkpoint (exit {proc.returncode}): {err}")
            done = torch.load(path(stopped + ".pt"))["steps"]
            check(0 < done < 600, f"the stopped checkpoint holds {done} steps")
            r = run(train(stopped, *extra, "--resume", "--lr", "1e-3"))
            check(r.returncode != 0 and "was trained with other lr" in r.stderr,
                  f"a resume with another learning rate was not refused: {r.stderr}")
            resumed = run(train(stopped, *extra, "--resume"))
            check(resumed.returncode == 0 and f"resuming {path(stopped + '.pt')} at step {done + 1}/" in resumed.stdout,
                  f"--resume of {stopped} failed: {resumed.stdout}{resumed.stderr}")
            a, b = torch.load(path(straight + ".pt")), torch.load(path(stopped + ".pt"))
            check(b["steps"] == 600 and "resume" not in b, f"the resumed training {stopped} did not finish")
            check(all(torch.equal(a["state"][k], b["state"][k]) for k in a["state"]),
                  f"{stopped}, stopped at step {done} and resumed, has other weights than {straight}")
            strip = lambda name: [line.split('"seconds"')[0] for line in open(path(name + ".jsonl"))]
            check(strip(straight) == strip(stopped), f"the resumed loss log of {stopped} differs from {straight}'s")
            return done

        done = stop_and_resume("straight", "stopped")
        # The fine-tuning stage of make_model.sh resumes alike, and only from the same --init.
        tuned_done = stop_and_resume("tuned-straight", "tuned-stopped", "--init", path("straight.pt"))
        with open(path("other.pt"), "wb") as f:
            torch.save(torch.load(path("straight.pt")) | {"note": "another file"}, f)
        r = run(train("tuned-stopped", "--init", path("other.pt"), "--resume"))
        check(r.returncode != 0 and "was trained with other init" in r.stderr,
              f"a resume of a fine-tuning from another --init was not refused: {r.stderr}")

        r = run(train("straight", "--resume"))
        check(r.returncode == 0 and "has finished its 600 steps already" in r.stdout,
              f"a resume of a finished training did not say so: {r.stdout}{r.stderr}")
        r = run(train("nothing", "--resume"))
        check(r.returncode != 0 and "no checkpoint at" in r.stderr, f"a resume of no checkpoint: {r.stderr}")

        tuned = run(train("tuned", "--init", path("straight.pt"), "--steps", "20"))
        check(tuned.returncode == 0, f"the fine-tuning failed: {tuned.stderr}")
        first_loss = lambda name: json.loads(open(path(name + ".jsonl")).readline())["loss"]
        check(first_loss("tuned") < first_loss("straight") / 10,
              f"the fine-tuning did not start from the trained weights: first loss {first_loss('tuned')}, "
              f"{first_loss('straight')} from random ones")
        r = run(train("wide", "--init", path("straight.pt"), "--n-embd", "48"))
        check(r.returncode != 0 and "has the shape" in r.stderr, f"an --init of another shape: {r.stderr}")
    print(f"check_resume: stopped after step {done} (a fine-tuning after {tuned_done}) and resumed, the same "
          "weights and loss log as straight through")


if __name__ == "__main__":
    main()
