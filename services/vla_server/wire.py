"""openpi's msgpack encoding of numpy values, byte for byte (``openpi_client.msgpack_numpy``).

Arrays travel as ``{b"__ndarray__": True, b"data": bytes, b"dtype": dtype.str, b"shape": shape}``,
numpy scalars as ``{b"__npgeneric__": True, b"data": value, b"dtype": dtype.str}``. This is
*not* the PyPI ``msgpack-numpy`` format. Object, void and complex dtypes are refused (openpi
refuses them too: they would need pickle). Implemented here so the server does not need the
``openpi-client`` package; the tests check both ends against it.
"""

from __future__ import annotations

from typing import Any

import msgpack
import numpy as np

from .errors import PolicyInputError

_REFUSED_KINDS = ("V", "O", "c")


def _pack_default(obj: Any) -> Any:
    if isinstance(obj, (np.ndarray, np.generic)) and obj.dtype.kind in _REFUSED_KINDS:
        raise PolicyInputError(f"numpy dtype {obj.dtype} cannot travel over the openpi wire; use a numeric dtype")
    if isinstance(obj, np.ndarray):
        return {b"__ndarray__": True, b"data": obj.tobytes(), b"dtype": obj.dtype.str, b"shape": obj.shape}
    if isinstance(obj, np.generic):
        return {b"__npgeneric__": True, b"data": obj.item(), b"dtype": obj.dtype.str}
    return obj


def _unpack_hook(obj: dict) -> Any:
    if b"__ndarray__" in obj:
        dtype = np.dtype(obj[b"dtype"])
        if dtype.kind in _REFUSED_KINDS:
            raise PolicyInputError(f"numpy dtype {dtype} is refused on the openpi wire")
        return np.ndarray(buffer=obj[b"data"], dtype=dtype, shape=tuple(obj[b"shape"]))
    if b"__npgeneric__" in obj:
        return np.dtype(obj[b"dtype"]).type(obj[b"data"])
    return obj


def packb(value: Any) -> bytes:
    """Encode ``value`` (dicts, lists, str, numbers, numpy arrays and scalars) as openpi does."""
    return msgpack.packb(value, default=_pack_default)


def unpackb(data: bytes) -> Any:
    """Decode openpi msgpack bytes; arrays come back as read-only views of ``data``."""
    try:
        return msgpack.unpackb(data, object_hook=_unpack_hook)
    except (msgpack.ExtraData, msgpack.FormatError, msgpack.StackError, ValueError, TypeError, KeyError) as exc:
        if isinstance(exc, PolicyInputError):
            raise
        raise PolicyInputError(f"the frame is not openpi msgpack: {type(exc).__name__}: {exc}") from None
