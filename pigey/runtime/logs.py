"""Structured logging to stderr: one JSON object per line (or plain text on a terminal).

Standard output stays free for command results (``pigey bench`` prints one JSON object there).
"""

from __future__ import annotations

import datetime as _dt
import json
import logging
import sys

_RESERVED = set(vars(logging.makeLogRecord({}))) | {"message", "asctime"}


class JsonFormatter(logging.Formatter):
    def __init__(self, static: dict[str, str]) -> None:
        super().__init__()
        self.static = static

    def format(self, record: logging.LogRecord) -> str:
        entry = {
            "ts": _dt.datetime.fromtimestamp(record.created, _dt.UTC).isoformat(timespec="milliseconds"),
            "level": record.levelname.lower(),
            "logger": record.name,
            **self.static,
            "msg": record.getMessage(),
        }
        for key, value in vars(record).items():
            if key not in _RESERVED and not key.startswith("_"):
                entry[key] = value
        if record.exc_info:
            entry["exc"] = self.formatException(record.exc_info)
        return json.dumps(entry, default=str)


class TextFormatter(logging.Formatter):
    def __init__(self, static: dict[str, str]) -> None:
        tag = static.get("service", "pigey")
        super().__init__(f"%(asctime)s %(levelname)-7s [{tag}] %(message)s", datefmt="%H:%M:%S")


def setup_logging(level: str = "INFO", fmt: str = "auto", **static: str) -> None:
    """Configure the root logger once per process. ``fmt`` is ``json``, ``text`` or ``auto``."""
    if fmt == "auto":
        fmt = "text" if sys.stderr.isatty() else "json"
    if fmt not in ("json", "text"):
        raise ValueError(f"log format {fmt!r} unknown; use json, text or auto")
    handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(JsonFormatter(static) if fmt == "json" else TextFormatter(static))
    root = logging.getLogger()
    root.handlers[:] = [handler]
    try:
        root.setLevel(level.upper())
    except ValueError:
        raise ValueError(f"log level {level!r} unknown; use debug, info, warning or error") from None
