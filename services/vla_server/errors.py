"""The root exception of the VLA server; every message says what to do about it."""

from __future__ import annotations

from pigey.errors import PigeyError


class VlaError(PigeyError):
    """Root of every exception raised by ``services.vla_server``."""


class PolicyLoadError(VlaError):
    """A policy file or configuration cannot be loaded (missing file, bad format, bad config)."""


class PolicyInputError(VlaError, ValueError):
    """An observation given to a policy lacks a key it needs or has the wrong shape or dtype."""


class PolicyOutputError(VlaError):
    """A policy returned something that is not an action chunk of the declared shape."""


class PolicyUnavailable(VlaError):
    """A remote policy server cannot be reached; check its address and that it is running."""
