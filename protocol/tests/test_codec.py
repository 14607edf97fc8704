"""The codec: arrays of many dtypes and shapes, nested messages, and refusals with clear paths."""

from __future__ import annotations

import base64

import msgspec
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp
from pigey_protocol import JSON, MSGPACK, Array, CodecError, Message
from pigey_protocol.testing import messages_equal

CODECS = [MSGPACK, JSON]


class Holder(Message):
    value: np.ndarray


class Nested(Message):
    name: str
    arrays: dict[str, np.ndarray] = {}
    items: list[Holder] = []
    maybe: np.ndarray | None = None


class Shaped(Message):
    positions: Array((None, 7), "float64")


PAYLOADS = [
    np.zeros((), np.float64),  # 0-d
    np.array(3, np.int8),
    np.zeros((0,), np.float32),  # empty
    np.zeros((0, 7), np.float64),
    np.arange(10, dtype=np.int16),
    np.arange(24, dtype=np.int64).reshape(2, 3, 4),
    np.array([np.iinfo(np.int64).min, np.iinfo(np.int64).max]),
    np.array([0, np.iinfo(np.uint64).max], np.uint64),
    np.array([True, False, True]),
    np.array([1 + 2j, -3.5j], np.complex64),
    np.array([1 + 2j], np.complex128),
    np.array([np.nan, np.inf, -np.inf, -0.0], np.float64),
    np.array([1.5, 2.5], np.float16),
    np.arange(6, dtype=">f4").reshape(2, 3),  # big-endian
    np.arange(12, dtype=np.float64).reshape(3, 4).T,  # non-contiguous
    np.asfortranarray(np.arange(12, dtype=np.int32).reshape(3, 4)),
    np.arange(20, dtype=np.uint16)[::3],  # strided
    np.random.default_rng(1).integers(0, 255, (48, 64, 3), dtype=np.uint8),  # an image
    np.random.default_rng(2).random((32, 32), dtype=np.float32),  # a depth map
    np.ones((1, 1, 1, 1, 1), np.uint32),
]


@pytest.mark.parametrize("codec", CODECS, ids=lambda c: c.name)
@pytest.mark.parametrize("array", PAYLOADS, ids=lambda a: f"{a.dtype.str}{list(a.shape)}")
def test_array_round_trips_with_dtype_shape_and_values(codec, array):
    decoded = codec.decode(codec.encode(Holder(value=array)), Holder).value
    assert decoded.dtype == array.dtype
    assert decoded.shape == array.shape
    np.testing.assert_array_equal(decoded, array)


@pytest.mark.parametrize("codec", CODECS, ids=lambda c: c.name)
def test_nested_containers_of_arrays_round_trip(codec):
    message = Nested(
        name="scene",
        arrays={"rgb": PAYLOADS[17], "depth": PAYLOADS[18], "empty": PAYLOADS[2]},
        items=[Holder(value=p) for p in PAYLOADS[:5]],
        maybe=None,
    )
    assert messages_equal(codec.decode(codec.encode(message), Nested), message)


def test_msgpack_arrays_decode_as_read_only_views_without_copying():
    image = PAYLOADS[17]
    data = MSGPACK.encode(Holder(value=image))
    decoded = MSGPACK.decode(data, Holder).value
    assert not decoded.flags.writeable
    assert decoded.base is not None  # a view of the received buffer, not a copy


@settings(max_examples=60, deadline=None)
@given(
    hnp.arrays(
        dtype=st.one_of(
            hnp.integer_dtypes(),
            hnp.unsigned_integer_dtypes(),
            hnp.floating_dtypes(),
            hnp.complex_number_dtypes(),
            hnp.boolean_dtypes(),
        ),
        shape=hnp.array_shapes(min_dims=0, max_dims=4, min_side=0, max_side=5),
    )
)
def test_any_numeric_array_round_trips(array):
    for codec in CODECS:
        decoded = codec.decode(codec.encode(Holder(value=array)), Holder).value
        assert decoded.dtype == array.dtype and decoded.shape == array.shape
        np.testing.assert_array_equal(decoded, array)


@pytest.mark.parametrize("codec", CODECS, ids=lambda c: c.name)
@pytest.mark.parametrize(
    "array",
    [np.array([object(), 1], dtype=object), np.array(["a", "b"]), np.zeros(2, dtype="V4")],
    ids=["object", "unicode", "void"],
)
def test_non_numeric_dtypes_are_refused_at_construction_and_when_encoding(codec, array):
    with pytest.raises(TypeError, match="cannot travel"):
        Holder(value=array)
    holder = Holder(value=np.zeros(2))
    holder.value = array  # assignment skips validation; the encoder still refuses
    with pytest.raises(CodecError, match="cannot be sent"):
        codec.encode(holder)


def test_numpy_scalars_encode_as_plain_numbers():
    class Scalar(Message):
        x: float
        n: int

    for codec in CODECS:
        out = codec.decode(codec.encode(Scalar(x=np.float32(1.5), n=np.int64(7))), Scalar)
        assert (out.x, out.n) == (1.5, 7)


def _raw_map(dtype="<f8", shape=(2,), data=b"\x00" * 16, **extra):
    return {"value": {"__ndarray__": True, "dtype": dtype, "shape": list(shape), "data": data, **extra}}


@pytest.mark.parametrize(
    "payload, message",
    [
        (_raw_map(data=b"\x00" * 15), "need 16"),
        (_raw_map(dtype="|O"), "refused"),
        (_raw_map(dtype="not-a-dtype"), "unknown dtype"),
        (_raw_map(shape=(-1,)), "non-negative"),
        (_raw_map(shape=(2,), extra=1), "array map"),
        ({"value": 5}, "array map"),
        ({"value": {"__ndarray__": False, "dtype": "<f8", "shape": [0], "data": b""}}, "array map"),
        ({}, "missing required field `value`"),
        ({"value": None}, "array map"),
    ],
)
def test_malformed_msgpack_arrays_are_refused_with_the_field_path(payload, message):
    with pytest.raises(CodecError, match=message) as info:
        MSGPACK.decode(msgspec.msgpack.encode(payload), Holder)
    if payload:
        assert "$.value" in str(info.value)


@pytest.mark.parametrize(
    "data, message",
    [("!!!not base64!!!", "base64"), (base64.b64encode(b"\x00" * 8).decode(), "need 16"), (12, "base64 string")],
)
def test_malformed_json_arrays_are_refused(data, message):
    raw = msgspec.json.encode({"value": {"__ndarray__": True, "dtype": "<f8", "shape": [2], "data": data}})
    with pytest.raises(CodecError, match=message):
        JSON.decode(raw, Holder)


def test_unknown_msgpack_extension_type_is_refused():
    raw = msgspec.msgpack.encode(_raw_map(data=msgspec.msgpack.Ext(9, b"\x00" * 16)))
    with pytest.raises(CodecError, match="extension type 9"):
        MSGPACK.decode(raw, Holder)


@pytest.mark.parametrize("codec", CODECS, ids=lambda c: c.name)
def test_array_shape_contract_is_checked_on_decode_and_construction(codec):
    wrong = Holder(value=np.zeros((3, 6)))
    with pytest.raises(CodecError, match=r"positions: shape \(3, 6\) does not match \(N, 7\)"):
        codec.decode(codec.encode(wrong).replace(b"value", b"positions") if codec is JSON else _rename(wrong), Shaped)
    with pytest.raises(ValueError, match="does not match"):
        Shaped(positions=np.zeros((3, 6)))
    with pytest.raises(TypeError, match="dtype float32 not allowed"):
        Shaped(positions=np.zeros((3, 7), np.float32))


def _rename(holder: Holder) -> bytes:
    obj = msgspec.msgpack.decode(MSGPACK.encode(holder))
    return msgspec.msgpack.encode({"positions": obj["value"]})


@pytest.mark.parametrize("codec", CODECS, ids=lambda c: c.name)
@pytest.mark.parametrize(
    "raw, message",
    [
        ({"name": 5}, "Expected `str`, got `int` - at `$.name`"),
        ({"name": "x", "typo": 1}, "unknown field `typo`"),
        ({}, "missing required field `name`"),
    ],
)
def test_type_errors_name_the_field(codec, raw, message):
    data = msgspec.json.encode(raw) if codec is JSON else msgspec.msgpack.encode(raw)
    with pytest.raises(CodecError, match=message.replace("$", r"\$").replace("`", "`")):
        codec.decode(data, Nested)


@pytest.mark.parametrize("codec", CODECS, ids=lambda c: c.name)
@pytest.mark.parametrize("garbage", [b"", b"\xc1", b"\xff\xff\xff", b"{", b"not json at all", b"\x92\x01"])
def test_garbage_bytes_raise_codec_error_not_something_else(codec, garbage):
    with pytest.raises(CodecError):
        codec.decode(garbage, Nested)
