"""The core of a service whose implementation has not landed yet.

It implements no method, so every call answers ``unavailable`` ("not implemented by the
placeholder backend"), and health reports ``backend: placeholder``. It never pretends to succeed.
"""

from __future__ import annotations


class NotBuiltYet:
    backend_name = "placeholder"

    def __init__(self, service: str) -> None:
        self.service = service


def build(context) -> NotBuiltYet:
    return NotBuiltYet(context.service)
