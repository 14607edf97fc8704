"""Root exception of the TAMP service."""

from __future__ import annotations


class TampError(Exception):
    """The TAMP service was misconfigured or misused; the message says what to change."""
