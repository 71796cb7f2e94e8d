"""The words the dialogue generator uses for the kitchen's objects, places and actions.

Object names, categories and locations come from the scene file; the ways of saying them are
written here and widened with WordNet: synonyms of the verbs (discard: throw out, toss, ...),
hypernyms of the objects (potato chip -> snack food), adjectives similar to the needs people
state (hungry: famished, ravenous, ...). WordNet lemmas pass through STOP, which drops senses
that are wrong in a kitchen ("put away" is a synonym of discard there).

Words in RESERVED never appear in generated text: they are kept for evaluating how the model
copes with words it never saw.
"""
import json

from wordnet import WordNet

RESERVED = {"parched", "crunchy"}

STOP = {
    # discard.v.01 / other verb lemmas that mean something else in a kitchen
    "put away", "cast aside", "cast out", "cast away", "fling", "dispose", "convey",
    "prehend", "clutch", "snaffle", "take hold of", "pose", "position", "lay",
    # hypernyms too general or too technical to name a thing to bring
    "dish", "food", "nutrient", "liquid", "binary compound", "pome", "false fruit",
    "produce", "green goods", "green groceries", "garden truck", "reproductive structure",
    "absorbent material", "absorbent", "helping", "portion", "serving", "drinkable", "potable",
    "h2o", "dope", "tonic", "soda water", "meal", "repast", "collation", "saratoga chip",
    "citrous fruit", "chip", "crisp", "cookie", "cooky", "biscuit", "candy", "confect",
    "ash bin", "ash-bin", "ashbin", "ashcan", "trash barrel", "bin",
    "empty-bellied", "esurient", "sharp-set", "supperless", "athirst",
    "all in", "beat", "dead", "aweary", "blear", "bleary-eyed", "blear-eyed", "world-weary",
    "burned-out", "burnt-out", "careworn", "drawn", "haggard", "raddled", "worn", "bored",
    "aliment", "alimentation", "nourishment", "nutriment", "nutrition", "sustenance", "victuals",
    "fluid", "material", "sorbent", "sorbent material", "stuff", "substance", "solid food",
    "bleary", "drooping", "flagging", "fagged", "played out", "washed-out", "worn-out", "footsore",
    "jaded", "wearied", "ragged", "travel-worn", "unrefreshed", "unrested", "whacked", "spent",
    "acerb", "acerbic", "astringent", "acetose", "acetous", "vinegary", "vinegarish", "acid",
    "acidulent", "acidulous", "lemonlike", "subacid", "catch",
    "effervescing", "spumy", "foaming", "foamy", "frothy", "charged", "aerated", "bubbling",
} | RESERVED


def article(noun):
    return "an" if noun[0] in "aeiou" else "a"


class Lexicon:
    def __init__(self, scene_path, wordnet=None):
        with open(scene_path) as f:
            scene = json.load(f)
        self.objects = [o["name"] for o in scene["objects"]]
        self.category = {o["name"]: o["category"] for o in scene["objects"]}
        self.locations = [l["name"] for l in scene["locations"]]
        self.surfaces = [l["name"] for l in scene["locations"] if "surface" in l]
        self.drawer_location = scene["drawers"][0]["location"] if scene.get("drawers") else None
        self.start = scene.get("start", self.locations[0])
        self.wn = wordnet or WordNet()
        self._check()

    def _check(self):
        for table in (OBJECT_NOUNS,):
            for name in table:
                if name not in self.objects:
                    raise ValueError(f"lexicon names '{name}', which the scene does not have")
        missing = [o for o in self.objects if o not in OBJECT_NOUNS]
        if missing:
            raise ValueError(f"lexicon has no words for {missing}")

    def members(self, category):
        return frozenset(o for o in self.objects if self.category[o] == category)

    def lemmas(self, lemma, pos, sense=1, also=()):
        """Lemmas of one WordNet sense (plus extra senses `also`), without STOP words."""
        synsets = [self.wn.synset(lemma, pos, sense)] + [self.wn.synset(l, pos, s) for l, s in also]
        out = []
        for s in synsets:
            for l in s.lemmas:
                l = l.lower()
                if l not in STOP and l not in out:
                    out.append(l)
        return out

    def similar_adjectives(self, lemma, sense=1):
        s = self.wn.synset(lemma, "a", sense)
        out = [l for l in s.lemmas]
        for t in self.wn.similar(s):
            out += t.lemmas
        return [l for l in dict.fromkeys(x.lower() for x in out) if l not in STOP]

    def hypernym_nouns(self):
        """For every WordNet hypernym (up to three levels) of the objects' senses, the set of
        objects under it: {"snack food": {kettle chips, ...}, "citrus": {orange, lime}}."""
        under = {}
        for obj, anchors in OBJECT_SENSES.items():
            for lemma, sense in anchors:
                s = self.wn.synset(lemma, "n", sense)
                for h in [s] + self.wn.closure(s, self.wn.hypernyms, 3):
                    for l in h.lemmas:
                        l = l.lower()
                        if l in STOP or l in OBJECT_WORDS:
                            continue
                        under.setdefault(l, set()).add(obj)
        return {k: frozenset(v) for k, v in under.items()}


# How each object is called: "noun:c" is counted ("a coke"), "noun:m" mass or plural ("some tea").
OBJECT_NOUNS = {
    "coke can": ["coke:c", "coke can:c", "can of coke:c", "coca-cola:c", "coca-cola can:c"],
    "pepsi can": ["pepsi:c", "pepsi can:c", "can of pepsi:c", "pepsi cola:c"],
    "7up can": ["7up:c", "7up can:c", "can of 7up:c", "seven up:c", "7-up:c"],
    "redbull can": ["redbull:c", "red bull:c", "redbull can:c", "can of red bull:c", "red bull can:c"],
    "water bottle": ["water bottle:c", "bottle of water:c", "water:m", "bottled water:m"],
    "tea bottle": ["tea bottle:c", "bottle of tea:c", "iced tea:m", "bottled tea:m", "tea:m"],
    "apple": ["apple:c"],
    "orange": ["orange:c"],
    "lime": ["lime:c"],
    "kettle chips": ["kettle chips:m", "bag of kettle chips:c", "kettle crisps:m", "packet of kettle chips:c"],
    "jalapeno chips": ["jalapeno chips:m", "bag of jalapeno chips:c", "jalapeno crisps:m", "packet of jalapeno chips:c"],
    "rice chips": ["rice chips:m", "bag of rice chips:c", "rice crisps:m", "packet of rice chips:c"],
    "energy bar": ["energy bar:c"],
    "rxbar blueberry": ["rxbar:c", "rxbar blueberry:c", "blueberry rxbar:c", "rx bar:c"],
    "sponge": ["sponge:c", "kitchen sponge:c", "dish sponge:c"],
}
OBJECT_WORDS = {n.split(":")[0] for forms in OBJECT_NOUNS.values() for n in forms}

# WordNet senses of the objects, for their hypernyms.
OBJECT_SENSES = {
    "coke can": [("cola", 2), ("soda", 2)], "pepsi can": [("cola", 2), ("soda", 2)], "7up can": [("soda", 2)],
    "redbull can": [("soft drink", 1)], "water bottle": [("drinking water", 1)],
    "tea bottle": [("iced tea", 1)], "apple": [("apple", 1)], "orange": [("orange", 1)],
    "lime": [("lime", 6)], "kettle chips": [("potato chip", 1)], "jalapeno chips": [("potato chip", 1)],
    "rice chips": [("snack food", 1)], "energy bar": [("snack food", 1)], "rxbar blueberry": [("snack food", 1)],
    "sponge": [("sponge", 1)],
}
