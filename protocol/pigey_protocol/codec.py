"""The one codec: typed messages to bytes and back, as msgpack (zenoh) or JSON (JSON lines).

Both encodings carry the same structure; only numpy arrays differ in form:

* msgpack: ``{"__ndarray__": true, "dtype": "<f4", "shape": [480, 640], "data": ext(1, bytes)}``,
  the raw C-order bytes as msgpack extension type 1, so decoding is zero-copy (the array views
  the received buffer). Plain binary ``data`` is accepted too, for other clients.
* JSON: the same map with ``"data": "<base64>"``.

Object, string and void dtypes are refused when encoding. Decoding validates every field
against the declared type and reports the path of the first problem (``... - at `$.dx_m```).
"""

from __future__ import annotations

import base64
import binascii
from collections.abc import Callable
from typing import Any, TypeVar

import msgspec
import numpy as np

from .errors import CodecError
from .message import ALLOWED_DTYPE_KINDS

T = TypeVar("T")

_ARRAY_KEYS = frozenset({"__ndarray__", "dtype", "shape", "data"})
MAX_ARRAY_NDIM = 32
NDARRAY_DATA_EXT = 1  # msgpack extension type carrying raw array bytes


def _contiguous(obj: np.ndarray) -> np.ndarray:
    if obj.dtype.kind not in ALLOWED_DTYPE_KINDS:
        raise CodecError(f"numpy arrays of dtype {obj.dtype} cannot be sent; convert to a numeric or bool dtype")
    # not np.ascontiguousarray: it turns 0-d arrays into 1-d ones
    return obj if obj.flags.c_contiguous else obj.copy(order="C")


def _make_enc_hook(wrap_data: Callable[[Any], Any]) -> Callable[[Any], Any]:
    """An encoder hook writing arrays as maps; ``wrap_data`` decides how the raw bytes travel."""

    def enc_hook(obj: Any) -> Any:
        if isinstance(obj, np.ndarray):
            arr = _contiguous(obj)
            return {
                "__ndarray__": True,
                "dtype": arr.dtype.str,
                "shape": list(arr.shape),
                "data": wrap_data(memoryview(arr).cast("B") if arr.size else b""),
            }
        if isinstance(obj, np.generic) and obj.dtype.kind in ALLOWED_DTYPE_KINDS:
            return obj.item()
        raise CodecError(f"values of type {type(obj).__name__} cannot be encoded; use a message field type")

    return enc_hook


_json_enc_hook = _make_enc_hook(lambda data: data)  # msgspec writes bytes as base64 in JSON
_msgpack_enc_hook = _make_enc_hook(lambda data: msgspec.msgpack.Ext(NDARRAY_DATA_EXT, data))


def _msgpack_ext_hook(code: int, data: memoryview) -> memoryview:
    if code != NDARRAY_DATA_EXT:
        raise ValueError(f"unknown msgpack extension type {code}")
    return data  # a view of the received buffer: arrays decode without a copy


def _checked_dtype(text: Any) -> np.dtype:
    try:
        dtype = np.dtype(text)
    except (TypeError, ValueError):
        raise ValueError(f"unknown dtype {text!r}") from None
    if dtype.kind not in ALLOWED_DTYPE_KINDS or dtype.fields is not None or dtype.subdtype is not None:
        raise ValueError(f"dtype {text!r} is refused; only bool, int, uint, float, complex travel")
    return dtype


def _array_from_buffer(data: Any, dtype: np.dtype, shape: list[int]) -> np.ndarray:
    expected = int(np.prod(shape, dtype=np.int64)) * dtype.itemsize
    if len(data) != expected:
        raise ValueError(f"array data has {len(data)} bytes; dtype {dtype.str} and shape {shape} need {expected}")
    return np.frombuffer(data, dtype=dtype).reshape(shape)


def _array_from_map(obj: Any, data_is_text: bool) -> np.ndarray:
    if not isinstance(obj, dict) or obj.keys() != _ARRAY_KEYS or obj.get("__ndarray__") is not True:
        raise ValueError('expected an array map {"__ndarray__": true, "dtype", "shape", "data"}')
    dtype = _checked_dtype(obj["dtype"])
    shape = obj["shape"]
    if (
        not isinstance(shape, list)
        or len(shape) > MAX_ARRAY_NDIM
        or not all(isinstance(d, int) and not isinstance(d, bool) and d >= 0 for d in shape)
    ):
        raise ValueError(f"shape must be a list of at most {MAX_ARRAY_NDIM} non-negative ints, got {shape!r}")
    data = obj["data"]
    if data_is_text:
        if not isinstance(data, str):
            raise ValueError("array data must be a base64 string")
        try:
            data = base64.b64decode(data, validate=True)
        except (binascii.Error, ValueError):
            raise ValueError("array data is not valid base64") from None
    elif not isinstance(data, (bytes, memoryview)):
        raise ValueError("array data must be binary")
    return _array_from_buffer(data, dtype, shape)


class Codec:
    """Encodes messages to bytes and decodes bytes into a given message type (decoders cached)."""

    def __init__(self, name: str, encoder: Any, make_decoder: Callable[[Any], Any]) -> None:
        self.name = name
        self._encoder = encoder
        self._make_decoder = make_decoder
        self._decoders: dict[Any, Any] = {}

    def encode(self, message: Any) -> bytes:
        try:
            return self._encoder.encode(message)
        except CodecError:
            raise
        except (TypeError, ValueError, OverflowError) as exc:
            raise CodecError(f"cannot encode {type(message).__name__}: {exc}") from exc

    def decode(self, data: bytes | memoryview, type_: type[T]) -> T:
        decoder = self._decoders.get(type_)
        if decoder is None:
            decoder = self._decoders[type_] = self._make_decoder(type_)
        try:
            return decoder.decode(data)
        except (msgspec.ValidationError, msgspec.DecodeError, ValueError, TypeError) as exc:
            # ValueError/TypeError: raised by the extension hook, which msgspec does not wrap
            raise CodecError(f"cannot decode {getattr(type_, '__name__', type_)}: {exc}") from exc

    def __repr__(self) -> str:
        return f"Codec({self.name!r})"


def _msgpack_dec_hook(type_: Any, obj: Any) -> Any:
    if type_ is np.ndarray:
        return _array_from_map(obj, data_is_text=False)
    raise NotImplementedError(f"no decoder for {type_!r}")


def _json_dec_hook(type_: Any, obj: Any) -> Any:
    if type_ is np.ndarray:
        return _array_from_map(obj, data_is_text=True)
    raise NotImplementedError(f"no decoder for {type_!r}")


MSGPACK = Codec(
    "msgpack",
    msgspec.msgpack.Encoder(enc_hook=_msgpack_enc_hook),
    lambda t: msgspec.msgpack.Decoder(t, dec_hook=_msgpack_dec_hook, ext_hook=_msgpack_ext_hook),
)
JSON = Codec(
    "json", msgspec.json.Encoder(enc_hook=_json_enc_hook), lambda t: msgspec.json.Decoder(t, dec_hook=_json_dec_hook)
)
