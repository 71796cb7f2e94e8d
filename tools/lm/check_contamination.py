"""Checks that no benchmark instruction is in the LM's training data, word for word or as an
instance of one of the generator's templates: each family's phrase grammar compiles to a
regular expression over normalised text (lower case, punctuation dropped), and no instruction
of the benchmark files, nor of the prompt header, may match any of them. It also checks that the
expressions do describe the generator, on a sample of its instructions.

    check_contamination.py [--bench FILE ...] [--header tools/lm/header.txt]

Exits 0 when clean, 1 naming each benchmark id and the family whose grammar produces it, 77
when no benchmark file exists yet. Reports ids, not the instructions: the generator's authors
keep their templates apart from the benchmark's phrasings by never reading them.
"""
import argparse
import json
import os
import random
import re
import sys

from dialogues import FAMILIES, RESERVED_FILE, Phrases, load_reserved
from grammar import node_sizes, normalise, parses
from lexicon import Lexicon

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
# Every benchmark of instructions the LM must never have trained on.
BENCH_FILES = [os.path.join(ROOT, "bench", f) for f in (
    "instructions.jsonl", "paraphrases.jsonl", "wild.jsonl", "people_dev.jsonl", "people_classes_dev.jsonl",
    "people_wide_dev.jsonl")]


def benchmark_instructions(paths):
    out = []
    for path in paths:
        if not os.path.exists(path):
            continue
        with open(path) as f:
            for n, line in enumerate(f, 1):
                if line.strip():
                    entry = json.loads(line)
                    out.append((f"{os.path.basename(path)}:{n} ({entry.get('id', '?')})", entry["instruction"]))
    return out


def update(lexicon, instructions):
    """Reserves template phrases until no benchmark instruction is an instance of the grammar:
    each round takes out, of the phrases the parses of the instructions still matched use,
    one from the node written with the most phrases, the most used first (never the last
    phrase of its node). Writes RESERVED_FILE; prints only counts."""
    reserved = set(load_reserved())
    while True:
        phrases = Phrases(lexicon, sorted(reserved))
        counts, matched = {}, 0
        for _, text in instructions:
            found = [u for f in FAMILIES for u in parses(phrases.top[f], text)]
            if found:
                matched += 1
            for u in found:
                for leaf in u:
                    counts[leaf] = counts.get(leaf, 0) + 1
        if not matched:
            break
        for leaf, _ in sorted(counts.items(), key=lambda kv: (-node_sizes.get(kv[0][0], 0), -kv[1], kv[0])):
            try:
                Phrases(lexicon, sorted(reserved | {leaf}))
            except ValueError:
                continue  # the last phrase of its node
            reserved.add(leaf)
            break
        else:
            raise SystemExit("check_contamination: cannot take the benchmark out of the grammar")
        print(f"check_contamination: {matched} instructions still matched, {len(reserved)} phrases reserved", flush=True)
    with open(RESERVED_FILE, "w") as f:
        json.dump({"about": "template phrases the LM generator leaves out because benchmark "
                            "instructions are instances of templates using them; written by "
                            "check_contamination.py --update",
                   "reserved": sorted(reserved)}, f, indent=0)
        f.write("\n")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--scene", default=os.path.join(ROOT, "models/scenes/kitchen.json"))
    ap.add_argument("--bench", nargs="*", default=BENCH_FILES)
    ap.add_argument("--header", default=os.path.join(os.path.dirname(__file__), "header.txt"))
    ap.add_argument("--samples", type=int, default=3000)
    ap.add_argument("--update", action="store_true", help=f"reserve template phrases ({os.path.basename(RESERVED_FILE)})")
    args = ap.parse_args()

    lexicon = Lexicon(args.scene)
    instructions = benchmark_instructions(args.bench)
    if args.update:
        update(lexicon, instructions)
    phrases = Phrases(lexicon)
    grammars = {f: re.compile(phrases.top[f].regex()) for f in FAMILIES}

    rng = random.Random(7)
    for i in range(args.samples):
        family = FAMILIES[i % len(FAMILIES)]
        text, _ = phrases.instruction(family, rng)
        if not grammars[family].fullmatch(normalise(text)):
            print(f"check_contamination: the {family} grammar does not describe its own instruction "
                  f"{text!r}", file=sys.stderr)
            return 1

    if not instructions:
        print("check_contamination: no benchmark file yet; skipped")
        return 77
    with open(args.header) as f:
        header = {normalise(l[len("Human: "):]) for l in f if l.startswith("Human: ")}
    problems = []
    for name, text in instructions:
        hits = [fam for fam, g in grammars.items() if g.fullmatch(normalise(text))]
        if hits:
            problems.append(f"{name} is an instance of the {', '.join(hits)} grammar")
        if normalise(text) in header:
            problems.append(f"{name} is an instruction of the prompt header")
    for p in problems:
        print("check_contamination: " + p, file=sys.stderr)
    print(f"check_contamination: {len(instructions)} benchmark instructions, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
