"""Requests as people make them, beyond the phrase grammar: objects named by what people know of
them (knowledge.json), needs that take common sense, exclusions, where a thing is taken from,
every member of a set, verbs of tidying and disposing, skills the kitchen does not have (so the
model learns to score skill texts it never saw), and the framing, filler and typing errors
around any request. Each request comes with its goals in the planner's goal language
(dialogues.Planner).
"""
import json
import os

from lexicon import OBJECT_NOUNS, RESERVED, article

KNOWLEDGE_FILE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "knowledge.json")

# Verbs of the skills plugged in to measure the model on skill texts it never saw
# (bench/plugins): neither they nor their WordNet synonyms appear in any invented skill.
HELD_OUT_SKILL_VERBS = {"wipe", "empty", "wave", "shake", "weigh", "sweep"}

# Skills the kitchen does not have, as a plugin could add them: a verb phrase and what it acts
# on. "{x}" is an object of the kitchen or one of INVENTED_THINGS, "{l}" a location.
INVENTED_SKILLS = [
    ("polish {x}", ["shine {x}", "buff {x}", "make {x} shine"]),
    ("scan {x}", ["scan the barcode of {x}", "read the label on {x}"]),
    ("inspect {x}", ["check {x}", "look over {x}", "examine {x}"]),
    ("photograph {x}", ["take a picture of {x}", "snap a photo of {x}"]),
    ("rinse {x}", ["wash {x}", "run {x} under water"]),
    ("peel {x}", ["take the peel off {x}", "skin {x}"]),
    ("slice {x}", ["cut {x}", "cut up {x}", "chop {x}"]),
    ("squeeze {x}", ["press {x}", "give {x} a squeeze"]),
    ("open {x}", ["crack open {x}", "pop {x} open"]),
    ("chill {x}", ["cool {x}", "put {x} on ice", "make {x} cold"]),
    ("warm up {x}", ["heat {x}", "heat up {x}", "microwave {x}"]),
    ("label {x}", ["put a label on {x}", "tag {x}"]),
    ("count {x}", ["tell me how many {x} there are", "do a count of {x}"]),
    ("spin {x}", ["rotate {x}", "twirl {x}", "turn {x} around"]),
    ("stack {x}", ["pile up {x}", "put {x} in a pile"]),
    ("tap {x}", ["knock on {x}", "touch {x}"]),
    ("point at {x}", ["show me {x}", "point to {x}", "indicate {x}"]),
    ("fold {x}", ["fold up {x}", "crease {x}"]),
    ("water {x}", ["give {x} some water", "pour water on {x}"]),
    ("fill {x}", ["fill up {x}", "top up {x}", "refill {x}"]),
    ("unplug {x}", ["pull the plug of {x}", "disconnect {x}"]),
    ("charge {x}", ["plug in {x}", "put {x} on charge"]),
    ("turn on {x}", ["switch on {x}", "start {x}"]),
    ("turn off {x}", ["switch off {x}", "shut off {x}"]),
    ("dust {l}", ["get the dust off {l}", "remove the dust from {l}"]),
    ("vacuum near {l}", ["hoover near {l}", "run the vacuum by {l}"]),
    ("mop {l}", ["mop the floor by {l}", "give {l} a mop"]),
    ("scrub {l}", ["give {l} a scrub", "scour {l}"]),
    ("disinfect {l}", ["sanitize {l}", "sterilize {l}"]),
    ("set {l}", ["lay {l}", "get {l} ready for dinner"]),
    ("decorate {l}", ["make {l} look nice", "dress up {l}"]),
    ("measure {l}", ["take the measurements of {l}", "find out how big {l} is"]),
    ("guard {l}", ["keep watch over {l}", "stand guard at {l}"]),
    ("patrol the kitchen", ["do a round of the kitchen", "walk around the kitchen"]),
    ("greet the user", ["say hello to me", "say hi to me"]),
    ("bow to the user", ["take a bow", "bow to me"]),
    ("nod to the user", ["nod at me", "give me a nod"]),
    ("dance", ["do a dance", "show me your dance moves", "boogie"]),
    ("play a song", ["play some music", "put on a tune"]),
    ("tell a joke", ["make me laugh", "say something funny"]),
    ("take out the recycling", ["bring the recycling out", "carry out the recycling"]),
    ("lock the drawer", ["secure the drawer", "lock up the drawer"]),
    ("knock on the drawer", ["rap on the drawer", "tap the drawer"]),
    ("feed the cat", ["give the cat its food", "feed the kitty"]),
    ("open the window", ["crack the window", "let some air in"]),
    ("close the window", ["shut the window"]),
    ("turn on the lights", ["switch the lights on", "light up the room"]),
    ("turn off the lights", ["switch the lights off", "kill the lights"]),
    ("start the dishwasher", ["run the dishwasher", "switch on the dishwasher"]),
    ("load the dishwasher", ["put the dishes in the dishwasher", "fill the dishwasher"]),
    ("make coffee", ["brew some coffee", "put the coffee on", "get a coffee going"]),
    ("boil the kettle", ["put the kettle on", "heat some water"]),
    ("toast the bread", ["make some toast", "put bread in the toaster"]),
]
INVENTED_THINGS = ["the plant", "the lamp", "the towel", "the cup", "the mug", "the plate", "the bowl", "the kettle",
                   "the phone", "the chair", "the toaster", "the vase", "the dishes", "the jar", "the box", "the shelf",
                   "the fridge", "the napkins", "the glass", "the tray"]


def load_knowledge(path=KNOWLEDGE_FILE):
    with open(path) as f:
        return json.load(f)


def _no_reserved(text):
    return not (set(text.replace(",", " ").split()) & RESERVED)


class Knowledge:
    """Descriptions of sets of objects from what people know of them: [(phrase, frozenset)]."""

    def __init__(self, lexicon, data):
        self.lx = lexicon
        objects = data["objects"]
        missing = [o for o in lexicon.objects if o not in objects]
        if missing:
            raise ValueError(f"knowledge.json has nothing on {missing}")
        self.obj = objects
        self.traits = data["traits"]
        self.containers = data["containers"]
        self.categories = data["categories"]
        self.needs = data["needs"]
        self.data = data
        self.all = frozenset(lexicon.objects)
        # Computed once: every request drawn names objects.
        self._names = self._unique_names({})
        self._more_names = self._unique_names(
            {o: data.get("brands", {}).get(o, []) + data.get("looks", {}).get(o, []) for o in lexicon.objects})

    def with_trait(self, trait):
        return frozenset(o for o in self.lx.objects if trait in self.obj[o]["traits"])

    def in_category(self, category):
        return frozenset(o for o in self.lx.objects if self.lx.category[o] == category)

    def in_container(self, container):
        return frozenset(o for o in self.lx.objects if self.obj[o]["container"] == container)

    def serves(self, key):
        return self.with_trait(key[6:]) if key.startswith("trait:") else self.in_category(key)

    def names(self, o, brands_and_looks=False):
        """Every way to name the object alone: the lexicon's nouns and the other names, and with
        `brands_and_looks` knowledge.json's brands and looks as well."""
        return (self._more_names if brands_and_looks else self._names)[o]

    def _unique_names(self, more):
        """{object: its names that no other object has}, from the nouns, the names and `more`."""
        said = {o: [n.split(":")[0] for n in OBJECT_NOUNS[o]] + self.obj[o]["names"] + more.get(o, [])
                for o in self.lx.objects}
        return {o: [n for n in dict.fromkeys(said[o]) if not any(n in said[p] for p in self.lx.objects if p != o)]
                for o in self.lx.objects}

    def descriptions(self):
        """(phrase after 'the' or 'a', objects) pairs: colour, container, material, flavour, trait."""
        d = []
        by = {}
        for o in self.lx.objects:
            k = self.obj[o]
            cont = self.containers[k["container"]]
            for c in k["colour"]:
                for n in cont:
                    by.setdefault(f"{c} {n}", set()).add(o)
                by.setdefault(f"{c} one", set()).add(o)
            for m in k["material"]:
                for n in cont:
                    by.setdefault(f"{m} {n}", set()).add(o)
            for fl in k["flavour"]:
                for n in cont + ["one"]:
                    by.setdefault(f"{fl} {n}", set()).add(o)
            for t in k["traits"]:
                for adj in self.traits.get(t, []):
                    if " " not in adj:
                        by.setdefault(f"{adj} one", set()).add(o)
                        for n in cont:
                            by.setdefault(f"{adj} {n}", set()).add(o)
        for phrase, members in sorted(by.items()):
            if _no_reserved(phrase):
                d.append((phrase, frozenset(members)))
        return d

    def trait_phrases(self):
        """('something fizzy', objects) and ('a drink with caffeine', objects) pairs."""
        out = []
        for trait, adjs in sorted(self.traits.items()):
            if trait == "soda":  # nouns, not adjectives: said through category_word
                continue
            members = self.with_trait(trait)
            if not members:
                continue
            for adj in adjs:
                if not _no_reserved(adj):
                    continue
                out.append((f"something {adj}", members))
                for cat, nouns in self.categories.items():
                    inside = members & self.in_category(cat)
                    if inside and inside != members or inside == members:
                        for n in nouns[:2]:
                            if inside:
                                phrase = f"{article(n)} {n} {adj}" if " " in adj else f"{article(adj)} {adj} {n}"
                                out.append((phrase, inside))
        return out


def typo(word, rng):
    """One typing or spelling error in a word of four letters or more (now and then none: a key
    next to a letter it has no neighbour for, or two equal letters swapped)."""
    if len(word) < 4 or not word.isalpha():
        return word
    i = rng.randrange(1, len(word) - 1)
    r = rng.random()
    if r < 0.25:
        return word[:i] + word[i + 1:]                           # a letter dropped
    if r < 0.45:
        return word[:i] + word[i] + word[i:]                     # a letter doubled
    if r < 0.65:
        return word[:i - 1] + word[i] + word[i - 1] + word[i + 1:]  # two swapped
    if r < 0.85:
        near = {"a": "s", "s": "a", "e": "r", "r": "e", "i": "o", "o": "i", "n": "m", "m": "n", "t": "y",
                "y": "t", "c": "v", "l": "k", "p": "o", "u": "i", "d": "s", "g": "h", "h": "g", "b": "v"}
        return word[:i] + near.get(word[i], word[i]) + word[i + 1:]  # a neighbouring key
    sounds = [("ie", "y"), ("y", "ie"), ("le", "el"), ("ph", "f"), ("ck", "k"), ("ee", "ea"), ("ea", "ee"),
              ("s", "z"), ("c", "k"), ("ble", "bel"), ("ge", "j"), ("tion", "shun")]
    for a, b in rng.sample(sounds, len(sounds)):
        if a in word[1:]:
            j = word.index(a, 1)
            return word[:j] + b + word[j + len(a):]
    return word[:i] + word[i + 1:]


def misspell(text, rng):
    """The text with one or two words mistyped, as people type on a phone."""
    words = text.split(" ")
    spots = [i for i, w in enumerate(words) if len(w) >= 4 and w.isalpha()]
    if not spots:
        return text
    for i in rng.sample(spots, min(len(spots), 1 if rng.random() < 0.7 else 2)):
        words[i] = typo(words[i], rng)
    return " ".join(words)


QUESTIONS = ["how would you {r}?", "could you {r}?", "can you {r}?", "would you mind if you {r}?",
             "would you {r}?", "is it possible to {r}?", "do you think you could {r}?", "will you {r}?",
             "any chance you could {r}?", "could you please {r}?", "how about you {r}?"]
WISHES = ["i'd like you to {r}", "i want you to {r}", "i need you to {r}", "i would love it if you could {r}",
          "it would be great if you could {r}", "i'd appreciate it if you'd {r}", "your task is to {r}",
          "go ahead and {r}", "please {r}", "i'd really like you to {r}"]
CONTEXT = ["i'm done with this, {r}", "my friend is coming over, {r}", "we have guests tonight, so {r}",
           "i'm working from home today, {r}", "before you do anything else, {r}", "when you get a moment, {r}",
           "ok so, {r}", "alright, {r}", "hey there, {r}", "listen, {r}", "um, {r}", "so, {r}",
           "i'm about to watch a movie, {r}", "it's been a long day, {r}", "i'm in a hurry, {r}",
           "good morning! {r}", "hello robot, {r}", "i'm back from work, {r}", "quick favor: {r}",
           "the kids are asleep, so quietly {r}", "if it's not too much trouble, {r}"]
FILLER = ["{r}, please", "{r}, thanks", "{r}, thank you so much", "{r} when you get a chance",
          "{r}, that would be great", "{r} if you don't mind", "{r}, cheers", "{r} asap", "{r} for me",
          "{r}, okay?", "{r} real quick", "{r}, i'd appreciate it", "{r}, please and thank you"]


def frame(text, imperative, rng):
    """The request as people wrap it. `imperative`: it reads as a command ("bring me ..."), so it
    can be asked as a question or a wish; other requests only take context and filler."""
    imperative = imperative and not text.startswith(("i ", "i'", "can i", "could i", "may i", "no ", "not "))
    r = rng.random()
    if imperative and r < 0.35:
        text = rng.choice(QUESTIONS).format(r=text)
    elif imperative and r < 0.6:
        text = rng.choice(WISHES).format(r=text)
    elif r < 0.85:
        text = rng.choice(CONTEXT).format(r=text)
    if rng.random() < 0.35 and not text.endswith("?"):
        text = rng.choice(FILLER).format(r=text)
    return text


class Kinds:
    """Requests of several kinds, each drawn by a method `_<kind>(rng)`, chosen by KINDS's weights."""

    KINDS = {}

    def sample(self, rng):
        kind = rng.choices(list(self.KINDS), list(self.KINDS.values()))[0]
        return getattr(self, "_" + kind)(rng)


class People(Kinds):
    """Requests of the classes the phrase grammar lacks: (text, goals, imperative)."""

    KINDS = {"described": 2.0, "need": 1.5, "exclude": 1.2, "source": 1.2, "every": 1.2, "clear": 0.8,
             "verbs": 1.5, "goto": 0.8, "find": 0.5, "hold": 0.6, "invented": 1.6, "invented_then": 0.5}

    def __init__(self, lexicon, knowledge=None):
        self.lx = lexicon
        self.k = Knowledge(lexicon, knowledge or load_knowledge())
        self.desc = self.k.descriptions()
        self.traits = self.k.trait_phrases()
        self.places = {"close counter": ["the close counter", "the counter by the drawer", "the near counter",
                                         "the first counter", "the left counter"],
                       "far counter": ["the far counter", "the other counter", "the counter at the end",
                                       "the right counter", "the counter furthest away"],
                       "table": ["the table", "the kitchen table", "the dining table"],
                       "user": ["me", "the user"],
                       "trash can": ["the trash can", "the bin", "the garbage can", "the waste basket",
                                     "the trash", "the garbage"]}
        self.surfaces = lexicon.surfaces

    # -- naming ------------------------------------------------------------------------------
    def name(self, o, rng):
        return "the " + rng.choice(self.k.names(o))

    def describe(self, rng, objects=None):
        """(phrase, set): an object or a set of them as a person would name it."""
        r = rng.random()
        if objects is None and r < 0.45:
            phrase, members = rng.choice(self.desc)
            return ("the " if rng.random() < 0.6 else f"{article(phrase)} ") + phrase, members
        if objects is None and r < 0.8:
            return rng.choice(self.traits)
        o = rng.choice(sorted(objects or self.lx.objects))
        return self.name(o, rng), frozenset([o])

    def category_word(self, members, rng):
        """A plural word for a set, if one fits exactly: "drinks", "cans", "fruit", ..."""
        for cat in ("drink", "fruit", "snack"):
            if members == self.k.in_category(cat):
                return rng.choice({"drink": ["drinks", "beverages"], "fruit": ["fruit", "fruits", "pieces of fruit"],
                                   "snack": ["snacks"]}[cat])
        for trait, word in (("soda", ["sodas", "soft drinks"]), ("chips", ["chips", "bags of chips", "crisps"]),
                            ("bar", ["bars", "snack bars"]), ("citrus", ["citrus fruits", "citrus"])):
            if members == self.k.with_trait(trait):
                return rng.choice(word)
        if members == self.k.in_container("can"):
            return rng.choice(["cans", "tins", "canned drinks"])
        if members == self.k.in_container("bottle"):
            return rng.choice(["bottles", "bottled drinks"])
        return None

    def dest(self, rng, allow_user=True):
        choices = self.surfaces + ["trash can"] + (["user", "user"] if allow_user else [])
        d = rng.choice(choices)
        return d, rng.choice(self.places[d])

    def destination_request(self, thing, d, dtext, rng):
        if d == "user":
            return rng.choice([f"bring me {thing}", f"get me {thing}", f"fetch {thing} for me", f"hand me {thing}",
                               f"can i have {thing}", f"i'd like {thing}", f"i want {thing}", f"deliver {thing} to me",
                               f"hand over {thing}", f"pass me {thing}", f"bring {thing} over to me",
                               f"go grab {thing} for me", f"i need {thing}"])
        if d == "trash can":
            return rng.choice([f"throw away {thing}", f"put {thing} in {dtext}", f"recycle {thing}",
                               f"compost {thing}", f"bin {thing}", f"get rid of {thing}", f"dispose of {thing}",
                               f"toss {thing} in {dtext}", f"chuck {thing}", f"trash {thing}",
                               f"take {thing} to {dtext}", f"drop {thing} in {dtext}", f"junk {thing}"])
        return rng.choice([f"put {thing} on {dtext}", f"move {thing} to {dtext}", f"take {thing} to {dtext}",
                           f"bring {thing} to {dtext}", f"carry {thing} over to {dtext}",
                           f"set {thing} down on {dtext}", f"place {thing} on {dtext}",
                           f"restock {dtext} with {thing}", f"deliver {thing} to {dtext}",
                           f"relocate {thing} to {dtext}", f"leave {thing} on {dtext}"])

    # -- kinds ------------------------------------------------------------------------------
    def _described(self, rng):
        thing, members = self.describe(rng)
        d, dtext = self.dest(rng)
        return self.destination_request(thing, d, dtext, rng), [("bring", members, d, 1)], True

    def _need(self, rng):
        need = rng.choice(self.k.needs)
        members = frozenset().union(*(self.k.serves(s) for s in need["serves"]))
        said = rng.choice(need["said"])
        ask = rng.choice(["", "", ", can you help?", ", bring me something", ". got anything?",
                          ", what do you have?", ", help me out", ". could you get me something?",
                          ", any ideas?", ", please bring something"])
        return said + ask, [("bring", members, "user", 1)], False

    def _exclude(self, rng):
        cats = [("drink", self.k.in_category("drink")), ("snack", self.k.in_category("snack")),
                ("fruit", self.k.in_category("fruit"))]
        r = rng.random()
        if r < 0.3:
            # "anything but fruit": the food and drink of the kitchen less one category
            food = self.k.all - self.k.in_category("cleaning")
            name, excluded = rng.choice(cats)
            word = self.category_word(excluded, rng) or name
            base, base_text = food, rng.choice(["anything", "something", "whatever you have", "any snack or drink"])
            text = rng.choice([f"{base_text} but {word}", f"{base_text} except {word}",
                               f"{base_text} that isn't {word}", f"no {word}, {base_text} else",
                               f"{base_text} other than {word}"])
            members = base - excluded
        else:
            cat_name, base = rng.choice(cats)
            excluded_one = rng.choice(sorted(base))
            other_text, other = self.name(excluded_one, rng), frozenset([excluded_one])
            trait_sets = [(t, self.k.with_trait(t) & base) for t in self.traits_of(base)]
            trait_sets = [(t, s) for t, s in trait_sets if s and s != base]
            if trait_sets and rng.random() < 0.4:
                t, other = rng.choice(trait_sets)
                adj = rng.choice(self.traits[t]) if t in self.traits else t
                other_text = f"anything {adj}" if " " not in adj else f"anything {adj}"
            noun = rng.choice(self.k.categories[cat_name][:2])
            members = base - other
            if not members:
                return self._described(rng)
            text = rng.choice([f"{article(noun)} {noun}, but not {other_text}",
                               f"{article(noun)} {noun} that isn't {other_text}",
                               f"not {other_text}, {article(noun)} other {noun}",
                               f"any {noun} except {other_text}", f"{article(noun)} {noun} other than {other_text}",
                               f"i don't want {other_text}, just {article(noun)} {noun}",
                               f"{article(noun)} {noun} - no {other_text}"])
        give = rng.choice(["bring me ", "get me ", "i'd like ", "can i have ", "", "fetch me ", "grab me "])
        if text.startswith(("i ", "not ", "no ")):
            give = ""
        text = (give + text).replace(" a other ", " another ").replace(" an other ", " another ")
        return text, [("bring", members, "user", 1)], bool(give)

    def traits_of(self, members):
        return sorted({t for o in members for t in self.k.obj[o]["traits"]})

    def _source(self, rng):
        """Where an object is taken from, said: the plan goes there and picks what is there."""
        place = rng.choice(self.surfaces)
        ptext = rng.choice(self.places[place])
        if rng.random() < 0.5:
            cat = rng.choice(["drink", "snack", "fruit"])
            members = self.k.in_category(cat)
            noun = rng.choice({"drink": ["drink", "can", "bottle", "soda"], "snack": ["snack", "chips", "bar"],
                               "fruit": ["fruit", "piece of fruit"]}[cat])
            if noun in ("can", "bottle"):
                members = members & self.k.in_container(noun)
            elif noun == "soda":
                members = self.k.with_trait("soda")
            elif noun in ("chips", "bar"):
                members = self.k.with_trait(noun)
            thing = f"the {noun}"
        else:
            thing, members = self.describe(rng)
            if thing.startswith("something"):
                thing = "the one " + thing[len("something "):] if rng.random() < 0.3 else thing
        d, dtext = self.dest(rng)
        if d == place:
            return self._described(rng)
        at = rng.choice(["on", "from", "sitting on", "over on", "that's on", "off"])
        thing = f"{thing} {at} {ptext}"
        return self.destination_request(thing, d, dtext, rng), [("take_from", members, place, d)], True

    def _every(self, rng):
        sets = [(w, s) for w, s in ((self.category_word(s, rng), s) for s in (
            self.k.in_category("fruit"), self.k.in_category("snack"), self.k.with_trait("soda"),
            self.k.with_trait("chips"), self.k.with_trait("bar"), self.k.with_trait("citrus"),
            self.k.in_container("bottle"), self.k.in_container("can"))) if w and len(s) <= 4]
        word, members = rng.choice(sets)
        n = len(members)
        how = rng.choice(["all the", "all of the", "every one of the", "each of the", "all",
                          {2: "both", 3: "all three", 4: "all four"}[n], {2: "the two", 3: "the three", 4: "the four"}[n]])
        if how == "every" or how == "each":
            how += " of the"
        thing = f"{how} {word}"
        if rng.random() < 0.15:
            thing = rng.choice(["every", "each"]) + " " + word.rstrip("s") if word.endswith("s") else thing
        d, dtext = self.dest(rng)
        return self.destination_request(thing, d, dtext, rng), [("bring", members, d, n)], True

    def _clear(self, rng):
        """'everything on the table': whatever stands there, as found, to one place."""
        place = rng.choice(self.surfaces)
        ptext = rng.choice(self.places[place])
        d = rng.choice([s for s in self.surfaces if s != place] + ["trash can"])
        dtext = rng.choice(self.places[d])
        what = rng.choice(["everything", "all the stuff", "all the things", "whatever is", "every item"])
        r = rng.random()
        if r < 0.5:
            text = rng.choice([f"clear {ptext} onto {dtext}", f"clear off {ptext} and put it all on {dtext}",
                               f"tidy up {ptext} by moving everything to {dtext}",
                               f"move {what} on {ptext} to {dtext}", f"put {what} from {ptext} on {dtext}"])
        else:
            text = rng.choice([f"throw away {what} on {ptext}", f"bin {what} on {ptext}",
                               f"clear {ptext} into the trash", f"get rid of {what} on {ptext}"])
            d = "trash can"
        n = rng.choice([1, 2, 2, 3])
        return text, [("clear", place, self.k.all, d, n)], True

    def _verbs(self, rng):
        o = rng.choice(self.lx.objects)
        thing = self.name(o, rng)
        r = rng.random()
        if r < 0.3:
            text = rng.choice([f"stow {thing}", f"stow {thing} in the drawer", f"put {thing} away in the drawer",
                               f"tuck {thing} into the drawer", f"file {thing} away in the drawer"])
            return text, [("bring", frozenset([o]), "drawer", 1)], True
        if r < 0.45:
            return (rng.choice([f"let go of {thing}", f"drop {thing}", f"release {thing}", f"set {thing} down",
                                f"unhand {thing}"]),
                    [("held_named", frozenset([o])), ("held_to", None)], True)
        d, dtext = self.dest(rng)
        return self.destination_request(thing, d, dtext, rng), [("bring", frozenset([o]), d, 1)], True

    def _goto(self, rng):
        loc = rng.choice(self.lx.locations)
        where = rng.choice(self.places[loc]) if loc != "user" else rng.choice(["me", "where i am", "my spot"])
        verb = rng.choice(["drive over to", "head on over to", "swing by", "pop over to", "wander over to",
                           "roll to", "make your way over to", "get yourself over to", "go stand by", "park at",
                           "move over to", "scoot over to", "zip over to", "go on over to", "get over to",
                           "go and wait at", "proceed to", "drive to", "walk to", "go to"])
        if loc == "user" and rng.random() < 0.5:
            return rng.choice(["come over here", "come here", "come to me", "come find me", "over here please",
                               "come back to me", "return to me"]), [("goto", "user")], True
        return f"{verb} {where}", [("goto", loc)], True

    def _find(self, rng):
        thing, members = self.describe(rng)
        verb = rng.choice(["look around for", "hunt for", "search the kitchen for", "go look for", "locate",
                           "find out where", "see if you can find", "try to find", "go find", "track down"])
        text = f"{verb} {thing}" + (" is" if verb == "find out where" else "")
        return text, [("find", members)], True

    def _hold(self, rng):
        thing, members = self.describe(rng, None if rng.random() < 0.4 else self.lx.objects)
        verb = rng.choice(["grab hold of", "snatch", "pick up", "lift", "get hold of", "take hold of",
                           "pick", "scoop up", "go pick up", "hold on to", "grab"])
        return f"{verb} {thing}" + (" up" if verb == "pick" else ""), [("hold", members)], True

    def invented(self, rng):
        """(skill text, request text, location or None) of a skill the kitchen does not have."""
        verb, paraphrases = rng.choice(INVENTED_SKILLS)
        loc = None
        if "{l}" in verb:
            loc = rng.choice(self.surfaces)
            target = rng.choice(["the " + loc])
            fill = {"l": target}
        else:
            pool = INVENTED_THINGS + ["the " + o for o in self.lx.objects]
            fill = {"x": rng.choice(pool)}
        skill = verb.format(**fill)
        said = skill if rng.random() < 0.5 else rng.choice(paraphrases).format(**fill)
        return skill, said, loc

    def _invented(self, rng):
        skill, said, loc = self.invented(rng)
        return said, [("skill", skill, loc)], True

    def _invented_then(self, rng):
        skill, said, loc = self.invented(rng)
        thing, members = self.describe(rng)
        first = rng.random() < 0.5
        other = self.destination_request(thing, "user", "me", rng)
        join = rng.choice([" and then ", ", then ", " and ", ". after that, "])
        goals = [("skill", skill, loc)]
        goals = goals + [("bring", members, "user", 1)] if first else [("bring", members, "user", 1)] + goals
        return (said + join + other) if first else (other + join + said), goals, True


def held_out_verb(text):
    return bool(set(text.split()) & HELD_OUT_SKILL_VERBS)


assert not any(held_out_verb(v) or any(held_out_verb(p) for p in ps) for v, ps in INVENTED_SKILLS)
