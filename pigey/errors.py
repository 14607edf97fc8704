"""Root exception of the ``pigey`` package (CLI and runtime)."""

from pigey_protocol.errors import PigeyProtocolError


class PigeyError(Exception):
    """Root of every exception raised by ``pigey`` itself."""


class ConfigError(PigeyError, ValueError):
    """A flag, environment variable or file has an invalid value; the message says which and how to fix it."""


__all__ = ["ConfigError", "PigeyError", "PigeyProtocolError"]
