"""Checks the plans of the dialogues with unsaid holds (`make_corpus.py --unsaid-holds-out`), which
the models are fine-tuned on: an object held but unsaid is put down just before the step that
needs the empty hand, or after that step failed on it, with every put down accepted there; a
request that never needs the hand keeps it; and the dialogues they are first trained on hold
nothing unsaid.

    check_unsaid_holds.py --saycan build/default/service/saycan

Exits 0 when all hold, 1 naming the first that does not.
"""
import argparse
import json
import os
import random
import subprocess
import sys

from dialogues import Generator, Planner, Skills
from lexicon import Lexicon

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def check(ok, what):
    if not ok:
        print(f"check_unsaid_holds: {what}", file=sys.stderr)
        sys.exit(1)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--saycan", required=True)
    ap.add_argument("--scene", default=os.path.join(ROOT, "models/scenes/kitchen.json"))
    args = ap.parse_args()
    lexicon = Lexicon(args.scene)
    entries = json.loads(subprocess.run([args.saycan, "skills", "--json"], check=True, capture_output=True,
                                        text=True).stdout)["skills"]
    sk = Skills(entries, lexicon)
    every_put = frozenset(sk.put.values())

    bring_apple = [("bring", frozenset(["apple"]), "user", 1)]
    seen_failed = seen_at_once = False
    for seed in range(40):
        steps = Planner(lexicon, sk, random.Random(seed)).plan(bring_apple, None, "sponge")
        texts = [t for t, _, _ in steps]
        put = texts.index(sk.put["sponge"])
        check(steps[put][1] == every_put, "the unsaid put down does not accept every put down")
        check(texts[put + 1] == sk.pick["apple"], f"no pick right after the unsaid put down: {texts}")
        if steps[put - 1][2]:
            check(texts[put - 1] == sk.pick["apple"], f"the failed step is not the pick: {texts}")
            seen_failed = True
        else:
            check(texts[put - 1] == sk.find["apple"], f"the put down does not follow the find: {texts}")
            seen_at_once = True
    check(seen_failed and seen_at_once, "the put down is not both at once and after a failed pick")

    steps = Planner(lexicon, sk, random.Random(1)).plan([("open",)], None, "sponge")
    texts = [t for t, _, _ in steps]
    opened = [i for i, (t, _, failed) in enumerate(steps) if t == sk.open and not failed]
    check(opened == [texts.index(sk.put["sponge"]) + 1], f"the drawer is not opened with an empty hand: {texts}")
    steps = Planner(lexicon, sk, random.Random(1)).plan([("goto", "table")], None, "sponge")
    check([t for t, _, _ in steps] == [sk.go["table"], sk.done], "a request that needs no hand puts down")

    # A put down any of which is right, that frees the hand for the next step: only an unsaid
    # hold gives one (a request about "it" puts down where it is asked to).
    needs_hand = set(sk.pick.values()) | {sk.open, sk.close}
    for unsaid in (True, False):
        gen = Generator(lexicon, sk, 7, unsaid_holds=unsaid)
        held = 0
        for _ in range(3000):
            s = gen.sample()["steps"]
            held += any(a == every_put and s[i + 1][0] in needs_hand for i, (_, a, _) in enumerate(s[:-1]))
        check((held > 0) == unsaid, f"unsaid_holds={unsaid}: {held} of 3000 dialogues put down an unsaid object")
    print("check_unsaid_holds: ok")


if __name__ == "__main__":
    main()
