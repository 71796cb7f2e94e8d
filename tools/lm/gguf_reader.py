"""Reads a GGUF v3 file: its metadata and, on request, its F32 / F16 tensors, bounds-checked.

Only what the recipe needs: a trained model's weights and tokenizer come back from the shipped
file, so a fine-tuning can start from it without the checkpoint it was exported from.
"""
import mmap
import struct

import numpy as np

MAGIC = b"GGUF"
MAX_STRING = 1 << 20
MAX_ARRAY = 1 << 24
MAX_ITEMS = 1 << 16
MAX_DIMS = 4

# metadata value types
_SCALARS = {0: "<B", 1: "<b", 2: "<H", 3: "<h", 4: "<I", 5: "<i", 6: "<f", 7: "<?", 10: "<Q", 11: "<q", 12: "<d"}
STRING, ARRAY = 8, 9
# tensor types read here
F32, F16 = 0, 1
_DTYPES = {F32: np.float32, F16: np.float16}


class GGUFError(ValueError):
    pass


class _Cursor:
    def __init__(self, data, path):
        self.data, self.path, self.pos = data, path, 0

    def take(self, n):
        if n < 0 or self.pos + n > len(self.data):
            raise GGUFError(f"{self.path}: truncated at byte {self.pos} (wanted {n} more)")
        b = self.data[self.pos:self.pos + n]
        self.pos += n
        return b

    def scalar(self, fmt):
        return struct.unpack(fmt, self.take(struct.calcsize(fmt)))[0]

    def string(self):
        n = self.scalar("<Q")
        if n > MAX_STRING:
            raise GGUFError(f"{self.path}: a string of {n} bytes at byte {self.pos} (at most {MAX_STRING})")
        return self.take(n).decode("utf-8", errors="strict")

    def value(self, kind, depth=0):
        if kind in _SCALARS:
            return self.scalar(_SCALARS[kind])
        if kind == STRING:
            return self.string()
        if kind == ARRAY:
            if depth > 0:
                raise GGUFError(f"{self.path}: nested array at byte {self.pos}")
            inner, n = self.scalar("<I"), self.scalar("<Q")
            if n > MAX_ARRAY:
                raise GGUFError(f"{self.path}: an array of {n} items (at most {MAX_ARRAY})")
            return [self.value(inner, depth + 1) for _ in range(n)]
        raise GGUFError(f"{self.path}: unknown metadata type {kind} at byte {self.pos}")


class GGUF:
    """metadata: {key: value}; tensors: {name: (type, shape outermost first, absolute offset)}."""

    def __init__(self, path):
        with open(path, "rb") as f:
            self._map = mmap.mmap(f.fileno(), 0, access=mmap.ACCESS_READ)
        c = _Cursor(self._map, path)
        if c.take(4) != MAGIC:
            raise GGUFError(f"{path}: not a GGUF file (bad magic)")
        version = c.scalar("<I")
        if version != 3:
            raise GGUFError(f"{path}: GGUF version {version} (this reader reads 3)")
        n_tensors, n_kv = c.scalar("<Q"), c.scalar("<Q")
        if n_tensors > MAX_ITEMS or n_kv > MAX_ITEMS:
            raise GGUFError(f"{path}: {n_tensors} tensors and {n_kv} metadata keys (at most {MAX_ITEMS} each)")
        self.metadata = {}
        for _ in range(n_kv):
            key = c.string()
            self.metadata[key] = c.value(c.scalar("<I"))
        infos = []
        for _ in range(n_tensors):
            name, n_dims = c.string(), c.scalar("<I")
            if n_dims > MAX_DIMS:
                raise GGUFError(f"{path}: tensor '{name}' has {n_dims} dimensions")
            dims = [c.scalar("<Q") for _ in range(n_dims)]
            infos.append((name, dims, c.scalar("<I"), c.scalar("<Q")))
        align = self.metadata.get("general.alignment", 32)
        start = (c.pos + align - 1) // align * align
        self.tensors = {}
        for name, dims, kind, offset in infos:
            shape = tuple(reversed(dims))
            size = int(np.prod(shape)) * (np.dtype(_DTYPES[kind]).itemsize if kind in _DTYPES else 0)
            if start + offset + size > len(self._map):
                raise GGUFError(f"{path}: tensor '{name}' runs past the end of the file")
            self.tensors[name] = (kind, shape, start + offset)

    def tensor(self, name):
        """The tensor as float32, outermost dimension first (a GGUF [n_in, n_out] matrix is
        [n_out, n_in] here, as torch's Linear weights are)."""
        if name not in self.tensors:
            raise GGUFError(f"no tensor '{name}'")
        kind, shape, offset = self.tensors[name]
        if kind not in _DTYPES:
            raise GGUFError(f"tensor '{name}': type {kind} is not read here (F32 and F16 are)")
        count = int(np.prod(shape))
        return np.frombuffer(self._map, dtype=_DTYPES[kind], count=count, offset=offset).astype(np.float32).reshape(shape)
