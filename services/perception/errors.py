"""The perception package's one root exception."""

from __future__ import annotations


class PerceptionError(Exception):
    """Perception cannot do what was asked; the message says what to change."""


class DetectorError(PerceptionError):
    """A detector failed (bad response, missing key, unreachable API)."""
