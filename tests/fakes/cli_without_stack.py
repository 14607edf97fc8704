"""Run ``pigey`` (``apps.cli.main``) with every way of starting a stack refused.

``python tests/fakes/cli_without_stack.py ARGS...`` behaves like ``pigey ARGS...``, except that
opening a zenoh session (a router or a client) or spawning a process exits at once with code 97
and ``STACK STARTED: ...`` on stderr. On return it prints ``main_s=<seconds>`` (the time
``main`` took, without the interpreter's start-up) on stdout.
"""

from __future__ import annotations

import os
import subprocess
import sys
import time

import zenoh


def _refuse(what: str):
    def refuse(*args, **kwargs):
        sys.stderr.write(f"STACK STARTED: {what}\n")
        sys.stderr.flush()
        os._exit(97)

    return refuse


zenoh.open = _refuse("zenoh.open")
subprocess.Popen = _refuse("subprocess.Popen")  # type: ignore[misc]

from apps.cli import main  # noqa: E402 - after the patches, so nothing holds the real ones

started = time.monotonic()
code = main(sys.argv[1:])
print(f"main_s={time.monotonic() - started:.3f}")
sys.exit(code)
