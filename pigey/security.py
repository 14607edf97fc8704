"""Checks every exposed endpoint shares: is an address loopback, is a secret a real one.

An endpoint that listens beyond loopback (the HTTP API, the openpi websocket, JSON lines) needs a
secret, and a secret copied from an example file is no secret: :func:`check_secret` refuses the
placeholders the project's examples ship (``compose/.env.example``) and anything that reads like one.
"""

from __future__ import annotations

import re

from pigey_protocol.transport import is_loopback

from .errors import ConfigError

# what example files and tutorials put where a secret goes
_PLACEHOLDER = re.compile(
    r"change[-_ ]?me|changeme|replace[-_ ]?me|your[-_ ]?(api[-_ ]?)?(token|key|secret)|placeholder|example|"
    r"^(secret|token|password|test|xxx+|\*+|<.*>)$",
    re.IGNORECASE,
)
MIN_SECRET_CHARS = 8


def is_placeholder(value: str) -> bool:
    """True for an example value (``change-me-to-a-long-random-string``, ``<token>``, ``your-api-key``, ...)."""
    return bool(_PLACEHOLDER.search(value.strip()))


def check_secret(variable: str, value: str | None) -> str | None:
    """``value`` (None when unset or empty), or ConfigError when it is a placeholder or too short."""
    if value is None or not value.strip():
        return None
    if is_placeholder(value):
        raise ConfigError(
            f"{variable} is a placeholder ({len(value)} characters copied from an example); set a real secret, "
            'e.g. python -c "import secrets; print(secrets.token_urlsafe(32))"'
        )
    if len(value.strip()) < MIN_SECRET_CHARS:
        raise ConfigError(
            f"{variable} is {len(value.strip())} characters; use at least {MIN_SECRET_CHARS} (32 is better)"
        )
    return value


def require_secret_off_loopback(host: str, secret: str | None, *, what: str, variable: str) -> None:
    """ConfigError when ``what`` would listen on ``host`` beyond loopback without ``secret``."""
    if not secret and not is_loopback(host):
        raise ConfigError(
            f"refusing to serve {what} on {host!r} without a secret: anyone who reaches it could move the robot. "
            f"Set {variable} or bind 127.0.0.1."
        )


__all__ = ["check_secret", "is_loopback", "is_placeholder", "require_secret_off_loopback"]
