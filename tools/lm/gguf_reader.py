"""A small reader of a GGUF file (versions 2 and 3), for the recipe: its metadata for the
checks, and its F32 and F16 tensors for a fine-tuning that starts from a model file. Every
length and count is checked against the bytes left, so a truncated or corrupt file is refused
with GgufError naming the byte offset and what was being read, never by reading past the end or
allocating what the file cannot hold.

    metadata = read_metadata("models/saycan-lm.gguf")   # {key: value}
    model = read_model("models/saycan-lm.gguf")         # .metadata, .tensor(name) -> float32 array
"""
import os
import struct

import gguf_types as g

# The fewest bytes a value of each type takes: a count is bounded by the bytes left.
_MIN_BYTES = {**{k: struct.calcsize(f) for k, f in g.SCALAR.items()}, g.STRING: 8, g.ARRAY: 12}
_MIN_ENTRY_BYTES = 8 + 4 + 1  # the key's length, the value's type, the smallest value
_MAX_DEPTH = 4


class GgufError(Exception):
    pass


class _Reader:
    def __init__(self, f, size, source):
        self.f, self.size, self.source, self.at = f, size, source, 0

    def left(self):
        return self.size - self.at

    def fail(self, at, message):
        raise GgufError(f"{self.source}: byte {at}: {message}")

    def take(self, n, what):
        if n > self.left():
            self.fail(self.at, f"{what} needs {n} bytes, {self.left()} left")
        data = self.f.read(n)
        if len(data) != n:
            self.fail(self.at, f"{what}: the file ended while it was read")
        self.at += n
        return data

    def scalar(self, kind, what):
        return struct.unpack(g.SCALAR[kind], self.take(struct.calcsize(g.SCALAR[kind]), what))[0]

    def string(self, what):
        at = self.at
        raw = self.take(self.scalar(g.UINT64, f"{what}'s length"), what)
        try:
            return raw.decode("utf-8")
        except UnicodeDecodeError as e:
            self.fail(at, f"{what} is not UTF-8 ({e.reason} at its byte {e.start})")

    def kind(self, what):
        at = self.at
        kind = self.scalar(g.UINT32, what)
        if kind not in _MIN_BYTES:
            self.fail(at, f"unknown value type {kind} ({what})")
        return kind

    def value(self, kind, what, depth=0):
        if kind == g.STRING:
            return self.string(what)
        if kind != g.ARRAY:
            return self.scalar(kind, what)
        if depth == _MAX_DEPTH:
            self.fail(self.at, f"{what}: arrays nested deeper than {_MAX_DEPTH}")
        element = self.kind(f"{what}'s element type")
        at = self.at
        count = self.scalar(g.UINT64, f"{what}'s length")
        if count > self.left() // _MIN_BYTES[element]:
            self.fail(at, f"{what}: {count} elements cannot fit in the {self.left()} bytes left")
        return [self.value(element, f"{what}[{i}]", depth + 1) for i in range(count)]


def read_metadata(path):
    """{key: value} of the file's metadata: strings as str, arrays as lists, numbers as int,
    float or bool. Raises GgufError, or OSError when the file cannot be read."""
    with open(path, "rb") as f:
        return _header(_Reader(f, os.fstat(f.fileno()).st_size, path))[0]


_MAX_DIMS = 4
_ITEM_BYTES = {g.F32: 4, g.F16: 2}


class Model:
    """A model file's metadata and tensors: {name: (type, shape outermost first, offset)}."""

    def __init__(self, path, metadata, tensors):
        self.path, self.metadata, self.tensors = path, metadata, tensors

    def tensor(self, name):
        """The tensor as float32, outermost dimension first (a GGUF [n_in, n_out] matrix comes
        as [n_out, n_in], as torch's Linear weights are)."""
        import numpy as np
        if name not in self.tensors:
            raise GgufError(f"{self.path}: no tensor '{name}'")
        kind, shape, offset = self.tensors[name]
        if kind not in _ITEM_BYTES:
            raise GgufError(f"{self.path}: tensor '{name}' has type {kind}; only F32 and F16 are read")
        dtype = np.float32 if kind == g.F32 else np.float16
        count = 1
        for n in shape:
            count *= n
        return np.fromfile(self.path, dtype=dtype, count=count, offset=offset).astype(np.float32).reshape(shape)


def read_model(path):
    """The metadata and the table of tensors, each checked to lie within the file."""
    with open(path, "rb") as f:
        r = _Reader(f, os.fstat(f.fileno()).st_size, path)
        metadata, n_tensors = _header(r)
        if n_tensors > r.left() // (8 + 4 + 4 + 8):
            r.fail(r.at, f"{n_tensors} tensors cannot fit in the {r.left()} bytes left")
        infos = []
        for i in range(n_tensors):
            name = r.string(f"tensor {i}'s name")
            at = r.at
            n_dims = r.scalar(g.UINT32, f"'{name}''s dimension count")
            if not 1 <= n_dims <= _MAX_DIMS:
                r.fail(at, f"tensor '{name}' has {n_dims} dimensions (1 to {_MAX_DIMS})")
            dims = [r.scalar(g.UINT64, f"'{name}''s dimension") for _ in range(n_dims)]
            infos.append((name, dims, r.scalar(g.UINT32, f"'{name}''s type"), r.scalar(g.UINT64, f"'{name}''s offset")))
        align = metadata.get("general.alignment", 32)
        if not isinstance(align, int) or align <= 0:
            r.fail(0, f"general.alignment is {align!r}")
        data = (r.at + align - 1) // align * align
        tensors = {}
        for name, dims, kind, offset in infos:
            size = _ITEM_BYTES.get(kind, 0)
            for n in dims:
                size *= n
            if data + offset + size > r.size:
                r.fail(data + offset, f"tensor '{name}' runs past the end of the file")
            tensors[name] = (kind, tuple(reversed(dims)), data + offset)
        return Model(path, metadata, tensors)


def _header(r):
    """(metadata, tensor count) after the magic and version."""
    magic = r.take(4, "the magic")
    if magic != b"GGUF":
        r.fail(0, f"not a GGUF file (magic {magic!r})")
    version = r.scalar(g.UINT32, "the version")
    if version not in (2, 3):
        r.fail(4, f"unsupported GGUF version {version} (2 or 3)")
    n_tensors = r.scalar(g.UINT64, "the tensor count")
    at = r.at
    n_kv = r.scalar(g.UINT64, "the metadata count")
    if n_kv > r.left() // _MIN_ENTRY_BYTES:
        r.fail(at, f"{n_kv} metadata entries cannot fit in the {r.left()} bytes left")
    metadata = {}
    for i in range(n_kv):
        at = r.at
        key = r.string(f"metadata key {i}")
        if key in metadata:
            r.fail(at, f"metadata key '{key}' twice")
        metadata[key] = r.value(r.kind(f"the type of '{key}'"), f"'{key}'")
    return metadata, n_tensors
