"""Run one service process: transports from configuration, the core on the main thread, signals.

Order matters: the zenoh session is opened first (so bad endpoints fail fast), then the core
is built on this thread (it may own a GL context), then the transports start and the liveliness
token appears, so "live" means "ready". SIGTERM or SIGINT stops accepting calls, lets the
running call finish, answers queued calls ``unavailable`` and closes the core.
"""

from __future__ import annotations

import logging
import os
import signal
import threading
import time
from collections.abc import Callable
from typing import Any

from pigey_protocol import ServiceServer
from pigey_protocol.services import service_spec
from pigey_protocol.transport import InsecureBind, JsonLinesServerTransport, ZenohServerTransport, open_session
from pigey_protocol.transport.base import ServerTransport

from ..errors import ConfigError
from ..settings import RuntimeSettings
from .config import RuntimeConfig
from .connections import ServiceConnections
from .logs import setup_logging
from .registry import ServiceContext, factory_for

log = logging.getLogger("pigey.host")


def run_service(
    service: str,
    config: RuntimeConfig,
    *,
    options: dict[str, Any] | None = None,
    factory: Callable[[ServiceContext], Any] | None = None,
    install_signals: bool = True,
) -> int:
    """Serve ``service`` until a signal arrives; returns the process exit code."""
    spec = service_spec(service)
    setup_logging(config.log_level, config.log_format, service=service, namespace=config.namespace)
    session = open_session(config.zenoh, attempts=20) if "zenoh" in config.transports else None
    connections = ServiceConnections(config)
    try:
        build = factory or factory_for(service)
        core = build(ServiceContext(service, config, connections, dict(options or {})))
        transports: list[ServerTransport] = []
        if session is not None:
            transports.append(ZenohServerTransport(session, max_payload_bytes=config.max_payload_bytes))
        if "jsonl" in config.transports:
            try:
                jsonl = JsonLinesServerTransport(
                    config.jsonl_host,
                    config.jsonl_port_for(service),
                    max_payload_bytes=config.max_payload_bytes,
                    token=config.jsonl_token,
                    max_connections=config.jsonl_max_connections,
                    idle_timeout_s=config.jsonl_idle_timeout_s,
                )
            except InsecureBind as exc:
                raise ConfigError(str(exc)) from None
            transports.append(jsonl)
        server = ServiceServer(spec, core, transports, namespace=config.namespace)
        if install_signals and threading.current_thread() is threading.main_thread():
            _install_stop_signals(server)
        parent = RuntimeSettings.from_env().parent_pid
        if parent:
            _watch_parent(parent, server)
        server.start()
        log.info(
            "serving %s (%s) on %s",
            service,
            server.backend,
            ", ".join(t.address() for t in transports),
            extra={"event": "serving", "transports": [t.address() for t in transports]},
        )
        server.serve_forever()
        log.info("stopped", extra={"event": "stopped"})
        return 0
    finally:
        connections.close()
        if session is not None:
            session.close()


def _stop(server: ServiceServer) -> None:
    interrupt = getattr(server.core, "interrupt", None)
    if callable(interrupt):
        interrupt()  # let a long-running call (a rollout, a trajectory) end early
    server.request_stop()


PARENT_POLL_S = 0.5


def _watch_parent(pid: int, server: ServiceServer) -> None:
    """Stop the service once the process that started it is gone (``PIGEY_PARENT_PID``): a ``pigey up`` or
    ``pigey eval`` that crashed or was SIGKILLed must not leave services serving, a robot among them."""

    def watch() -> None:
        while True:
            time.sleep(PARENT_POLL_S)
            try:
                os.kill(pid, 0)
            except ProcessLookupError:
                log.warning("the parent process %d is gone; stopping", pid, extra={"event": "parent_gone"})
                _stop(server)
                return
            except PermissionError:
                pass  # alive, another user's

    threading.Thread(target=watch, name="parent-watch", daemon=True).start()


def _install_stop_signals(server: ServiceServer) -> None:
    def stop(signum: int, _frame: Any) -> None:
        log.info("received %s; stopping", signal.Signals(signum).name)
        _stop(server)

    signal.signal(signal.SIGTERM, stop)
    signal.signal(signal.SIGINT, stop)
