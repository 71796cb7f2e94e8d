"""Synthetic SayCan dialogues: instructions drawn from the phrase grammar, the correct plan for
each computed from what the instruction means, written in the dialogue format the planner's
prompt uses:

    Scene: at the table, holding the apple, drawer closed.
    Human: put it in the bin
    Robot: 1. go to the trash can, 2. put down the apple, 3. done.

The Scene line is optional. It states the robot's place, what it holds, the drawer and what
lies in it when the request starts; a plan never depends on anything the dialogue does not
say (where the objects are is for the value function and the executed steps to find out).
"""
import json
import os
import random
from types import SimpleNamespace

import grammar
from grammar import Alt, Lit, Seq, Words, optional, words
from lexicon import Lexicon, OBJECT_NOUNS, article
from narrowing import Narrowing
from people import People, frame, misspell

# The planner's step limit: a longer plan could never finish (12 before requests for every
# member of a set, which the corpus of people's requests holds, raised it to 16).
MAX_STEPS = 12
MAX_STEPS_PEOPLE = 16
# The second corpus's share of narrowing requests: 9 against the first corpus's 16.8 of
# families, so that the fine-tuning on it keeps what the first taught (about a third).
NARROWING_WEIGHT = 9.0

FAMILIES = ("nl_single", "nl_nouns", "nl_verbs", "structured", "embodiment", "crowd",
            "long_horizon", "drawer")


# ----- what an instruction means: goals ------------------------------------------------------
# ("bring", objects, destination, n)  n distinct objects of the set to the destination
# ("hold", objects)                   find and pick up one, keep it
# ("find", objects)  ("goto", location)  ("open",)  ("close",)  ("nothing",)
# ("held_to", destination or None)    what the robot holds, put down there (None: right here)
# ("in_drawer", objects)              the objects are known to lie in the drawer

def _goal(kind, *slots, extra=()):
    """A builder: the goal `kind` with the meanings at positions `slots`, then `extra`."""
    return lambda m: [(kind, *[m[i] for i in slots], *extra)]


def _concat(m):
    return [g for part in m if isinstance(part, list) for g in part]


# Template phrases left out of the grammar because a benchmark instruction is an instance of
# a template that uses them (written by check_contamination.py --update).
RESERVED_FILE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "benchmark_phrasings.json")


def load_reserved(path=RESERVED_FILE):
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return [tuple(p) for p in json.load(f)["reserved"]]


class Phrases:
    """The phrase grammar of every family, over one kitchen's lexicon, less the reserved
    template phrases."""

    def __init__(self, lexicon: Lexicon, reserved=None):
        grammar.reserve(load_reserved() if reserved is None else reserved)
        lx = self.lx = lexicon
        self.drinks, self.fruit = lx.members("drink"), lx.members("fruit")
        self.snacks, self.cleaning = lx.members("snack"), lx.members("cleaning")
        o = {name: frozenset([name]) for name in lx.objects}

        def forms(name):
            return [f.split(":") for f in OBJECT_NOUNS[name]]

        self.obj_the = Words([(f"the {n}", o[name]) for name in lx.objects for n, _ in forms(name)], slot=True)
        self.obj_a = Words([((f"{article(n)} {n}" if k == "c" else f"some {n}"), o[name])
                            for name in lx.objects for n, k in forms(name)], slot=True)
        self.obj_ref = Alt((self.obj_the, 2.0), self.obj_a)

        # Descriptions of a set of objects: categories, WordNet hypernyms, attributes.
        d = []
        for noun, members in sorted(lx.hypernym_nouns().items()):
            if noun.endswith("chip"):
                d += [(f"some {noun}s", members), (f"a bag of {noun}s", members)]
            elif noun in ("snack food", "drinking water", "ice tea", "citrus", "fruit"):
                d += [(f"some {noun}", members)]
                if noun == "fruit":
                    d += [("a fruit", members), ("a piece of fruit", members)]
            else:
                d += [(f"{article(noun)} {noun}", members)]
        chips = frozenset(x for x in lx.objects if x.endswith("chips"))
        bars = frozenset(["energy bar", "rxbar blueberry"])
        cans = frozenset(x for x in lx.objects if x.endswith(" can"))
        bottles = frozenset(x for x in lx.objects if x.endswith(" bottle"))
        fizzy = frozenset(["coke can", "pepsi can", "7up can", "redbull can"])
        caffeine = frozenset(["coke can", "pepsi can", "redbull can", "tea bottle"])
        fizzy_adj = lx.similar_adjectives("effervescent", 2)
        sour_adj = [a for a in lx.similar_adjectives("sour", 2) if a != "sour"] + ["sour"]
        d += [
            ("a snack", self.snacks), ("some snacks", self.snacks), ("something to snack on", self.snacks),
            ("a little snack", self.snacks), ("a treat", self.snacks),
            ("something to drink", self.drinks), ("a drink", self.drinks), ("something to sip", self.drinks),
            ("a cold drink", self.drinks), ("something to wash it down", self.drinks),
            ("some chips", chips), ("a bag of chips", chips), ("some crisps", chips), ("a packet of crisps", chips),
            ("something salty", chips), ("something savory", chips), ("something crispy", chips),
            ("a salty snack", chips), ("something spicy", o["jalapeno chips"]), ("a spicy snack", o["jalapeno chips"]),
            ("something hot and spicy", o["jalapeno chips"]), ("a bar", bars), ("a snack bar", bars),
            ("a protein bar", bars), ("a granola bar", bars), ("a cereal bar", bars),
            ("something with blueberries", o["rxbar blueberry"]), ("a blueberry bar", o["rxbar blueberry"]),
            ("a can", cans), ("a can of soda", fizzy - o["redbull can"]), ("a canned drink", cans),
            ("a bottle", bottles), ("a bottled drink", bottles),
            ("something with caffeine", caffeine), ("a caffeinated drink", caffeine), ("some caffeine", caffeine),
            ("an energy drink", o["redbull can"]), ("something to keep me awake", caffeine),
            ("something without sugar", o["water bottle"]), ("a glass of water", o["water bottle"]),
            ("some plain water", o["water bottle"]), ("something healthy to eat", self.fruit),
            ("a healthy snack", self.fruit | bars), ("something fresh", self.fruit),
            ("some vitamin c", frozenset(["orange", "lime"])), ("something juicy", frozenset(["orange", "apple"])),
            ("a green fruit", o["lime"]), ("something to clean with", self.cleaning),
            ("something to wipe with", self.cleaning), ("a cleaning sponge", self.cleaning),
            ("something for cleaning", self.cleaning), ("something to scrub with", self.cleaning),
            ("a lemon-lime soda", o["7up can"]), ("a clear soda", o["7up can"]),
            ("a cola drink", frozenset(["coke can", "pepsi can"])),
        ]
        d += [(f"something {a}", fizzy) for a in fizzy_adj] + [(f"a {a} drink", fizzy) for a in fizzy_adj]
        d += [(f"something {a}", o["lime"]) for a in sour_adj]
        self.desc = Words(d, slot=True)  # words for things, as object names are: never reserved
        self.thing = Alt((self.obj_ref, 3.0), (self.desc, 2.0))

        # Places.
        lid = lx.drawer_location
        self.loc = {
            "close counter": ["the close counter", "the near counter", "the nearby counter",
                              "the counter with the drawer", "the closer counter"],
            "far counter": ["the far counter", "the other counter", "the farther counter",
                            "the distant counter", "the counter over there"],
            "table": ["the table", "the kitchen table", "the dining table"],
            "trash can": ["the " + l for l in lx.lemmas("trash can", "n")] + [
                "the trash", "the garbage", "the bin", "the rubbish bin", "the waste bin", "the recycling"],
        }
        self.surface = Words([(t, name) for name in lx.surfaces for t in self.loc[name]], slot=True)
        self.place = Words([(t, name) for name in lx.surfaces + ["trash can"] for t in self.loc[name]], slot=True)
        self.trash = Words([(t, "trash can") for t in self.loc["trash can"]], slot=True)

        polite_pre = words("please", "could you", "can you", "would you", "robot,", "hey robot,",
                           "could you please", "would you please", "i'd like you to", "i want you to",
                           "kindly", "go ahead and", "hi,", "okay robot,")
        polite_post = words("please", "thanks", "thank you", "for me", "now", "right away",
                            "when you can", "if you can", "for me please", "quickly")
        self.pre = optional(polite_pre, 0.35)
        self.post = optional(polite_post, 0.3)

        # A lone request and a clause of a multi-step request are written by separate nodes.
        self.one = self._clauses(self._verbs())
        with grammar.written_for("sequence"):
            self.many = self._clauses(self._verbs())
        self._build_crowd()
        self._build_top()

    def _verbs(self):
        lx = self.lx
        v = SimpleNamespace()
        v.bring = words(*lx.lemmas("fetch", "v"), "grab", "carry", "deliver")
        v.fetch = words("fetch", "bring", "retrieve", "go get", "go and get", "go fetch")
        v.give = words("give me", "hand me", "pass me", "bring me", "get me", "fetch me",
                       "grab me", "find me", "pass over")
        v.pick = words("pick up", "grab", "take", "lift", "lift up", "grasp", "get hold of",
                       "pick", "hold", "collect")
        v.find = words(*lx.lemmas("locate", "v"), "find", "look for", "search for", "go find",
                       "spot", "track down", "seek out")
        v.go = words("go to", "move to", "drive to", "head to", "head over to", "navigate to",
                     "roll over to", "travel to", "make your way to", "go over to")
        v.put = words(*lx.lemmas("put", "v"), "leave", "drop", "stand")
        v.move = words("move", "take", "carry", "bring", "shift", "transfer", "relocate")
        v.discard = words(*lx.lemmas("discard", "v"), "throw", "get rid of", "dump", "chuck",
                          "bin", "trash", "junk", "dispose of")
        v.discard_away = words(*[w for w in lx.lemmas("discard", "v") if " " in w],
                               "get rid of", "dispose of", "discard", "bin", "trash", "dump")
        v.putdown = words("put down", "set down", "place down", "drop", "let go of", "release", "lay down")
        v.open = words("open", "pull open", "slide open")
        v.close = words(*lx.lemmas("close", "v"), "push closed", "slide shut", "push in")
        v.store = words("put", "place", "store", "stash", "keep", "tuck", "stow", "set")
        return v

    # ----- clauses: one request each ---------------------------------------------------------
    def _clauses(self, v):
        """The clauses, each one request, and the requests made of a few, written with the
        verbs `v`."""
        thing, obj_ref, obj_the = self.thing, self.obj_ref, self.obj_the
        me = words("to me", "over to me", "over here", "here", "to me here", "my way")

        give_imp = Alt(
            (Seq(v.give, thing, build=_goal("bring", 1, extra=("user", 1))), 4.0),
            Seq(v.bring, thing, me, build=_goal("bring", 1, extra=("user", 1))),
            Seq(v.fetch, thing, build=_goal("bring", 1, extra=("user", 1))),
        )
        give_ask = Seq(words("can i have", "could i have", "can i get", "could i get", "may i have",
                             "i would like", "i'd like", "i want", "i need", "let me have", "i'll have"),
                       thing, build=_goal("bring", 1, extra=("user", 1)))
        give = Alt((give_imp, 2.0), give_ask)
        pick = Seq(v.pick, obj_ref, build=_goal("hold", 1))
        find = Seq(v.find, obj_ref, build=_goal("find", 1))
        go_loc = Words([(t, name) for name in self.lx.surfaces + ["trash can"] for t in self.loc[name]]
                       + [("the user", "user"), ("the person", "user"), ("me", "user")], slot=True)
        go = Alt(Seq(v.go, go_loc, build=_goal("goto", 1)),
                 Words([("come here", [("goto", "user")]), ("come over here", [("goto", "user")]),
                        ("come to me", [("goto", "user")])]))
        move = Alt(
            Seq(v.move, obj_ref, words("to", "over to", "onto"), self.surface,
                build=lambda m: [("bring", m[1], m[3], 1)]),
            Seq(v.put, obj_ref, words("on", "onto", "on top of"), self.surface,
                build=lambda m: [("bring", m[1], m[3], 1)]),
        )
        throw = Alt(
            (Seq(v.discard_away, obj_ref, build=lambda m: [("bring", m[1], "trash can", 1)]), 2.0),
            Seq(words("throw", "toss", "chuck"), obj_ref, words("away", "out"),
                build=lambda m: [("bring", m[1], "trash can", 1)]),
            Seq(words("put", "throw", "toss", "drop", "place"), obj_ref, words("in", "into"), self.trash,
                build=lambda m: [("bring", m[1], "trash can", 1)]),
        )
        drawer_put = Seq(v.store, obj_ref, words("in the drawer", "into the drawer", "inside the drawer",
                                                      "away in the drawer"),
                         build=lambda m: [("bring", m[1], "drawer", 1)])
        from_drawer = words("from the drawer", "out of the drawer", "from inside the drawer")
        drawer_take = Alt(
            Seq(words("take", "get", "pull", "grab"), obj_the, from_drawer, build=lambda m: [("in_drawer", m[1]), ("hold", m[1])]),
            Seq(v.give, obj_the, from_drawer, build=lambda m: [("in_drawer", m[1]), ("bring", m[1], "user", 1)]),
            Seq(words("take", "get", "bring"), obj_the, from_drawer, words("to", "over to"), self.place,
                build=lambda m: [("in_drawer", m[1]), ("bring", m[1], m[4], 1)]),
        )
        drawer_open = Seq(v.open, words("the drawer"), build=lambda m: [("open",)])
        drawer_close = Seq(v.close, words("the drawer"), build=lambda m: [("close",)])
        held = Alt(
            Seq(v.putdown, Lit("it"), build=lambda m: [("held_to", None)]),
            Seq(words("put it down", "set it down", "drop it", "let go of it", "let it go"),
                build=lambda m: [("held_to", None)]),
            Seq(words("put it", "place it", "set it", "leave it"), words("on", "onto"), self.surface,
                build=lambda m: [("held_to", m[2])]),
            Seq(words("give it to me", "hand it to me", "hand it over", "bring it to me", "bring it here",
                      "pass it to me", "give that to me"), build=lambda m: [("held_to", "user")]),
            Seq(words("throw it away", "toss it", "put it in the trash", "bin it", "get rid of it",
                      "throw that out", "discard it", "dispose of it"), build=lambda m: [("held_to", "trash can")]),
            Seq(words("put it in the drawer", "store it in the drawer", "stash it in the drawer"),
                build=lambda m: [("held_to", "drawer")]),
        )
        held_named = Alt(
            Seq(v.putdown, obj_the, build=lambda m: [("held_named", m[1]), ("held_to", None)]),
            Seq(words("put", "set", "lay", "place"), obj_the, words("down"),
                build=lambda m: [("held_named", m[1]), ("held_to", None)]),
        )

        # What the robot holds, named by a pronoun: after a request that picked it up, or in a
        # scene where it holds it.
        it = Alt((words("it", "them"), 2.0), words("this", "that"))
        held_it = Alt(
            Seq(v.move, it, words("to", "over to", "onto"), self.surface, build=lambda m: [("held_to", m[3])]),
            Seq(v.put, it, words("on", "onto", "on top of", "down on"), self.surface,
                build=lambda m: [("held_to", m[3])]),
            Seq(words("put", "set", "lay", "place"), it, words("down"), build=lambda m: [("held_to", None)]),
            Seq(words("give", "hand", "pass", "bring", "carry", "take"), it,
                words("to me", "over to me", "to the user", "to the person", "here", "over here", "over"),
                build=lambda m: [("held_to", "user")]),
            Seq(v.discard, it, optional(words("away", "out")), build=lambda m: [("held_to", "trash can")]),
            Seq(words("put", "throw", "toss", "drop"), it, words("in", "into"), self.trash,
                build=lambda m: [("held_to", "trash can")]),
            Seq(v.store, it, words("in the drawer", "into the drawer", "inside the drawer"),
                build=lambda m: [("held_to", "drawer")]),
        )
        pick_it = Seq(words("pick", "grab", "take", "lift", "grasp", "get", "collect"), it,
                      optional(words("up")), build=lambda m: [("pick_found",)])
        and_ = words("and", "and then", ", then", "then", ",", ", and", "and also")
        # One object, then what to do with it: "lift the apple and put it on the table".
        # Where the object is, said on the way: "take the apple off the table".
        src = words("from", "off", "off of", "sitting on", "that is on", "lying on")
        pick_from = Seq(v.pick, obj_the, src, self.place, build=lambda m: [("at_place", m[1], m[3]), ("hold", m[1])])
        then_it = Alt(
            (Seq(Alt(pick, drawer_take, pick_from), and_, held_it, build=_concat), 3.0),
            Seq(find, and_, pick_it, build=_concat),
            Seq(find, and_, pick_it, and_, held_it, build=_concat),
            Seq(find, and_, held_it, build=lambda m: m[0] + [("pick_found",)] + m[2]),
        )

        drawer_then = Seq(drawer_take, and_, held_it, build=_concat)
        open_and_put = Seq(drawer_open, and_, v.store, obj_ref,
                           words("in it", "inside it", "inside", "in there", "into it"),
                           build=lambda m: m[0] + [("bring", m[3], "drawer", 1)])

        # Two objects at once: "chuck out the apple and the lime".
        pair = Seq(obj_the, words("and", "and also", "as well as", "along with", "plus"), obj_the,
                   build=lambda m: (m[0], m[2]))
        things = Seq(thing, words("and", "and also", "as well as", "plus"), thing, build=lambda m: (m[0], m[2]))

        def both(dest_at):
            return lambda m: [("distinct", *m[1]), ("bring", m[1][0], dest_at(m), 1), ("bring", m[1][1], dest_at(m), 1)]
        pairs = Alt(
            Seq(v.discard_away, pair, build=both(lambda m: "trash can")),
            Seq(v.put, pair, words("on", "onto", "on top of"), self.surface, build=both(lambda m: m[3])),
            Seq(v.move, pair, words("to", "over to", "onto"), self.surface, build=both(lambda m: m[3])),
            Seq(v.store, pair, words("in the drawer", "into the drawer", "inside the drawer"),
                build=both(lambda m: "drawer")),
            Seq(v.give, things, build=both(lambda m: "user")),
            Seq(v.move, obj_the, words("to", "over to", "onto"), self.surface, words("and", "and then"),
                obj_the, words("to", "over to", "onto"), self.surface,
                build=lambda m: [("distinct", m[1], m[5]), ("bring", m[1], m[3], 1), ("bring", m[5], m[7], 1)]),
        )

        # The same, then where it goes: "move the apple from the table to the counter".
        move_from = Alt(
            Seq(v.move, obj_the, src, self.place, words("to", "over to", "onto"), self.surface,
                build=lambda m: [("at_place", m[1], m[3]), ("bring", m[1], m[5], 1)]),
            Seq(v.discard_away, obj_the, src, self.place,
                build=lambda m: [("at_place", m[1], m[3]), ("bring", m[1], "trash can", 1)]),
            Seq(v.give, obj_the, src, self.place,
                build=lambda m: [("at_place", m[1], m[3]), ("bring", m[1], "user", 1)]),
        )

        clause = {
            "give": give, "give_imp": give_imp, "give_ask": give_ask, "pick": pick, "find": find, "go": go, "move": move, "throw": throw,
            "drawer_put": drawer_put, "drawer_take": drawer_take, "open": drawer_open,
            "close": drawer_close, "held": Alt((held, 2.0), held_it), "held_named": held_named,
        }
        return SimpleNamespace(clause=clause, then_it=then_it, drawer_then=drawer_then, open_and_put=open_and_put,
                               pairs=pairs, move_from=move_from, v=v)

    def _build_crowd(self):
        obj_the = self.obj_the

        # Needs stated the way people say them.
        hungry = self.lx.similar_adjectives("hungry")
        tired = self.lx.similar_adjectives("tired")
        need = Alt(
            Words([(f"i'm {a}", ("need", self.snacks | self.fruit)) for a in hungry]
                  + [(f"i am {a}", ("need", self.snacks | self.fruit)) for a in hungry]
                  + [(f"i'm {a}", ("need", caffeine_set(self))) for a in tired]
                  + [(t, ("need", self.drinks)) for t in (
                      "i'm thirsty", "i am thirsty", "i'm so thirsty", "my throat is dry",
                      "i could use a drink", "i need something to drink", "i'm dying of thirst")]
                  + [(t, ("need", self.snacks)) for t in (
                      "i could use a snack", "i have the munchies", "i need a little something to eat",
                      "my stomach is growling", "i skipped lunch")]
                  + [(t, ("need", self.cleaning)) for t in (
                      "i spilled something", "i spilled my drink", "there's a mess on the table",
                      "i made a mess", "the table is sticky", "something spilled")]
                  + [(t, ("need", self.fruit)) for t in (
                      "i want to eat healthy", "i'm on a diet", "i feel like some fruit",
                      "i'd love something fresh")]
                  + [(t, ("need", caffeine_set(self))) for t in (
                      "i need a pick-me-up", "i can barely keep my eyes open", "i need some energy")]),
        )
        ask = words("can you bring me something", "could you help", "can you help me",
                    "bring me something", "please help", "what do you have", "help me out")

        def need_goal(m):
            return [("bring", m[0][1], "user", 1)]
        self.crowd = Alt(
            (Seq(need, optional(Seq(words(",", ".", "so"), ask)), build=need_goal), 2.0),
            Seq(words("my favorite drink is", "my favourite drink is", "i really like", "i love",
                      "i'm a big fan of", "nothing beats"),
                self._names(self.drinks), self._one, build=lambda m: [("bring", m[1], "user", 1)]),
            Seq(words("my favorite snack is", "my favourite snack is", "i really like", "i love",
                      "i'm craving", "i've been craving"),
                self._names(self.snacks | self.fruit), self._one, build=lambda m: [("bring", m[1], "user", 1)]),
            Seq(words("i'm done with", "i finished", "i don't need", "i no longer need", "i'm finished with"),
                obj_the, words(", throw it away", ", please get rid of it", ", toss it", ", bin it",
                               ", put it in the trash"),
                build=lambda m: [("bring", m[1], "trash can", 1)]),
            Seq(words("the", "that"), Words([(n.split(":")[0], frozenset([o])) for o, forms in OBJECT_NOUNS.items()
                                             for n in forms[:1]], slot=True),
                words("belongs in the drawer", "should go in the drawer", "needs to go in the drawer"),
                build=lambda m: [("bring", m[1], "drawer", 1)]),
        )

    def _names(self, members):
        return Words([(n.split(":")[0], frozenset([o])) for o in self.lx.objects if o in members
                      for n in OBJECT_NOUNS[o][:2]], slot=True)

    _one = words(", bring me one", ", can you get me one", ", could i have one", ", grab me one",
                 ", get me some", ", bring some over")

    # ----- top level: one instruction of a family --------------------------------------------
    def _build_top(self):
        """The whole grammar of each family's instructions. Polite wrappers go around
        imperative requests only ("could you ..."); requests phrased as asks stand alone."""
        one, many = self.one, self.many
        c = one.clause

        def wrapped(node, ask=None):
            top = Seq(self.pre, node, self.post)
            return Alt((top, 3.0), Seq(ask, self.post)) if ask is not None else top

        nouns_ask = Seq(c["give_ask"].parts[0], self.desc, build=_goal("bring", 1, extra=("user", 1)))
        drawer_and_close = Seq(c["drawer_put"], words("and close it", "and shut it", "then close the drawer",
                                                      "and close the drawer afterwards"),
                               build=lambda m: m[0] + [("close",)])
        self.top = {
            "nl_single": wrapped(Alt(c["pick"], c["find"], c["go"], c["open"], c["close"], (c["held_named"], 0.5))),
            "nl_nouns": wrapped(Alt((Seq(one.v.give, self.desc, build=_goal("bring", 1, extra=("user", 1))), 3.0),
                                    c["give_imp"]), nouns_ask),
            "nl_verbs": wrapped(Alt(c["throw"], c["move"], c["give_imp"], one.move_from), c["give_ask"]),
            "structured": wrapped(Alt((self._sequence(2), 2.0), many.then_it)),
            "long_horizon": wrapped(Alt((self._sequence(3), 2.0), self._sequence(4), self._counted(), many.pairs)),
            "embodiment": wrapped(Alt((c["held"], 3.0), c["give_imp"], c["throw"], c["move"], c["drawer_put"]),
                                  c["give_ask"]),
            "crowd": self.crowd,
            "drawer": wrapped(Alt(c["drawer_put"], c["drawer_take"], c["open"], c["close"], drawer_and_close,
                                  one.drawer_then, one.open_and_put)),
        }

    def instruction(self, family, rng):
        """(text, goals) of one instruction of `family`."""
        if family not in self.top:
            raise ValueError(f"unknown family '{family}'")
        return self.top[family].sample(rng)

    def _sequence(self, n):
        c = self.many.clause
        parts = [c["give"], c["pick"], c["go"], c["move"], c["throw"], c["drawer_put"], c["find"],
                 (self.many.then_it, 2.0), self.many.move_from, c["open"], c["close"]]
        first = Alt(*parts)
        join = words("and then", "then", ", then", "and", ", and after that", ". after that,",
                     ", next", ". then", "and afterwards", ", followed by")
        lead = optional(words("first", "first,", "to start,", "first of all,"), 0.3)
        clauses = [first] + [Alt(*parts) for _ in range(n - 1)]
        seq = [lead, clauses[0]]
        for cl in clauses[1:]:
            seq += [join, cl]
        return Seq(*seq, build=_concat)

    def _counted(self):
        counts = Words([("two", 2), ("2", 2), ("a couple of", 2), ("two different", 2), ("three", 3),
                        ("3", 3), ("all the", "all"), ("all of the", "all"), ("all", "all")], slot=True)
        plural = Words([("drinks", self.drinks), ("snacks", self.snacks), ("fruits", self.fruit),
                        ("pieces of fruit", self.fruit), ("cans", frozenset(x for x in self.lx.objects if x.endswith(" can"))),
                        ("sodas", frozenset(["coke can", "pepsi can", "7up can"])),
                        ("bags of chips", frozenset(x for x in self.lx.objects if x.endswith("chips"))),
                        ("bottles", frozenset(["water bottle", "tea bottle"])),
                        ("bars", frozenset(["energy bar", "rxbar blueberry"]))], slot=True)
        dest = Words([("to me", "user"), ("over here", "user"), ("to the trash", "trash can"),
                      ("into the bin", "trash can"), ("in the drawer", "drawer")]
                     + [(f"to {t}", n) for n in self.lx.surfaces for t in self.loc[n][:2]]
                     + [(f"on {t}", n) for n in self.lx.surfaces for t in self.loc[n][:2]], slot=True)

        def build(m):
            members, dest_ = m[2], m[3]
            n = len(members) if m[1] == "all" else min(m[1], len(members))
            return [("bring", members, dest_, n)]
        move = Seq(words("bring", "move", "take", "carry", "put"), counts, plural, dest, build=build)
        return move


def caffeine_set(p):
    return frozenset(["coke can", "pepsi can", "redbull can", "tea bottle"])


# ----- plans -------------------------------------------------------------------------------------

class Skills:
    """The canonical skill texts (from `saycan skills --json`) by what they do."""

    def __init__(self, entries, lexicon):
        by = {}
        for e in entries:
            p = e.get("params") or {}
            by[(e["family"], p.get("object"), p.get("location"))] = e["text"]
        self.texts = [e["text"] for e in entries]
        try:
            self.find = {o: by[("find", o, None)] for o in lexicon.objects}
            self.pick = {o: by[("pick", o, None)] for o in lexicon.objects}
            self.put = {o: by[("put down", o, None)] for o in lexicon.objects}
            self.go = {l: by[("go to", None, l)] for l in lexicon.locations}
            self.open = by[("open drawer", None, lexicon.drawer_location)]
            self.close = by[("close drawer", None, lexicon.drawer_location)]
            self.done = by[("done", None, None)]
        except KeyError as e:
            raise ValueError(f"skill list has no skill for {e.args[0]}") from None


class PlanError(Exception):
    pass


class Planner:
    """Turns goals into the correct skill sequence from a partly known state."""

    def __init__(self, lexicon, skills, rng):
        self.lx, self.sk, self.rng = lexicon, skills, rng

    def plan(self, goals, scene, unsaid_hold=None):
        """The steps [(text, accept, failed)]. `unsaid_hold`: an object the robot holds that the
        dialogue does not say (no Scene line); it is put down only where the hand must be
        empty, and any put down is right there, since only the value function can tell which."""
        # What the dialogue tells: robot_at / drawer None when the dialogue does not say.
        self.at = scene.get("robot_at") if scene else None
        self.holding = scene.get("holding") if scene else unsaid_hold
        self.unsaid = unsaid_hold is not None
        self.drawer_open = (scene.get("drawer") == "open") if scene else None
        self.known = dict((scene or {}).get("objects", {}))
        if self.holding:
            self.known[self.holding] = "gripper"
        self.steps = []  # (text, accept set, failed)
        self.found = None      # what the last find found, for "pick it up"
        self.delivered = set()  # brought where a request wanted it: not to be moved again
        for g in goals:
            getattr(self, "_" + g[0])(*g[1:])
        self._emit(self.sk.done)
        return self.steps

    def _emit(self, text, accept=None, failed=False):
        self.steps.append((text, frozenset(accept or [text]), failed))

    # places
    def _goto(self, loc):
        if self.at != loc:
            self._emit(self.sk.go[loc])
            self.at = loc

    def _location_of(self, place):
        if place == "drawer":
            return self.lx.drawer_location
        return place if place in self.lx.locations else None

    def _empty_hand(self):
        if self.holding and not self.unsaid:
            self._emit(self.sk.put[self.holding])
            self.known[self.holding] = self._drawer_or(self.at)
            self.holding = None

    def _free_hand_for(self, action):
        """Before `action`, which needs an empty hand, puts down an unsaid held object: at
        once, or after `action` failed on the full hand, as a planner that is not told learns."""
        if not (self.holding and self.unsaid):
            return
        if self.rng.random() < 0.5:
            self._emit(action, failed=True)
        self._emit(self.sk.put[self.holding], self.sk.put.values())
        self.known[self.holding] = self._drawer_or(self.at)
        self.holding, self.unsaid = None, False

    def _drawer_or(self, loc):
        if loc == self.lx.drawer_location and self.drawer_open:
            return "drawer"
        return loc

    # goals
    def _nothing(self):
        pass

    def _in_drawer(self, objects):
        for o in objects:
            self.known[o] = "drawer"

    def _distinct(self, a, b):
        if a == b:
            raise PlanError("the same object twice")

    def _at_place(self, objects, place):
        for o in objects:
            if self.known.get(o) in ("gripper", "drawer"):
                raise PlanError("said to be elsewhere")
            self.known[o] = place

    def _pick_found(self):
        obj = self.found
        if obj is None or (self.holding and not self.unsaid and self.holding != obj):
            raise PlanError("nothing found to pick, or the hand is full")
        if self.holding == obj:
            return
        self._free_hand_for(self.sk.pick[obj])
        self._emit(self.sk.pick[obj])
        self.holding = obj
        self.known[obj] = "gripper"

    def _find(self, objects):
        chosen = self._choose(objects)
        self.found = chosen
        self._emit(self.sk.find[chosen], [self.sk.find[o] for o in objects])
        self.at = self._location_of(self.known.get(chosen)) if self.known.get(chosen) != "gripper" else self.at

    def _choose(self, objects, exclude=()):
        pool = sorted(set(objects) - set(exclude))
        if not pool:
            raise PlanError("nothing left to choose")
        return self.rng.choice(pool)

    def _acquire(self, obj, accept):
        """Ends holding `obj`: find and pick it (opening the drawer first when it lies there)."""
        if self.holding == obj:
            return
        self._empty_hand()
        if self.known.get(obj) == "drawer" and not self.drawer_open:
            self._goto(self.lx.drawer_location)
            self._free_hand_for(self.sk.open)
            self._emit(self.sk.open)
            self.drawer_open = True
        self._emit(self.sk.find[obj], [self.sk.find[o] for o in accept])
        self.at = self._location_of(self.known.get(obj))
        self._free_hand_for(self.sk.pick[obj])
        self._emit(self.sk.pick[obj])
        self.holding = obj
        self.known[obj] = "gripper"

    def _hold(self, objects):
        if self.holding in objects:
            return
        self._acquire(self._choose(objects), objects)

    def _bring(self, objects, dest, n):
        used = []
        for _ in range(n):
            pool = set(objects) - set(used) - self.delivered
            if not pool:
                raise PlanError("nothing left to bring")
            obj = self.holding if self.holding in pool else self._choose(pool)
            if self.known.get(obj) == dest:
                raise PlanError("already there")
            if dest == "drawer" and not self.drawer_open:
                self._open()
            self._acquire(obj, pool)
            self._deliver(dest)
            used.append(obj)
            self.delivered.add(obj)

    def _held_named(self, objects):
        if self.holding is None:
            # The request names what the robot holds; a dialogue without a Scene line
            # leaves it unsaid, so it is taken as held.
            self.holding = next(iter(objects))
        elif self.holding not in objects:
            raise PlanError("put down names another object than the one held")

    def _held_to(self, dest):
        if self.holding is None:
            raise PlanError("nothing held")
        if dest is None:
            obj = self.holding
            self._emit(self.sk.put[obj])
            self.known[obj] = self._drawer_or(self.at)
            self.holding = None
            return
        if dest == "drawer" and not self.drawer_open:
            obj = self.holding
            self._open()
            self._acquire(obj, [obj])
        self._deliver(dest)

    def _deliver(self, dest):
        obj = self.holding
        loc = self.lx.drawer_location if dest == "drawer" else dest
        self._goto(loc)
        self._emit(self.sk.put[obj])
        self.known[obj] = self._drawer_or(loc)
        self.holding = None

    def _take_from(self, objects, place, dest):
        """The object of the set that stands at `place`: the plan goes there and picks it, and
        any pick of the set is right there, since only the value function sees which stands."""
        self._empty_hand()
        obj = self._choose(set(objects) - self.delivered)
        if self.known.get(obj) in ("gripper", "drawer") or self.known.get(obj, place) != place:
            raise PlanError("said to be elsewhere")
        self._pick_at(place, obj, objects, dest)

    def _pick_at(self, place, obj, accept, dest):
        """Goes to `place`, picks `obj` (any pick of `accept` as right) and takes it to `dest`."""
        self._goto(place)
        self._emit(self.sk.pick[obj], [self.sk.pick[o] for o in accept])
        self.holding = obj
        self.known[obj] = "gripper"
        self._deliver(dest)
        self.delivered.add(obj)

    def _clear(self, place, objects, dest, n):
        """Whatever stands at `place`, `n` objects the dialogue cannot name beforehand: each is
        picked there (any pick is right), taken to `dest`, and the plan returns for the next."""
        self._empty_hand()
        for _ in range(n):
            pool = [o for o in objects if self.known.get(o, place) == place and o not in self.delivered]
            if not pool:
                raise PlanError("nothing left to clear")
            self._pick_at(place, self._choose(pool), pool, dest)
        self._goto(place)

    def _skill(self, text, location):
        """A skill the kitchen's list lacks (a plugged-in one): its text, where it acts."""
        if location is not None and self.rng.random() < 0.5:
            self._goto(location)
        self._emit(text)

    def _open(self):
        if self.drawer_open:
            return
        self._empty_hand()
        self._goto(self.lx.drawer_location)
        self._free_hand_for(self.sk.open)
        self._emit(self.sk.open)
        self.drawer_open = True

    def _close(self):
        if self.drawer_open is False:
            return
        self._empty_hand()
        self._goto(self.lx.drawer_location)
        self._free_hand_for(self.sk.close)
        self._emit(self.sk.close)
        self.drawer_open = False


def with_failures(steps, rng, skills):
    """Steps as executed with some failing: a failed step is retried; a pick that fails twice
    is followed by finding the object again. Returns [(text, accept, failed)]."""
    out = []
    for text, accept, failed in steps:
        if failed:
            out.append((text, accept, True))
            continue
        if text != skills.done and rng.random() < 0.12:
            out.append((text, accept, True))
            is_pick = text in skills.pick.values()
            if is_pick and rng.random() < 0.35:
                out.append((text, frozenset([text]), True))
                obj = next(o for o, t in skills.pick.items() if t == text)
                out.append((skills.find[obj], frozenset([skills.find[obj]]), False))
            accept = frozenset([text])
        out.append((text, accept, False))
    return out


# ----- rendering --------------------------------------------------------------------------------

def scene_line(scene):
    """The Scene line of a state: robot place, what it holds, the drawer and its contents."""
    parts = []
    if scene.get("robot_at"):
        parts.append("at the " + scene["robot_at"])
    parts.append("holding the " + scene["holding"] if scene.get("holding") else "holding nothing")
    parts.append("drawer " + scene.get("drawer", "closed"))
    parts += [f"the {o} in the drawer" for o, p in sorted(scene.get("objects", {}).items()) if p == "drawer"]
    return "Scene: " + ", ".join(parts) + "."


def robot_line(steps):
    """' 1. find an apple, 2. pick up the apple (failed), ..., n. done.'"""
    parts = []
    for i, (text, _, failed) in enumerate(steps, 1):
        parts.append(f" {i}. {text}{' (failed)' if failed else ''}")
    return ",".join(parts) + "."


def surface(text, rng):
    """Casing and end punctuation as people type them."""
    text = text.strip()
    r = rng.random()
    if r < 0.35:
        text = text[0].upper() + text[1:]
    r = rng.random()
    if r < 0.2:
        text += "."
    elif r < 0.27:
        text += "!"
    elif r < 0.32 and not text.endswith("?"):
        text += "?"
    return text


class Generator:
    FAMILY_WEIGHTS = {"nl_single": 1.0, "nl_nouns": 1.2, "nl_verbs": 1.2, "structured": 1.3,
                      "embodiment": 1.4, "crowd": 1.2, "long_horizon": 1.3, "drawer": 1.2}

    def __init__(self, lexicon, skills, seed, unsaid_holds=False, people=False, narrowing=False):
        """`unsaid_holds`: a dialogue without a Scene line may hold an object it does not say
        (the dialogues the models are fine-tuned on, tools/lm/README.md). `people`: requests
        as people make them as well (people.py), framed, mistyped, from any start; without it
        the dialogues are drawn exactly as before it existed. `narrowing` (with `people`): the
        requests of narrowing.py as well, the second corpus; without it the first is drawn
        exactly as before narrowing.py existed."""
        self.lx, self.sk = lexicon, skills
        self.unsaid_holds = unsaid_holds
        self.people = People(lexicon) if people else None
        self.narrowing = Narrowing(self.people) if people and narrowing else None
        self.weights = dict(self.FAMILY_WEIGHTS, **({"people": 7.0} if people else {}),
                            **({"narrowing": NARROWING_WEIGHT} if self.narrowing else {}))
        self.max_steps = MAX_STEPS_PEOPLE if people else MAX_STEPS
        self.rng = random.Random(seed)
        self.phrases = Phrases(lexicon)
        self.planner = Planner(lexicon, skills, self.rng)

    def _scene(self, family, goals):
        rng = self.rng
        needs_held = goals[0][0] in ("held_to", "held_named")
        # The robot is often where the kitchen starts it, and a drawer is asked closed when it is
        # open: both as a user meets them, so the model learns to read the Scene line there too.
        at = self.lx.start if rng.random() < (0.2 if self.people else 0.4) else rng.choice(self.lx.locations)
        p_open = 0.8 if goals[0][0] == "close" else 0.25
        scene = {"robot_at": at, "holding": None,
                 "drawer": "open" if rng.random() < p_open else "closed", "objects": {}}
        named = [g[1] for g in goals if g[0] == "held_named"]
        if needs_held:
            scene["holding"] = next(iter(named[0])) if named else rng.choice(self.lx.objects)
        elif family == "embodiment" or rng.random() < 0.15:
            scene["holding"] = rng.choice(self.lx.objects)
        if rng.random() < 0.1:
            o = rng.choice([x for x in self.lx.objects if x != scene["holding"]])
            scene["objects"][o] = "drawer"
        for g in goals:
            if g[0] == "in_drawer":
                for o in g[1]:
                    if scene["holding"] == o:
                        scene["holding"] = None
                    scene["objects"][o] = "drawer"
        if scene["robot_at"] == "user" and scene["holding"] and rng.random() < 0.5:
            scene["robot_at"] = rng.choice(self.lx.surfaces)
        return scene

    def _unused_object(self, goals):
        used = set()
        for g in goals:
            used.update(o for x in g[1:] if isinstance(x, frozenset) for o in x)
        unused = [o for o in self.lx.objects if o not in used]
        return self.rng.choice(unused) if unused else None

    def sample(self, family=None):
        """One dialogue: {family, instruction, scene or None, steps [(text, accept, failed)]}."""
        rng = self.rng
        while True:
            fam = family or rng.choices(list(self.weights), list(self.weights.values()))[0]
            if fam == "people":
                text, goals, imperative = self.people.sample(rng)
            elif fam == "narrowing":
                text, goals, imperative = self.narrowing.sample(rng)
            else:
                text, goals = self.phrases.instruction(fam, rng)
                imperative = fam != "crowd"
            if self.people:
                if rng.random() < (0.4 if fam in ("people", "narrowing") else 0.2):
                    text = frame(text, imperative, rng)
                if rng.random() < 0.12:
                    text = misspell(text, rng)
            # Only a request that starts with what the robot already holds needs something held:
            # in "lift the apple and put it down" the apple is what "it" names.
            needs_held = goals[0][0] == "held_to"
            show_scene = needs_held or fam == "embodiment" or rng.random() < 0.7
            if needs_held and rng.random() < 0.15:
                show_scene = False  # the planner may not say what is held: any object can be meant
            # As SayCan's prompt, the planner may say nothing of the state: the robot then may
            # hold something the request does not use.
            unsaid = None
            if (self.unsaid_holds and not show_scene and goals[0][0] not in ("held_to", "held_named")
                    and rng.random() < 0.2):
                unsaid = self._unused_object(goals)
            scene = self._scene(fam, goals)
            try:
                if show_scene:
                    steps = self.planner.plan(goals, scene)
                else:
                    steps = self.planner.plan(goals, {"holding": scene["holding"]} if needs_held else None, unsaid)
                    if needs_held:
                        # Unsaid, so any object may be the one held: every put down is right.
                        first = next(i for i, (t, _, _) in enumerate(steps) if t in self.sk.put.values())
                        steps[first] = (steps[first][0], frozenset(self.sk.put.values()), steps[first][2])
            except PlanError:
                continue
            if len(steps) > self.max_steps:
                continue
            executed = with_failures(steps, rng, self.sk) if rng.random() < 0.45 else []
            if not executed or len(executed) > self.max_steps:
                executed = steps
            return {"family": fam, "instruction": surface(text, rng), "scene": scene if show_scene else None,
                    "steps": executed}


def render(d):
    lines = []
    if d["scene"] is not None:
        lines.append(scene_line(d["scene"]))
    lines.append("Human: " + d["instruction"])
    lines.append("Robot:" + robot_line(d["steps"]))
    return "\n".join(lines) + "\n"
