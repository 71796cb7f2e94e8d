"""Writes the training dialogues and the held-out evaluation set.

    make_corpus.py --skills skills.json [--out corpus.txt] [--unsaid-holds-out corpus-unsaid.txt]
                   [--people-out corpus-people.txt] [--narrowing-out corpus-narrowing.txt]
                   [--dialogues N --seed S]
                   [--heldout bench/lm_heldout.jsonl --heldout-seed S2 --heldout-per-family K]

Each corpus holds dialogues in the prompt's format, one blank line after each, all from the
same seed:
- --out: the grammar's requests;
- --unsaid-holds-out: the same, where the robot may hold something unsaid (tools/lm/README.md);
- --people-out: people's requests (people.py) beside the grammar's, with unsaid holds: the
  corpus the model is trained on first;
- --narrowing-out: those with requests that narrow a kind down (narrowing.py) as well: the
  corpus the model is fine-tuned on last.

The held-out set is drawn from another seed, without any instruction of a corpus written; one
JSON object a line: {"family", "instruction", "plan": [skill texts, "done" last], "failed":
[indices of steps shown as failed], "accept": [for each step, every skill that is as right
there], "initial": {"robot_at", "holding", "drawer", "objects"}} ("initial" only where the
dialogue has a Scene line). No corpus holds an instruction of a benchmark file (bench/*.jsonl).
Both compare normalised text (case, punctuation and white space folded).
"""
import argparse
import json
import os
import re

from check_contamination import BENCH_FILES
from dialogues import FAMILIES, Generator, Skills, render
from lexicon import Lexicon

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def load(scene, skills_path):
    lexicon = Lexicon(scene)
    with open(skills_path) as f:
        skills = Skills(json.load(f)["skills"], lexicon)
    return lexicon, skills


def normalised(text):
    """Text as compared for sameness: lower case, no punctuation, single spaces."""
    return " ".join(re.sub(r"[^\w\s'-]|(?<!\w)['-]|['-](?!\w)", " ", text.lower()).split())


# The benchmark files no dialogue may hold an instruction of: the test sets and the development
# sets, the same files the check that reads the corpus names (check_corpus_excludes.py).
EXCLUDED = tuple(BENCH_FILES)


def benchmark_instructions(paths):
    out = set()
    for path in paths:
        with open(os.path.join(ROOT, path)) as f:
            out.update(normalised(json.loads(line)["instruction"]) for line in f if line.strip())
    return out


def heldout_entry(d):
    entry = {"family": d["family"], "instruction": d["instruction"],
             "plan": [t for t, _, _ in d["steps"]],
             "failed": [i for i, (_, _, f) in enumerate(d["steps"]) if f],
             "accept": [sorted(a) for _, a, _ in d["steps"]]}
    if d["scene"] is not None:
        entry["initial"] = d["scene"]
    return entry


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scene", default=os.path.join(ROOT, "models/scenes/kitchen.json"))
    ap.add_argument("--skills", required=True, help="output of `saycan skills --json`")
    ap.add_argument("--out", help="write the dialogues of the grammar's requests")
    ap.add_argument("--dialogues", type=int, default=150000)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--unsaid-holds-out",
                    help="also write the dialogues where one without a Scene line may hold an object it "
                         "does not say")
    ap.add_argument("--people-out",
                    help="also write the dialogues of people's requests beside the grammar's, with unsaid holds")
    ap.add_argument("--narrowing-out",
                    help="also write the people's dialogues with requests that narrow a kind down (needs --people-out)")
    ap.add_argument("--exclude", nargs="*", default=list(EXCLUDED),
                    help="benchmark files whose instructions no dialogue may be (relative to the repository)")
    ap.add_argument("--heldout")
    ap.add_argument("--heldout-seed", type=int, default=1001)
    ap.add_argument("--heldout-per-family", type=int, default=60)
    args = ap.parse_args()
    if args.narrowing_out and not args.people_out:
        ap.error("--narrowing-out needs --people-out")
    if not (args.out or args.unsaid_holds_out or args.people_out):
        ap.error("nothing to write: give --out, --unsaid-holds-out or --people-out")

    lexicon, skills = load(args.scene, args.skills)
    corpora = ([(args.out, False, False, False)] if args.out else []) \
        + ([(args.unsaid_holds_out, True, False, False)] if args.unsaid_holds_out else []) \
        + ([(args.people_out, True, True, False)] if args.people_out else []) \
        + ([(args.narrowing_out, True, True, True)] if args.narrowing_out else [])
    benchmark = benchmark_instructions(args.exclude)
    seen = set()
    for path, unsaid_holds, people, narrowing in corpora:
        gen = Generator(lexicon, skills, args.seed, unsaid_holds, people, narrowing)
        distinct, dropped = set(), 0
        with open(path, "w") as f:
            for _ in range(args.dialogues):
                d = gen.sample()
                key = normalised(d["instruction"])
                if key in benchmark:
                    dropped += 1
                    continue
                distinct.add(key)
                f.write(render(d) + "\n")
        seen |= distinct
        print(f"corpus: {args.dialogues - dropped} dialogues, {len(distinct)} distinct instructions -> {path} "
              f"({dropped} dropped: a benchmark instruction)", flush=True)

    if args.heldout:
        held = Generator(lexicon, skills, args.heldout_seed, people=bool(args.people_out),
                         narrowing=bool(args.narrowing_out))
        rows = []
        for family in FAMILIES + (("people",) if args.people_out else ()) + (("narrowing",) if args.narrowing_out else ()):
            taken = set()
            while len(taken) < args.heldout_per_family:
                d = held.sample(family)
                key = normalised(d["instruction"])
                # A skill the list lacks is no candidate there, so no model could rank it first.
                invented = any(t not in skills.texts for t, _, _ in d["steps"])
                if key in seen or key in taken or key in benchmark or invented:
                    continue
                taken.add(key)
                rows.append(heldout_entry(d))
        with open(args.heldout, "w") as f:
            for r in rows:
                f.write(json.dumps(r) + "\n")
        print(f"held-out: {len(rows)} instructions (seed {args.heldout_seed}) -> {args.heldout}", flush=True)


if __name__ == "__main__":
    main()
