"""Checks the dialogues of people's requests (people.py, `make_corpus.py --people-out`): what each
kind of request means is what its plan does, and what must stay out of the words stays out.

    check_people.py --saycan build/default/service/saycan

- an exclusion never brings what it excludes, whether it names an object, a kind or a trait
  ruled out (narrowing.py); a request for every member of a set brings each once, for every
  member but one each of the rest once, for a number of a kind that many; a place cleared but
  for one object never moves it; a request that says where a thing stands goes there and picks it with every pick of the
  set accepted; clearing a place returns to it before "done";
- a skill the kitchen lacks is the only step of its request, its text never shares a verb with
  the skills plugged in to measure the model (people.HELD_OUT_SKILL_VERBS);
- no reserved word appears, every step is a skill of the list or an invented one, no plan is
  longer than the step limit, and mistyping changes at most two words of a request, nearly
  always one.

Exits 0 when all hold, 1 naming the first that does not.
"""
import random
import re

from dialogues import MAX_STEPS_PEOPLE, Generator
from lexicon import RESERVED
from narrowing import Narrowing
from people import HELD_OUT_SKILL_VERBS, INVENTED_SKILLS, People, misspell
from check_support import checker, kitchen

check = checker("check_people")


def said(phrase, text):
    return re.search(r"(?<![\w-])" + re.escape(phrase) + r"(?![\w-])", text) is not None


def check_narrowing(people, rng):
    n = Narrowing(people)
    ruled = n.ruled
    for _ in range(600):
        for kind in ("except_named", "every_except"):
            text, goals, _ = getattr(n, "_" + kind)(rng)
            check(goals[0][1], f"'{text}' leaves nothing to bring")
            for o in goals[0][1]:
                for name in people.k.names(o, brands_and_looks=True):
                    for cue in ("not", "except", "apart from", "but", "other than", "besides", "isn't", "no"):
                        check(not said(f"{cue} the {name}", text) and not said(f"{cue} {name}", text),
                              f"'{text}' brings the {o} it excludes")
            if kind == "every_except":
                rest = goals[0][1]
                check(goals[0][3] == len(rest) and any(len(m) == len(rest) + 1 and rest < m for _, _, m in n.kinds),
                      f"'{text}' does not bring each of the rest once: {goals}")
        text, goals, _ = n._ruled_out(rng)
        for o in goals[0][1]:
            for trait in set(people.k.obj[o]["traits"]) & set(ruled):
                for adj in ruled[trait]["adjectives"]:
                    check(not any(said(f"{cue} {adj}", text) for cue in ("nothing", "isn't", "not", "non-")),
                          f"'{text}' brings the {o}, which is {adj}")
                for noun in ruled[trait]["nouns"]:
                    check(not any(said(f"{cue} {noun}", text) for cue in ("without", "no", "with no")),
                          f"'{text}' brings the {o}, which has {noun}")
        text, goals, _ = n._some_of(rng)
        check(2 <= goals[0][3] <= len(goals[0][1]), f"'{text}' asks for more than the kind has: {goals}")
        text, goals, _ = n._clear_except(rng)
        kept = people.k.all - goals[0][2]
        kept_names = people.k.names(next(iter(kept)), brands_and_looks=True) if len(kept) == 1 else []
        check(any(said(name, text) for name in kept_names),
              f"'{text}' does not keep the object it names: {goals}")


def main():
    lexicon, sk = kitchen(__doc__)
    people = People(lexicon)
    rng = random.Random(5)

    # What each kind means, on the goals it writes.
    for _ in range(400):
        text, goals, _ = people._exclude(rng)
        check(goals[0][0] == "bring" and goals[0][1], f"an exclusion with nothing left: '{text}'")
        for o in goals[0][1]:
            for name in people.k.names(o):
                check(f"not the {name}," not in text and f"except the {name}" not in text,
                      f"'{text}' brings the {o} it excludes")
        text, goals, _ = people._every(rng)
        check(goals[0][3] == len(goals[0][1]) >= 2, f"'{text}' does not bring every member: {goals}")

    check_narrowing(people, rng)

    gen = Generator(lexicon, sk, 3, unsaid_holds=True, people=True, narrowing=True)
    known = set(sk.texts)
    counts = {}
    for i in range(8000):
        d = gen.sample("people" if i % 4 else "narrowing")
        texts = [t for t, _, _ in d["steps"]]
        words = set(d["instruction"].lower().replace(",", " ").split())
        check(not words & RESERVED, f"a reserved word in '{d['instruction']}'")
        check(len(texts) <= MAX_STEPS_PEOPLE, f"{len(texts)} steps for '{d['instruction']}'")
        check(texts[-1] == sk.done, f"'{d['instruction']}' does not end with done")
        for t, accept, _ in d["steps"]:
            if t not in known:
                check(not set(t.split()) & HELD_OUT_SKILL_VERBS, f"an invented skill '{t}' uses a held-out verb")
                check(any(t.split()[0] == v.split()[0] for v, _ in INVENTED_SKILLS), f"an unknown step '{t}'")
                counts["invented"] = counts.get("invented", 0) + 1
            if t in sk.pick.values() and len(accept) > 1:
                counts["picks accepting a set"] = counts.get("picks accepting a set", 0) + 1
                check(all(a in sk.pick.values() for a in accept), f"a pick accepts other skills: {sorted(accept)}")
    for kind in ("invented", "picks accepting a set"):
        check(counts.get(kind, 0) > 50, f"too few dialogues with {kind}: {counts.get(kind, 0)}")

    # A place said: the plan goes there first and picks right there.
    planner = gen.planner
    drinks = people.k.in_category("drink")
    steps = planner.plan([("take_from", drinks, "far counter", "user")], {"robot_at": "table", "holding": None,
                                                                        "drawer": "closed", "objects": {}})
    texts = [t for t, _, _ in steps]
    check(texts[0] == sk.go["far counter"] and texts[1] in sk.pick.values(), f"taking from a place: {texts}")
    check(steps[1][1] == frozenset(sk.pick[o] for o in drinks), "the pick there does not accept every drink")
    steps = planner.plan([("clear", "table", people.k.all, "trash can", 2)], None)
    texts = [t for t, _, _ in steps]
    check(texts[-2:] == [sk.go["table"], sk.done] and texts.count(sk.go["trash can"]) == 2,
          f"clearing the table: {texts}")

    text = "please bring the orange juice over to the kitchen table"
    changed = [sum(a != b for a, b in zip(text.split(), misspell(text, random.Random(seed)).split()))
               for seed in range(200)]
    check(max(changed) <= 2 and sum(c > 0 for c in changed) >= 180, f"mistyping changed {changed} words")
    print(f"check_people: ok ({counts['invented']} invented steps, {counts['picks accepting a set']} picks of a set)")


if __name__ == "__main__":
    main()
