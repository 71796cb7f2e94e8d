"""A small reader of the WordNet database files (Debian wordnet-base, /usr/share/wordnet).

Only what the dialogue generator needs: a lemma's synsets in sense order, a synset's lemmas,
its hypernyms, hyponyms and "similar to" adjectives.
"""
import os

WORDNET_DIR = os.environ.get("SAYCAN_WORDNET_DIR", "/usr/share/wordnet")
POS_FILES = {"n": "noun", "v": "verb", "a": "adj", "r": "adv"}


class Synset:
    __slots__ = ("pos", "offset", "lemmas", "pointers", "gloss")

    def __init__(self, pos, offset, lemmas, pointers, gloss):
        self.pos, self.offset, self.lemmas, self.pointers, self.gloss = pos, offset, lemmas, pointers, gloss

    def __repr__(self):
        return f"Synset({self.pos}:{self.offset} {'/'.join(self.lemmas)})"


class WordNet:
    def __init__(self, directory=WORDNET_DIR):
        if not os.path.exists(os.path.join(directory, "data.noun")):
            raise FileNotFoundError(f"{directory}/data.noun: WordNet not found (apt-get install wordnet-base)")
        self.directory = directory
        self._data = {}
        self._index = {}
        self._cache = {}

    def _load(self, pos):
        if pos in self._data:
            return
        name = POS_FILES[pos]
        with open(os.path.join(self.directory, "data." + name), "rb") as f:
            self._data[pos] = f.read()
        index = {}
        with open(os.path.join(self.directory, "index." + name), encoding="latin-1") as f:
            for line in f:
                if line.startswith("  "):
                    continue
                fields = line.split()
                lemma, n_synsets = fields[0], int(fields[2])
                index[lemma] = [int(o) for o in fields[-n_synsets:]]
        self._index[pos] = index

    def synset_at(self, pos, offset):
        # Adjective satellites ("s") live in data.adj.
        pos = "a" if pos == "s" else pos
        key = (pos, offset)
        if key in self._cache:
            return self._cache[key]
        self._load(pos)
        data = self._data[pos]
        end = data.index(b"\n", offset)
        line = data[offset:end].decode("latin-1")
        head, _, gloss = line.partition(" | ")
        fields = head.split()
        n_words = int(fields[3], 16)
        lemmas = [fields[4 + 2 * i].split("(")[0].replace("_", " ") for i in range(n_words)]
        at = 4 + 2 * n_words
        n_pointers = int(fields[at])
        pointers = []
        for i in range(n_pointers):
            symbol, target, target_pos = fields[at + 1 + 4 * i: at + 4 + 4 * i]
            pointers.append((symbol, target_pos, int(target)))
        synset = Synset(pos, offset, lemmas, pointers, gloss.strip())
        self._cache[key] = synset
        return synset

    def synsets(self, lemma, pos):
        self._load(pos)
        return [self.synset_at(pos, o) for o in self._index[pos].get(lemma.replace(" ", "_"), [])]

    def synset(self, lemma, pos, sense=1):
        found = self.synsets(lemma, pos)
        if len(found) < sense:
            raise KeyError(f"WordNet has no sense {sense} of {pos} '{lemma}'")
        return found[sense - 1]

    def related(self, synset, symbols):
        return [self.synset_at(p, o) for s, p, o in synset.pointers if s in symbols]

    def hypernyms(self, synset):
        return self.related(synset, ("@", "@i"))

    def hyponyms(self, synset):
        return self.related(synset, ("~", "~i"))

    def similar(self, synset):
        return self.related(synset, ("&",))

    def closure(self, synset, step, depth):
        """Synsets reachable by up to `depth` applications of `step` (not including `synset`)."""
        seen, frontier, out = {synset.offset}, [synset], []
        for _ in range(depth):
            nxt = []
            for s in frontier:
                for t in step(s):
                    if t.offset not in seen:
                        seen.add(t.offset)
                        out.append(t)
                        nxt.append(t)
            frontier = nxt
        return out
