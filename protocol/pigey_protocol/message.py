"""The base class of every wire message, and declarative numpy array fields.

A message is a ``msgspec.Struct``: typed fields, unknown fields refused, validated when
decoded. Array fields are declared with :func:`Array`, which records the expected shape and
dtypes; every message checks its array fields when constructed or decoded::

    class ExecuteTrajectoryRequest(Message):
        times_s: Array((None,), "float64")         # (N,) seconds from start
        positions_rad: Array((None, 7), "float64")  # (N, 7) joint positions

``None`` in a shape means "any length". Decoded arrays are read-only views of the received
bytes; copy them (``np.array(x)``) before writing into them.
"""

from __future__ import annotations

import dataclasses
import enum
import types
import typing
from collections.abc import Iterator
from typing import Annotated, Any, Union

import msgspec
import numpy as np

# Dtype kinds that may travel: bool, signed/unsigned ints, floats, complex.
ALLOWED_DTYPE_KINDS = "biufc"


@dataclasses.dataclass(frozen=True)
class ArraySpec:
    """Constraints on an array field: ``shape`` (``None`` = any length) and allowed dtypes."""

    shape: tuple[int | None, ...] | None = None
    dtypes: tuple[str, ...] = ()

    def check(self, value: Any, where: str) -> None:
        if not isinstance(value, np.ndarray):
            raise TypeError(f"{where}: expected a numpy array, got {type(value).__name__}")
        if value.dtype.kind not in ALLOWED_DTYPE_KINDS:
            raise TypeError(f"{where}: dtype {value.dtype} cannot travel; use a numeric or bool dtype")
        if self.dtypes and value.dtype.name not in self.dtypes:
            raise TypeError(f"{where}: dtype {value.dtype.name} not allowed; expected one of {', '.join(self.dtypes)}")
        if self.shape is not None:
            ok = value.ndim == len(self.shape) and all(
                want is None or want == got for want, got in zip(self.shape, value.shape, strict=True)
            )
            if not ok:
                want_txt = "(" + ", ".join("N" if d is None else str(d) for d in self.shape) + ")"
                raise ValueError(f"{where}: shape {tuple(value.shape)} does not match {want_txt}")

    def example(self) -> np.ndarray:
        """A small valid array (for tests and documentation)."""
        shape = tuple(2 if d is None else d for d in (self.shape if self.shape is not None else (2,)))
        dtype = np.dtype(self.dtypes[0] if self.dtypes else "float32")
        return (np.arange(int(np.prod(shape))) % 7).astype(dtype).reshape(shape)


def Array(shape: tuple[int | None, ...] | None = None, *dtypes: str) -> Any:
    """Annotation for a numpy array field with a shape and dtype contract."""
    return Annotated[np.ndarray, ArraySpec(tuple(shape) if shape is not None else None, tuple(dtypes))]


class _MessageMeta(type(msgspec.Struct)):
    """Makes every message keyword-only and strict about unknown fields, subclasses included."""

    def __new__(mcls, name, bases, namespace, **kwargs):
        kwargs.setdefault("kw_only", True)
        kwargs.setdefault("forbid_unknown_fields", True)
        return super().__new__(mcls, name, bases, namespace, **kwargs)


class Message(msgspec.Struct, metaclass=_MessageMeta):
    """Base of all request and reply types: keyword-only fields, unknown fields refused.

    Subclasses that add ``__post_init__`` call ``super().__post_init__()``.
    """

    def __post_init__(self) -> None:
        for name, spec, path in _array_fields(type(self)):
            for where, value in _walk(getattr(self, name), path, f"{name}"):
                spec.check(value, where)

    @classmethod
    def example(cls) -> Message:
        """A valid instance built from the field types (overridden where that is not enough)."""
        return example_value(cls)


# ---------------------------------------------------------------------------------------------
# Introspection of array fields (cached per class).

_ARRAY_FIELDS_CACHE: dict[type, list[tuple[str, ArraySpec, tuple[str, ...]]]] = {}


def _array_fields(cls: type) -> list[tuple[str, ArraySpec, tuple[str, ...]]]:
    """(field name, spec, container path) for each field that holds arrays.

    The path tells how to reach the arrays: () direct, ("dict",) dict values, ("list",) items.
    """
    cached = _ARRAY_FIELDS_CACHE.get(cls)
    if cached is not None:
        return cached
    found = []
    hints = typing.get_type_hints(cls, include_extras=True)
    for name in cls.__struct_fields__:
        located = _find_array_spec(hints[name], ())
        if located is not None:
            found.append((name, located[0], located[1]))
    _ARRAY_FIELDS_CACHE[cls] = found
    return found


def _find_array_spec(tp: Any, path: tuple[str, ...]) -> tuple[ArraySpec, tuple[str, ...]] | None:
    origin = typing.get_origin(tp)
    if origin is Annotated:
        base, *meta = typing.get_args(tp)
        for m in meta:
            if isinstance(m, ArraySpec):
                return m, path
        return _find_array_spec(base, path)
    if tp is np.ndarray:
        return ArraySpec(), path
    if origin in (Union, types.UnionType):
        for arg in typing.get_args(tp):
            if arg is not type(None):
                hit = _find_array_spec(arg, path)
                if hit is not None:
                    return hit
        return None
    if origin is dict:
        return _find_array_spec(typing.get_args(tp)[1], path + ("dict",))
    if origin in (list, tuple):
        args = typing.get_args(tp)
        if args:
            return _find_array_spec(args[0], path + ("list",))
    return None


def _walk(value: Any, path: tuple[str, ...], where: str) -> Iterator[tuple[str, Any]]:
    if value is None:
        return
    if not path:
        yield where, value
        return
    head, rest = path[0], path[1:]
    if head == "dict":
        for key, item in value.items():
            yield from _walk(item, rest, f"{where}[{key!r}]")
    else:
        for i, item in enumerate(value):
            yield from _walk(item, rest, f"{where}[{i}]")


# ---------------------------------------------------------------------------------------------
# Example values from types (used by Message.example and the contract tests).


def example_value(tp: Any) -> Any:
    """Build a small valid value of type ``tp`` (structs recurse; optionals get a value)."""
    origin = typing.get_origin(tp)
    if origin is Annotated:
        base, *meta = typing.get_args(tp)
        for m in meta:
            if isinstance(m, ArraySpec):
                return m.example()
        value = example_value(base)
        for m in meta:
            if isinstance(m, msgspec.Meta):
                value = _respect_bounds(value, m)
        return value
    if isinstance(tp, type) and issubclass(tp, Message):
        if "example" in tp.__dict__ and tp is not Message:
            return tp.example()
        hints = typing.get_type_hints(tp, include_extras=True)
        return tp(**{name: example_value(hints[name]) for name in tp.__struct_fields__})
    if origin is typing.Literal:
        return typing.get_args(tp)[0]
    if origin in (Union, types.UnionType):
        args = [a for a in typing.get_args(tp) if a is not type(None)]
        return example_value(args[0])
    if origin is dict:
        key_t, val_t = typing.get_args(tp)
        return {example_value(key_t): example_value(val_t)}
    if origin is list:
        return [example_value(typing.get_args(tp)[0])]
    if origin is tuple:
        args = typing.get_args(tp)
        if len(args) == 2 and args[1] is Ellipsis:
            return (example_value(args[0]),)
        return tuple(example_value(a) for a in args)
    if isinstance(tp, type) and issubclass(tp, enum.Enum):
        return next(iter(tp))
    simple = {bool: True, int: 1, float: 0.5, str: "example", bytes: b"\x00\x01\x02"}
    if tp in simple:
        return simple[tp]
    if tp is np.ndarray:
        return ArraySpec().example()
    if tp is Any:
        return None
    raise TypeError(f"no example for type {tp!r}; give the message an example() classmethod")


def _respect_bounds(value: Any, meta: msgspec.Meta) -> Any:
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        if meta.ge is not None and value < meta.ge:
            value = type(value)(meta.ge)
        if meta.gt is not None and value <= meta.gt:
            value = type(value)(meta.gt + 1)
        if meta.le is not None and value > meta.le:
            value = type(value)(meta.le)
        if meta.lt is not None and value >= meta.lt:
            value = type(value)(meta.lt - 1) if isinstance(value, int) else meta.lt / 2
    if isinstance(value, str) and meta.min_length is not None and len(value) < meta.min_length:
        value = value * meta.min_length
    return value
