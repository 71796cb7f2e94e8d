"""Checks that models were made by today's dialogue generator: the digest a model file records
(saycan.generator_digest, written by export_gguf.py) must be that of the generator as it is now
(generator_digest.py). A model made before the generator changed was trained on other dialogues
and must be rebuilt.

    check_generator_digest.py MODEL.gguf...

Exits 0 when every model matches, 1 naming each model whose digest differs or that cannot be
read, 77 (skipped) when none differs but some model records no digest (it was made before
models recorded one).
"""
import sys

from generator_digest import generator_digest
from gguf_reader import GgufError, read_metadata

KEY = "saycan.generator_digest"
SKIPPED = 77


def main():
    if len(sys.argv) < 2 or sys.argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        sys.exit(0 if len(sys.argv) > 1 else 2)
    today = generator_digest()
    broken, differ, unrecorded = [], [], []
    for path in sys.argv[1:]:
        try:
            recorded = read_metadata(path).get(KEY)
        except (GgufError, OSError) as e:
            broken.append(f"cannot read the metadata of {path}: {e}")
            continue
        if recorded is None:
            unrecorded.append(f"{path}: records no generator digest ({KEY}); it predates them")
        elif recorded != today:
            differ.append(f"{path}: made by another dialogue generator ({KEY} {recorded}, today's {today})")
    for line in broken + differ + unrecorded:
        print(f"check_generator_digest: {line}", file=sys.stderr)
    if differ or unrecorded:
        print("check_generator_digest: rebuild the model with tools/lm/make_model.sh "
              "(tools/lm/README.md)", file=sys.stderr)
    if broken or differ:
        sys.exit(1)
    if unrecorded:
        sys.exit(SKIPPED)
    print(f"check_generator_digest: {len(sys.argv) - 1} model(s) made by today's generator ({today})")


if __name__ == "__main__":
    main()
