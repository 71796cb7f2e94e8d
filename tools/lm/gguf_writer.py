"""A small writer of GGUF version 3 files: typed metadata, then tensor infos, then the tensor
data, each tensor aligned to general.alignment (32 bytes)."""
import struct

import numpy as np

ALIGNMENT = 32

# gguf metadata value types
UINT8, INT8, UINT16, INT16, UINT32, INT32, FLOAT32, BOOL, STRING, ARRAY, UINT64, INT64, FLOAT64 = range(13)
# ggml tensor types
F32, F16 = 0, 1
_NUMPY = {F32: np.float32, F16: np.float16}


class Value:
    """A metadata value with an explicit gguf type: Value(UINT32, 512), Value(ARRAY, [...], INT32)."""

    def __init__(self, kind, value, element=None):
        self.kind, self.value, self.element = kind, value, element


def _string(s):
    b = s.encode("utf-8")
    return struct.pack("<Q", len(b)) + b


_SCALAR = {UINT8: "<B", INT8: "<b", UINT16: "<H", INT16: "<h", UINT32: "<I", INT32: "<i",
           FLOAT32: "<f", BOOL: "<?", UINT64: "<Q", INT64: "<q", FLOAT64: "<d"}


def _payload(kind, value, element=None):
    if kind == STRING:
        return _string(value)
    if kind == ARRAY:
        if element in _SCALAR:
            body = np.asarray(value, dtype=np.dtype(_SCALAR[element][1:]).newbyteorder("<")).tobytes()
        else:
            body = b"".join(_payload(element, v) for v in value)
        return struct.pack("<IQ", element, len(value)) + body
    return struct.pack(_SCALAR[kind], value)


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
