"""Checks that no line of a training corpus is a benchmark instruction: the corpus is in the
dialogue format (a line `Human: <instruction>` in each dialogue), and the instruction of a line is
compared with the benchmark's in normalised form (lower case, punctuation and whitespace folded).

    check_corpus_excludes.py --corpus FILE [--bench FILE ...]

Where check_contamination.py asks whether the generator's grammar could produce an instruction,
this reads what a corpus really holds: one given to train.py from anywhere, or one written after
the grammar changed. A benchmark instruction may still be a clause of a longer request (the
generator teaches the words of "pick up the apple" in "pick up the apple, then go to the table"),
so only whole instructions are compared. Exits 0 when clean, 1 naming each benchmark id found
(never its text, so that the failure does not spread the benchmark's phrasings), 2 on a corpus
that cannot be read or holds no `Human:` line.
"""
import argparse
import sys

from check_contamination import BENCH_FILES, benchmark_instructions
from grammar import normalise

PREFIX = "Human: "


def found_in(corpus, instructions):
    """The names of `instructions` ((name, text) pairs) that are the instruction of a Human line
    of `corpus`, and the number of Human lines read."""
    by_text = {}
    for name, text in instructions:
        by_text.setdefault(normalise(text), []).append(name)
    found, lines = set(), 0
    for line in corpus:
        if line.startswith(PREFIX):
            lines += 1
            found.update(by_text.get(normalise(line[len(PREFIX):]), ()))
    return found, lines


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--corpus", required=True)
    ap.add_argument("--bench", nargs="+", default=BENCH_FILES)
    args = ap.parse_args()

    instructions = benchmark_instructions(args.bench)
    if not instructions:
        print("check_corpus_excludes: no benchmark instruction in " + ", ".join(args.bench), file=sys.stderr)
        return 2
    try:
        with open(args.corpus, encoding="utf-8") as f:
            found, lines = found_in(f, instructions)
    except (OSError, UnicodeDecodeError) as e:
        print(f"check_corpus_excludes: {args.corpus}: cannot be read ({e})", file=sys.stderr)
        return 2
    if lines == 0:
        print(f"check_corpus_excludes: {args.corpus}: no line starts with {PREFIX!r}: not a dialogue corpus", file=sys.stderr)
        return 2
    for name in sorted(found):
        print(f"check_corpus_excludes: {args.corpus} holds the benchmark instruction {name}", file=sys.stderr)
    print(f"check_corpus_excludes: {lines} instructions of the corpus, {len(instructions)} of the benchmark, "
          f"{len(found)} found")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
