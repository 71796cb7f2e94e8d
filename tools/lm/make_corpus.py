"""Writes the training dialogues and the held-out evaluation set.

    make_corpus.py --skills skills.json --out corpus.txt --dialogues N --seed S
                   [--unsaid-holds-out corpus-unsaid.txt]
                   [--heldout bench/lm_heldout.jsonl --heldout-seed S2 --heldout-per-family K]

corpus.txt holds the dialogues in the prompt's format, one blank line after each. The held-out
set is drawn from another seed, without any instruction the corpus holds; one JSON object a
line: {"family", "instruction", "plan": [skill texts, "done" last], "failed": [indices of
steps shown as failed], "accept": [for each step, every skill that is as right there],
"initial": {"robot_at", "holding", "drawer", "objects"}} ("initial" only where the dialogue
has a Scene line). --unsaid-holds-out also writes, from the same seed, the dialogues of the variant
where the robot may hold something unsaid (tools/lm/README.md), which the models are fine-tuned
on; the held-out set then leaves out the instructions of both corpora.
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
    ap.add_argument("--unsaid-holds-out",
                    help="also write the dialogues where one without a Scene line may hold an object it "
                         "does not say")
    ap.add_argument("--heldout")
    ap.add_argument("--heldout-seed", type=int, default=1001)
    ap.add_argument("--heldout-per-family", type=int, default=60)
    args = ap.parse_args()

    lexicon, skills = load(args.scene, args.skills)
    corpora = [(args.out, False)] + ([(args.unsaid_holds_out, True)] if args.unsaid_holds_out else [])
    seen = set()
    for path, unsaid_holds in corpora:
        gen = Generator(lexicon, skills, args.seed, unsaid_holds)
        distinct = set()
        with open(path, "w") as f:
            for _ in range(args.dialogues):
                d = gen.sample()
                distinct.add(d["instruction"].lower())
                f.write(render(d) + "\n")
        seen |= distinct
        print(f"corpus: {args.dialogues} dialogues, {len(distinct)} distinct instructions -> {path}", flush=True)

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
