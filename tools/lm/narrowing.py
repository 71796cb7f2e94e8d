"""Requests that narrow a kind of thing down, the second corpus of the recipe (tools/lm/README.md):
an exception said anywhere in the request, a trait ruled out with the reason people give, two
traits at once, every member but one, a number of a kind, every member at a place, a place
cleared but for one object, where a thing is said before the request, the drawer as a source,
two requests in one, brands and looks (knowledge.json's "brands", "looks", "ruled_out",
"more_needs"), statements and particle verbs. Each request comes with its goals in the planner's
goal language (dialogues.Planner), as people.People's do.

The first corpus (people.py) never draws from here, so it stays as it was before this file.
"""
from lexicon import article
from people import Kinds

# Plural words for two, three and four, as people count a set they mean all of.
ALL_OF = {2: ["both", "both of the", "the two", "both the"], 3: ["all three", "the three", "all three of the"],
          4: ["all four", "the four", "all four of the"]}
NUMBER = {1: "one", 2: "two", 3: "three"}
GIVE = ["bring me", "get me", "i'd like", "can i have", "fetch me", "grab me", "hand me", "i want", "i need",
        "could you get me", "pass me"]


class Narrowing(Kinds):
    """Requests of the kinds above: (text, goals, imperative), drawing on a people.People."""

    KINDS = {"except_named": 2.2, "ruled_out": 1.8, "both_traits": 0.6, "every_except": 1.2, "some_of": 1.0,
             "every": 1.0, "every_at": 0.8, "clear_except": 0.8, "source_first": 0.8, "from_drawer": 0.9,
             "two_requests": 1.8, "named": 1.6, "need": 1.0, "statement": 1.0}

    def __init__(self, people):
        self.p, self.k, self.lx = people, people.k, people.lx
        data = self.k.data
        self.ruled = data["ruled_out"]
        self.needs = data["more_needs"]
        k = self.k
        cola = frozenset(o for o in self.lx.objects if "cola" in k.obj[o]["flavour"])
        food = k.in_category("snack") | k.in_category("fruit")
        # (singular nouns, plural words, members): every kind of thing a request narrows down.
        self.kinds = [
            (["drink", "beverage"], ["drinks", "beverages"], k.in_category("drink")),
            (["snack"], ["snacks"], k.in_category("snack")),
            (["fruit", "piece of fruit"], ["fruit", "fruits", "pieces of fruit"], k.in_category("fruit")),
            (["soda", "soft drink", "pop"], ["sodas", "soft drinks"], k.with_trait("soda")),
            (["fizzy drink", "carbonated drink"], ["fizzy drinks", "carbonated drinks"], k.with_trait("fizzy")),
            (["can", "canned drink"], ["cans", "canned drinks", "tins"], k.in_container("can")),
            (["bottle", "bottled drink"], ["bottles", "bottled drinks"], k.in_container("bottle")),
            (["bag of chips", "packet of crisps"], ["chips", "bags of chips", "crisps"], k.with_trait("chips")),
            (["bar", "snack bar"], ["bars", "snack bars"], k.with_trait("bar")),
            (["citrus fruit"], ["citrus fruits", "citrus"], k.with_trait("citrus")),
            (["cola"], ["colas"], cola),
            (["thing to eat", "bite to eat"], ["things to eat"], food),
        ]
        for nouns, plurals, members in self.kinds:
            assert len(members) >= 2, nouns
        # (flavour, object): the one-word flavours that only one object has.
        self.unique_flavours = [(fl, o) for o in self.lx.objects for fl in k.obj[o]["flavour"]
                                if " " not in fl and sum(fl in k.obj[q]["flavour"] for q in self.lx.objects) == 1]

    # -- naming ------------------------------------------------------------------------------
    def name(self, o, rng, bare=False):
        n = rng.choice(self.k.names(o, brands_and_looks=True))
        return n if bare else "the " + n

    def flavoured(self, rng):
        """("the jalapeno-flavoured chips", {jalapeno chips}): a flavour only one object has."""
        fl, o = rng.choice(self.unique_flavours)
        cont = rng.choice(self.k.containers[self.k.obj[o]["container"]] + ["one"])
        return f"the {fl}{rng.choice(['-flavoured', '-flavored', ' flavoured', ' flavored'])} {cont}", frozenset([o])

    def kind(self, rng, at_least=2, at_most=99):
        nouns, plurals, members = rng.choice([x for x in self.kinds if at_least <= len(x[2]) <= at_most])
        return rng.choice(nouns), rng.choice(plurals), members

    def excluded_text(self, objects, rng):
        """The objects as an exception names them: 'the coke', 'coke', 'the coke or the pepsi'."""
        bare = rng.random() < 0.25
        said = [self.name(o, rng, bare) for o in rng.sample(sorted(objects), len(objects))]
        return said[0] if len(said) == 1 else f" {rng.choice(['or', 'and'])} ".join(said)

    def dest(self, rng, user=0.55):
        if rng.random() < user:
            return "user", "me"
        d = rng.choice(self.lx.surfaces + ["trash can", "drawer"])
        return d, "the drawer" if d == "drawer" else rng.choice(self.p.places[d])

    def request(self, thing, d, dtext, rng):
        """A request to take `thing` to `d`: the people's forms, particle verbs, statements."""
        r = rng.random()
        if d == "drawer":
            return rng.choice([f"put {thing} in the drawer", f"stow {thing} in the drawer", f"put {thing} away in the drawer",
                               f"place {thing} inside the drawer", f"drop {thing} into the drawer",
                               f"{thing} should go in the drawer", f"keep {thing} in the drawer"])
        if r < 0.2 and d == "trash can":
            return rng.choice([f"throw {thing} away", f"throw {thing} out", f"chuck {thing} out",
                               f"{thing} should go in the bin", f"{thing} goes in the trash", f"toss {thing} out"])
        if r < 0.2 and d != "user":
            return rng.choice([f"{thing} should go on {dtext}", f"{thing} goes on {dtext}", f"i want {thing} on {dtext}",
                               f"{thing} needs to be on {dtext}", f"i need {thing} on {dtext}",
                               f"put {thing} over on {dtext}"])
        if r < 0.5 and d == "user":
            return f"{rng.choice(GIVE)} {thing}"
        return self.p.destination_request(thing, d, dtext, rng)

    # -- kinds ------------------------------------------------------------------------------
    def _except_named(self, rng):
        """'any soda apart from the pepsi', '..., just not the coke', 'not the coke, but ...'."""
        noun, plural, members = self.kind(rng)
        out = frozenset(rng.sample(sorted(members), 2 if len(members) >= 4 and rng.random() < 0.25 else 1))
        left = members - out
        x = self.excluded_text(out, rng)
        a = f"{article(noun)} {noun}"
        other = "the other one" if len(left) == 1 and rng.random() < 0.5 else f"{article(noun)} other {noun}".replace(
            "a other", "another")
        d, dtext = self.dest(rng, user=0.7)
        r = rng.random()
        if r < 0.4:
            thing = rng.choice([f"any {noun} except {x}", f"any {noun} apart from {x}", f"any {noun} but {x}",
                                f"{a} that isn't {x}",
                                f"{a} other than {x}", f"{a} besides {x}", f"any {noun} other than {x}",
                                f"whichever {noun} isn't {x}", f"{a}, not {x}"])
            text = self.request(thing, d, dtext, rng)
        elif r < 0.75:
            base = self.request(rng.choice([a, f"any {noun}", f"one of the {plural}"]), d, dtext, rng)
            text = base + rng.choice([f", but not {x}", f", just not {x}", f", i don't want {x}", f", anything but {x}",
                                      f", whichever, just not {x}", f" - not {x} though", f", as long as it's not {x}",
                                      f", except {x}", f", but no {x}", f", not {x}"])
        else:
            rest = self.request(other if "other" in other and d == "user" else a, d, dtext, rng)
            text = rng.choice([f"not {x}, {rest}", f"no {x} please, {rest}", f"i don't want {x}, {rest}",
                               f"not {x} - {rest}", f"skip {x} and {rest}", f"forget {x}, {rest}"])
        return text, [("bring", left, d, 1)], not text.startswith(("not ", "no ", "i ", "skip ", "forget "))

    def _ruled_out(self, rng):
        """A trait or a sub-kind ruled out: 'a drink without sugar', 'nothing spicy, i can't ...'."""
        noun, plural, members = self.kind(rng)
        a = f"{article(noun)} {noun}"
        options = [(t, self.k.with_trait(t)) for t in self.ruled]
        options = [(t, s) for t, s in options if members & s and members - s]
        subs = [(n, p, s) for n, p, s in self.kinds if s < members]
        d, dtext = self.dest(rng, user=0.8)
        if subs and (not options or rng.random() < 0.3):
            n2, p2, out = rng.choice(subs)
            n2 = rng.choice(n2)
            p2 = rng.choice(p2)
            thing = rng.choice([f"{a} that isn't {article(n2)} {n2}", f"{a}, but no {p2}", f"any {noun} except {p2}",
                                f"{a} - not {article(n2)} {n2}", f"{a} other than {p2}"])
            text = self.request(thing, d, dtext, rng)
            return text, [("bring", members - out, d, 1)], True
        if not options:
            return self._except_named(rng)
        trait, out = rng.choice(options)
        said = self.ruled[trait]
        adj, noun2 = rng.choice(said["adjectives"]), rng.choice(said["nouns"])
        r = rng.random()
        if r < 0.45:
            thing = rng.choice([f"{a} without {noun2}", f"{a} with no {noun2}", f"{a} that isn't {adj}",
                                f"{a}, nothing {adj}", f"{a}, no {noun2}", f"a non-{adj} {noun}",
                                f"{a} that's not {adj}", f"{a} with no {noun2} in it"])
            text = self.request(thing, d, dtext, rng)
        elif r < 0.75:
            reason = rng.choice(said["reasons"])
            ask = self.request(a, d, dtext, rng)
            text = rng.choice([f"{reason}, so nothing {adj} - {ask}", f"{reason} so nothing {adj}, but {ask}",
                               f"{ask}, but nothing {adj}, {reason}", f"{reason}: {ask} without {noun2}",
                               f"{ask} - {reason}, so no {noun2}"])
        else:
            ask = self.request(a, d, dtext, rng)
            text = rng.choice([f"i don't want anything {adj}, {ask}", f"nothing {adj} please, {ask}",
                               f"no {noun2} for me, {ask}", f"i can't have {noun2}, {ask}",
                               f"{ask}, i don't want anything with {noun2}"])
        return text, [("bring", members - out, d, 1)], not text.startswith(("i ", "no", "it"))

    def _both_traits(self, rng):
        """'something sweet and healthy': what has both."""
        traits = [t for t in self.k.traits if t != "soda" and self.k.with_trait(t)]
        for _ in range(20):
            t1, t2 = rng.sample(traits, 2)
            s1, s2 = self.k.with_trait(t1), self.k.with_trait(t2)
            both = s1 & s2
            if both and both != s1 and both != s2:
                a1 = rng.choice([w for w in self.k.traits[t1] if " " not in w] or [t1])
                a2 = rng.choice(self.k.traits[t2])
                thing = rng.choice([f"something {a1} and {a2}", f"something that's {a1} and {a2}",
                                    f"something {a1} but also {a2}", f"something both {a1} and {a2}"])
                d, dtext = self.dest(rng, user=0.85)
                return self.request(thing, d, dtext, rng), [("bring", both, d, 1)], True
        return self._ruled_out(rng)

    def _every_except(self, rng):
        """'all the fruit except the orange': each of the rest, once."""
        noun, plural, members = self.kind(rng, 3, 4)
        out = rng.choice(sorted(members))
        x = self.excluded_text([out], rng)
        rest = members - {out}
        d, dtext = self.dest(rng, user=0.35)
        every = rng.choice([f"all the {plural}", f"all of the {plural}", f"every {noun}", f"each {noun}"])
        r = rng.random()
        if r < 0.6:
            thing = rng.choice([f"{every} except {x}", f"{every} but {x}", f"{every} apart from {x}",
                                f"{every} other than {x}", f"{every} besides {x}"])
            text = self.request(thing, d, dtext, rng)
        else:
            text = self.request(every, d, dtext, rng) + rng.choice(
                [f", but keep {x} where it is", f", leave {x}", f", except {x}", f", but not {x}",
                 f" - {x} stays"])
        return text, [("bring", rest, d, len(rest))], True

    def _some_of(self, rng):
        """'any two drinks', 'a couple of snacks': that many of the kind."""
        noun, plural, members = self.kind(rng, 3)
        n = rng.choice([2, 2, 3]) if len(members) >= 3 else 2
        num = NUMBER[n]
        d, dtext = self.dest(rng, user=0.7)
        thing = rng.choice([f"any {num} {plural}", f"{num} {plural}", f"{num} of the {plural}",
                            f"{num} {plural}, any {num}", f"{num} {plural}, whichever"]
                           + ([f"a couple of {plural}", f"a pair of {plural}"] if n == 2 else []))
        return self.request(thing, d, dtext, rng), [("bring", members, d, n)], True

    def _every(self, rng):
        """'both colas', 'throw all three sodas away': every member, counted or not."""
        noun, plural, members = rng.choice([x for x in self.kinds if len(x[2]) <= 4])
        plural = rng.choice(plural)
        n = len(members)
        how = rng.choice(ALL_OF[n] + ["all the", "all of the", "every one of the", "each of the"])
        d, dtext = self.dest(rng, user=0.45)
        return self.request(f"{how} {plural}", d, dtext, rng), [("bring", members, d, n)], True

    def _every_at(self, rng):
        """'all the snacks on the close counter': every member standing there, as found."""
        noun, plural, members = self.kind(rng)
        plural = rng.choice(plural)
        place = rng.choice(self.lx.surfaces)
        ptext = rng.choice(self.p.places[place])
        d = rng.choice([s for s in self.lx.surfaces if s != place] + ["trash can", "user"])
        dtext = "me" if d == "user" else rng.choice(self.p.places[d])
        n = rng.choice([1, 2, 2, 3])
        how = rng.choice(["all the", "every one of the", "the"] + ALL_OF.get(n, []))
        at = rng.choice(["on", "sitting on", "from", "off"])
        text = rng.choice([self.request(f"{how} {plural} {at} {ptext}", d, dtext, rng),
                           f"move {how} {plural} from {ptext} to {dtext}",
                           f"{how} {plural} {at} {ptext} need to go to {dtext}"])
        return text, [("clear", place, members, d, n)], True

    def _clear_except(self, rng):
        """'clear the table except the lime': whatever stands there but that object."""
        place = rng.choice(self.lx.surfaces)
        ptext = rng.choice(self.p.places[place])
        keep = rng.choice(sorted(self.k.all))
        x = self.excluded_text([keep], rng)
        d = rng.choice([s for s in self.lx.surfaces if s != place] + ["trash can"])
        dtext = rng.choice(self.p.places[d])
        but = rng.choice(["except", "but", "apart from", "other than"])
        text = rng.choice([f"clear {ptext} {but} {x}", f"move everything off {ptext} {but} {x}",
                           f"move everything on {ptext} {but} {x} to {dtext}",
                           f"take everything {but} {x} off {ptext} and put it on {dtext}",
                           f"clear off {ptext}, leave {x} there", f"tidy {ptext} but leave {x}",
                           f"throw away everything on {ptext} {but} {x}"])
        if "throw" in text:
            d = "trash can"
        return text, [("clear", place, self.k.all - {keep}, d, rng.choice([1, 2, 2, 3]))], True

    def _source_first(self, rng):
        """'there's a can on the table, bring it to me': where the thing is, then the request."""
        noun, plural, members = self.kind(rng)
        place = rng.choice(self.lx.surfaces)
        ptext = rng.choice(self.p.places[place])
        d, dtext = self.dest(rng, user=0.6)
        if d == place:
            d, dtext = "user", "me"
        a = f"{article(noun)} {noun}"
        there = rng.choice([f"there's {a} on {ptext}", f"i left {a} on {ptext}", f"you'll find {a} on {ptext}",
                            f"{ptext} has {a} on it", f"on {ptext} there's {a}"])
        ask = self.request("it", d, dtext, rng)
        return f"{there}{rng.choice([', ', ' - ', '; ', ', could you ', ', please '])}{ask}", \
            [("take_from", members, place, d)], False

    def _from_drawer(self, rng):
        """'take the bar out of the drawer and give it to me': the drawer as the source."""
        o = rng.choice(sorted(self.k.all))
        x = self.name(o, rng)
        d, dtext = self.dest(rng, user=0.6)
        if d == "drawer":
            d, dtext = "user", "me"
        then = self.request("it", d, dtext, rng)
        text = rng.choice([f"take {x} out of the drawer and {then}", f"get {x} from the drawer and {then}",
                           f"{x} is in the drawer, {then}", f"grab {x} out of the drawer and {then}",
                           f"pull {x} out of the drawer, then {then}", f"there's {x} in the drawer, {then}"])
        goals = [("in_drawer", frozenset([o])), ("bring", frozenset([o]), d, 1)]
        if rng.random() < 0.3:
            text += rng.choice([", and close the drawer behind you", " and shut the drawer", ", then close the drawer"])
            goals.append(("close",))
        return text, goals, True

    def _two_requests(self, rng):
        """Two requests in one: 'bring me the pepsi, then put the apple in the drawer', 'put the coke
        on the table and come back to me', 'bring me a drink and a piece of fruit'."""
        r = rng.random()
        if r < 0.35:
            o1, o2 = rng.sample(sorted(self.k.all), 2)
            d, dtext = self.dest(rng, user=0.6)
            both = f"{self.name(o1, rng)} and {self.name(o2, rng)}"
            text = self.request(both, d, dtext, rng)
            return text, [("bring", frozenset([o1]), d, 1), ("bring", frozenset([o2]), d, 1)], True
        if r < 0.5:
            (n1, _, s1), (n2, _, s2) = rng.sample([x for x in self.kinds if len(x[2]) <= 6], 2)
            if s1 & s2:
                return self._two_requests(rng)
            n1, n2 = rng.choice(n1), rng.choice(n2)
            text = self.request(f"{article(n1)} {n1} and {article(n2)} {n2}", "user", "me", rng)
            return text, [("bring", s1, "user", 1), ("bring", s2, "user", 1)], True
        o1, o2 = rng.sample(sorted(self.k.all), 2)
        d1, t1 = self.dest(rng, user=0.4)
        first = self.request(self.name(o1, rng), d1, t1, rng)
        goals = [("bring", frozenset([o1]), d1, 1)]
        if r < 0.7:
            second = rng.choice(["come back to me", "come back here", "return to me", "then come back",
                                 "come over to me", "wait by the table", "go to the far counter"])
            loc = {"wait by the table": "table", "go to the far counter": "far counter"}.get(second, "user")
            goals.append(("goto", loc))
        else:
            d2, t2 = self.dest(rng, user=0.4)
            second = self.request(self.name(o2, rng), d2, t2, rng)
            goals.append(("bring", frozenset([o2]), d2, 1))
        join = rng.choice([", then ", " and then ", ", and ", ". after that, ", " and ", "; "])
        text = first + join + second
        if rng.random() < 0.15:
            text = rng.choice(["tidy up: ", "two things: ", "a couple of things: "]) + text
        return text, goals, True

    def _named(self, rng):
        """The object by a brand, a look, a flavour or what it is made of."""
        r = rng.random()
        if r < 0.2:
            thing, members = self.flavoured(rng)
        elif r < 0.3:
            mat = rng.choice(["plastic", "metal", "aluminium"])
            cont = {"plastic": "bottle"}.get(mat, "can")
            members = frozenset(o for o in self.k.in_container(cont) if mat in self.k.obj[o]["material"])
            thing = rng.choice([f"something in a {mat} {cont}", f"the drink in the {mat} {cont}",
                                f"a {mat} {cont} of something"])
        else:
            o = rng.choice(sorted(self.k.all))
            thing, members = self.name(o, rng), frozenset([o])
        d, dtext = self.dest(rng)
        return self.request(thing, d, dtext, rng), [("bring", members, d, 1)], True

    def _need(self, rng):
        """Needs that take common sense, with what they rule out."""
        need = rng.choice(self.needs)
        members = frozenset().union(*(self.k.serves(s) for s in need["serves"]))
        for t in need.get("not", []):
            members -= self.k.with_trait(t)
        ask = rng.choice(["", "", "", ", can you help?", ", bring me something", ", what have you got?",
                          ", could you get me something", ", help me out"])
        return rng.choice(need["said"]) + ask, [("bring", members, "user", 1)], False

    def _statement(self, rng):
        """The request as a statement of where a thing belongs, or with a particle verb."""
        o = rng.choice(sorted(self.k.all))
        d, dtext = self.dest(rng, user=0.2)
        x = self.name(o, rng)
        if d == "trash can":
            text = rng.choice([f"throw {x} away", f"{x} should go in the bin", f"{x} goes in the trash",
                               f"{x} belongs in the bin", f"can {x} go in the trash?", f"toss {x} out"])
        elif d == "drawer":
            text = rng.choice([f"put {x} away", f"{x} goes in the drawer", f"{x} belongs in the drawer",
                               f"{x} should be put away in the drawer"])
        elif d == "user":
            text = rng.choice([f"i'll take {x}", f"{x} would be nice", f"{x} please", f"i could use {x}"])
        else:
            text = rng.choice([f"{x} should go on {dtext}", f"{x} belongs on {dtext}", f"{x} goes on {dtext}",
                               f"i'd like {x} on {dtext}", f"{x} needs to be on {dtext}"])
        return text, [("bring", frozenset([o]), d, 1)], False
