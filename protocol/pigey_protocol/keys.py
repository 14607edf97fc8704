"""Zenoh key expressions: ``pigey/<namespace>/<service>/<method>``.

A namespace lets several full stacks share one router (parallel evaluation workers, two robots).
"""

from __future__ import annotations

import re

ROOT = "pigey"
DEFAULT_NAMESPACE = "default"
_CHUNK = re.compile(r"^[A-Za-z0-9_.-]{1,64}$")


def check_chunk(value: str, what: str) -> str:
    """A namespace or service name must be one plain key chunk (letters, digits, ``_.-``)."""
    if not isinstance(value, str) or not _CHUNK.match(value):
        raise ValueError(
            f"invalid {what} {value!r}: use 1-64 letters, digits, '_', '.', '-' (no '/', '*', '$', '?', '#', spaces)"
        )
    return value


def method_key(namespace: str, service: str, method: str) -> str:
    return f"{ROOT}/{namespace}/{service}/{method}"


def service_queryable_key(namespace: str, service: str) -> str:
    """The one queryable a service declares: every method, including unknown ones."""
    return f"{ROOT}/{namespace}/{service}/*"


def liveliness_key(namespace: str, service: str) -> str:
    return f"{ROOT}/{namespace}/{service}"


def liveliness_pattern(namespace: str) -> str:
    return f"{ROOT}/{namespace}/*"


def split_method_key(key: str) -> tuple[str, str, str]:
    """``pigey/ns/svc/method`` -> (ns, svc, method); raises ValueError on other shapes."""
    parts = key.split("/")
    if len(parts) != 4 or parts[0] != ROOT:
        raise ValueError(f"not a pigey method key: {key!r}")
    return parts[1], parts[2], parts[3]
