"""Writes the training dialogues and the held-out evaluation set.

    make_corpus.py --skills skills.json --out corpus.txt --dialogues N --seed S [--unsaid-holds]
                   [--heldout bench/lm_heldout.jsonl --heldout-seed S2 --heldout-per-family K]

corpus.txt holds the dialogues in the prompt's format, one blank line after each. The held-out
set is drawn from another seed, without any instruction the corpus holds; one JSON object a
line: {"family", "instruction", "plan": [skill texts, "done" last], "failed": [indices of
steps shown as failed], "accept": [for each step, every skill that is as right there],
"initial": {"robot_at", "holding", "drawer", "objects"}} ("initial" only where the dialogue
has a Scene line). --unsaid-holds writes the training dialogues of the variant where the robot
may hold something unsaid (tools/lm/README.md); the held-out set is drawn without it, leaving
out the instructions of the corpus written.
"""
import argparse
import json
import os

from dialogues import FAMILIES, Generator, Skills, render
from lexicon import Lexicon

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def load(scene, skills_path):
    lexicon = Lexicon(scene)
    with open(skills_path) as f:
        skills = Skills(json.load(f)["skills"], lexicon)
    return lexicon, skills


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
    ap.add_argument("--out", required=True)
    ap.add_argument("--dialogues", type=int, default=150000)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--unsaid-holds", action="store_true",
                    help="dialogues without a Scene line may hold an object they do not say")
    ap.add_argument("--heldout")
    ap.add_argument("--heldout-seed", type=int, default=1001)
    ap.add_argument("--heldout-per-family", type=int, default=60)
    args = ap.parse_args()

    lexicon, skills = load(args.scene, args.skills)
    gen = Generator(lexicon, skills, args.seed, args.unsaid_holds)
    seen = set()
    with open(args.out, "w") as f:
        for _ in range(args.dialogues):
            d = gen.sample()
            seen.add(d["instruction"].lower())
            f.write(render(d) + "\n")
    print(f"corpus: {args.dialogues} dialogues, {len(seen)} distinct instructions -> {args.out}", flush=True)

    if args.heldout:
        held = Generator(lexicon, skills, args.heldout_seed)
        rows = []
        for family in FAMILIES:
            taken = set()
            while len(taken) < args.heldout_per_family:
                d = held.sample(family)
                key = d["instruction"].lower()
                if key in seen or key in taken:
                    continue
                taken.add(key)
                rows.append(heldout_entry(d))
        with open(args.heldout, "w") as f:
            for r in rows:
                f.write(json.dumps(r) + "\n")
        print(f"held-out: {len(rows)} instructions (seed {args.heldout_seed}) -> {args.heldout}", flush=True)


if __name__ == "__main__":
    main()
