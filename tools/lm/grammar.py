"""Tiny phrase grammar: every instruction the generator writes is drawn from one of these
trees, and every tree compiles to a regular expression over normalised text, so a test can
decide whether any given sentence is an instance of a template (see check_contamination.py).

A node samples (text, meaning); Seq combines the meanings of its parts with a function.
"""
import contextlib
import hashlib
import re

_NON_WORD = re.compile(r"[^a-z0-9']+")


def normalise(text):
    """Lower case, punctuation and hyphens to spaces, single spaces, one trailing space."""
    words = _NON_WORD.sub(" ", text.lower().replace("\u2019", "'")).split()
    return "".join(w + " " for w in words)


class Node:
    def sample(self, rng):
        raise NotImplementedError

    def regex(self):
        raise NotImplementedError


class Lit(Node):
    def __init__(self, text, meaning=None):
        self.text, self.meaning = text, meaning

    def sample(self, rng):
        return self.text, self.meaning

    def regex(self):
        return re.escape(normalise(self.text))


# Phrases taken out of the grammar: {(node key, normalised phrase)}; see reserve().
_reserved = set()
# How many phrases each template node was written with, by key: taking a phrase out of a node
# of many costs the generator less variety than out of a node of few.
node_sizes = {}


# The context the nodes built now are written for (see written_for).
_context = [""]


@contextlib.contextmanager
def written_for(name):
    """Nodes built inside are keyed apart from nodes of the same phrases built elsewhere, so
    that a phrase reserved in one context (a lone request) stays in another (a clause of a
    multi-step request) unless that context needs it reserved too."""
    _context.append(name)
    try:
        yield
    finally:
        _context.pop()


def reserve(pairs):
    """Takes these (node key, phrase) leaves out of every Words node built from now on."""
    _reserved.clear()
    _reserved.update((k, p) for k, p in pairs)


class Words(Node):
    """A choice among leaf phrases, each with its meaning: [(text, meaning), ...].

    A slot (slot=True) names things (objects, places); other nodes are the template's own
    words, identified by a key made from their phrases, so that a reserved phrase can be left
    out of exactly the node it belongs to."""

    def __init__(self, leaves, slot=False):
        leaves = list(leaves)
        self.slot = slot
        salt = _context[-1] + "#" if _context[-1] else ""
        self.key = hashlib.sha1((salt + "|".join(sorted(normalise(t) for t, _ in leaves))).encode()).hexdigest()[:10]
        if not slot:
            node_sizes[self.key] = len(leaves)
            leaves = [(t, m) for t, m in leaves if (self.key, normalise(t).strip()) not in _reserved]
        if not leaves:
            raise ValueError("Words needs at least one phrase")
        self.leaves = leaves
        self._regex = None

    def sample(self, rng):
        return self.leaves[rng.randrange(len(self.leaves))]

    def regex(self):
        if self._regex is None:
            forms = sorted({normalise(t) for t, _ in self.leaves}, key=len, reverse=True)
            self._regex = "(?:" + "|".join(re.escape(f) for f in forms) + ")"
        return self._regex


def words(*texts):
    return Words([(t, None) for t in texts])


class Alt(Node):
    """A weighted choice among nodes: Alt(a, b, (c, 3.0))."""

    def __init__(self, *options):
        self.nodes, self.weights = [], []
        for o in options:
            node, weight = o if isinstance(o, tuple) else (o, 1.0)
            self.nodes.append(node if isinstance(node, Node) else Lit(node))
            self.weights.append(weight)
        self._regex = None

    def sample(self, rng):
        return rng.choices(self.nodes, self.weights)[0].sample(rng)

    def regex(self):
        if self._regex is None:
            self._regex = "(?:" + "|".join(n.regex() for n in self.nodes) + ")"
        return self._regex


class Seq(Node):
    """Parts in order; build(meanings of the parts) gives the meaning (default: the first
    non-None one)."""

    def __init__(self, *parts, build=None):
        self.parts = [p if isinstance(p, Node) else Lit(p) for p in parts]
        self.build = build
        self._regex = None

    def sample(self, rng):
        texts, meanings = [], []
        for p in self.parts:
            t, m = p.sample(rng)
            if t:
                texts.append(t)
            meanings.append(m)
        text = " ".join(texts).replace(" ,", ",").replace(" .", ".")
        if self.build is not None:
            return text, self.build(meanings)
        return text, next((m for m in meanings if m is not None), None)

    def regex(self):
        if self._regex is None:
            self._regex = "".join(p.regex() for p in self.parts)
        return self._regex


def optional(node, p=0.5):
    return Alt((Lit(""), 1.0 - p), (node, p))


def parses(node, text, limit=16):
    """The template phrases (node key, phrase) each parse of `text` by `node` uses; [] when
    `text` is not an instance of the grammar. At most `limit` parses."""
    words = normalise(text).split()
    memo = {}

    def ends(n, i):
        key = (id(n), i)
        if key in memo:
            return memo[key]
        out = {}

        def add(j, used):
            lst = out.setdefault(j, [])
            if len(lst) < limit and used not in lst:
                lst.append(used)
        if isinstance(n, Lit):
            w = normalise(n.text).split()
            if words[i:i + len(w)] == w:
                add(i + len(w), frozenset())
        elif isinstance(n, Words):
            for t, _ in n.leaves:
                w = normalise(t).split()
                if words[i:i + len(w)] == w:
                    add(i + len(w), frozenset() if n.slot else frozenset([(n.key, " ".join(w))]))
        elif isinstance(n, Alt):
            for child in n.nodes:
                for j, sets in ends(child, i).items():
                    for u in sets:
                        add(j, u)
        elif isinstance(n, Seq):
            cur = {i: [frozenset()]}
            for part in n.parts:
                nxt = {}
                for j, sets in cur.items():
                    for k, sets2 in ends(part, j).items():
                        lst = nxt.setdefault(k, [])
                        for a in sets:
                            for b in sets2:
                                if len(lst) < limit and a | b not in lst:
                                    lst.append(a | b)
                cur = nxt
            for j, sets in cur.items():
                for u in sets:
                    add(j, u)
        memo[key] = out
        return out
    return ends(node, 0).get(len(words), [])
