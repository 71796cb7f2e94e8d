"""A small writer of GGUF version 3 files: typed metadata, then tensor infos, then the tensor
data, each tensor aligned to general.alignment (32 bytes)."""
import struct

import numpy as np

# The types are part of the writer's interface: g.Value(g.UINT32, 512).
from gguf_types import (ARRAY, BOOL, F16, F32, FLOAT32, FLOAT64, INT8, INT16, INT32, INT64,  # noqa: F401
                        SCALAR, STRING, UINT8, UINT16, UINT32, UINT64)

ALIGNMENT = 32
_NUMPY = {F32: np.float32, F16: np.float16}


class Value:
    """A metadata value with an explicit gguf type: Value(UINT32, 512), Value(ARRAY, [...], INT32)."""

    def __init__(self, kind, value, element=None):
        self.kind, self.value, self.element = kind, value, element


def _string(s):
    b = s.encode("utf-8")
    return struct.pack("<Q", len(b)) + b


def _payload(kind, value, element=None):
    if kind == STRING:
        return _string(value)
    if kind == ARRAY:
        if element in SCALAR:
            body = np.asarray(value, dtype=np.dtype(SCALAR[element][1:]).newbyteorder("<")).tobytes()
        else:
            body = b"".join(_payload(element, v) for v in value)
        return struct.pack("<IQ", element, len(value)) + body
    return struct.pack(SCALAR[kind], value)


def _pad(n):
    return (ALIGNMENT - n % ALIGNMENT) % ALIGNMENT


def write(path, metadata, tensors):
    """metadata: {key: Value}; tensors: [(name, numpy array in torch's row-major layout, type)].
    A torch [rows, cols] matrix is the ggml tensor ne = [cols, rows]: the same bytes."""
    metadata = dict(metadata)
    metadata["general.alignment"] = Value(UINT32, ALIGNMENT)
    head = struct.pack("<IIQQ", 0x46554747, 3, len(tensors), len(metadata))
    for key, v in metadata.items():
        head += _string(key) + struct.pack("<I", v.kind) + _payload(v.kind, v.value, v.element)
    blobs, offset = [], 0
    for name, array, kind in tensors:
        data = np.ascontiguousarray(array, dtype=_NUMPY[kind]).tobytes()
        dims = list(reversed(array.shape))
        head += _string(name) + struct.pack("<I", len(dims)) + struct.pack(f"<{len(dims)}Q", *dims)
        head += struct.pack("<IQ", kind, offset)
        blobs.append(data)
        offset += len(data) + _pad(len(data))
    with open(path, "wb") as f:
        f.write(head + b"\0" * _pad(len(head)))
        for data in blobs:
            f.write(data + b"\0" * _pad(len(data)))
