"""Checks the plans of the dialogues with unsaid holds (`make_corpus.py --unsaid-holds-out`), which
the models are fine-tuned on: an object held but unsaid is put down just before the step that
needs the empty hand, or after that step failed on it, with every put down accepted there; a
request that never needs the hand keeps it; and the dialogues they are first trained on hold
nothing unsaid.

    check_unsaid_holds.py --saycan build/default/service/saycan

Exits 0 when all hold, 1 naming the first that does not.
"""
import random
from dialogues import Generator, Planner
from check_support import checker, kitchen

check = checker("check_unsaid_holds")


def main():
    lexicon, sk = kitchen(__doc__)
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
