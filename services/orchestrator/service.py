"""Factory the runtime calls to build the orchestrator: episodes over HTTP, health over zenoh.

Over zenoh the orchestrator answers only ``health`` (the server does that); the core starts the
HTTP API (:mod:`.http_api`) on a thread. ``interrupt()`` (SIGTERM/SIGINT) cancels the running
episode, which stops the arm; ``close()`` refuses new episodes, cancels the queued ones and stops
the HTTP server.

Settings: :class:`pigey.settings.OrchestratorSettings` (``PIGEY_HTTP_HOST``, ``PIGEY_HTTP_PORT``,
``PIGEY_API_TOKEN`` (a placeholder is refused), ``PIGEY_TRACE_DIR``, ``PIGEY_REASONER``, ``PIGEY_MAX_QUEUED``,
``PIGEY_MIN_FREE_DISK_MB``, ``PIGEY_HTTP_MAX_CONNECTIONS``, ``PIGEY_HTTP_HEADER_TIMEOUT_S``,
``PIGEY_HTTP_KEEPALIVE_S``); ``pigey config``
lists them with their defaults and meanings.
"""

from __future__ import annotations

import concurrent.futures
import dataclasses
import difflib
import logging
import os
from collections.abc import Callable, Mapping
from typing import Any

from pigey_protocol.messages.robot_bridge import ResetRequest
from pigey_protocol.services import SERVICES, robot_bridge

from pigey.errors import ConfigError
from pigey.runtime.registry import ServiceContext
from pigey.security import check_secret
from pigey.settings import OrchestratorSettings

from .backends import RemoteBackends
from .episodes import EpisodeManager, EpisodeRequest
from .errors import OrchestratorError
from .http_api import HttpServer, check_bind, create_app
from .reasoners.base import REASONERS
from .rerun_recorder import RerunUnavailable, require_rerun

log = logging.getLogger("pigey.orchestrator")

BACKEND_SERVICES = ("robot_bridge", "perception", "tamp", "vla_server")
HEALTH_TIMEOUT_S = 2.0


@dataclasses.dataclass(frozen=True)
class HttpSettings:
    host: str = "127.0.0.1"
    port: int = 8080
    api_token: str | None = dataclasses.field(default=None, repr=False)  # never printed
    trace_dir: str = "./traces"
    reasoner: str = "offline"
    max_queued: int = 16
    min_free_disk_mb: int = 200
    max_connections: int = 100
    header_timeout_s: float = 10.0
    keepalive_s: int = 5

    @classmethod
    def load(cls, env: Mapping[str, str] | None = None, options: Mapping[str, Any] | None = None) -> HttpSettings:
        """Flags (``options``) over environment (default: the process's) over defaults."""
        return cls.from_settings(OrchestratorSettings.from_env(env), options)

    @classmethod
    def from_settings(cls, env: OrchestratorSettings, options: Mapping[str, Any] | None = None) -> HttpSettings:
        """Flags (``options``) over settings; refuses what would be unsafe or cannot work."""
        options = options or {}
        port = options.get("http_port")
        if port is None:
            port = env.http_port
        if not 0 <= int(port) <= 65535:
            raise ConfigError(f"HTTP port {port} is out of range [0, 65535] (0 = any free port)")
        reasoner = env.reasoner.strip() or "offline"
        if reasoner not in REASONERS:
            close = difflib.get_close_matches(reasoner, list(REASONERS), n=1)
            hint = f" Did you mean {close[0]!r}?" if close else ""
            raise ConfigError(f"PIGEY_REASONER={reasoner!r} is not a reasoner.{hint} Known: {', '.join(REASONERS)}")
        if env.max_queued < 1:
            raise ConfigError("PIGEY_MAX_QUEUED must be at least 1")
        if env.rerun:
            try:
                require_rerun()  # at start-up, not at the first episode
            except RerunUnavailable as exc:
                raise ConfigError(str(exc)) from None
        if env.http_max_connections < 1 or env.http_header_timeout_s <= 0 or env.http_keepalive_s < 1:
            raise ConfigError(
                "PIGEY_HTTP_MAX_CONNECTIONS, PIGEY_HTTP_HEADER_TIMEOUT_S and PIGEY_HTTP_KEEPALIVE_S must be positive"
            )
        settings = cls(
            host=env.http_host.strip() or "127.0.0.1",
            port=int(port),
            api_token=check_secret("PIGEY_API_TOKEN", env.api_token),
            trace_dir=env.trace_dir or "./traces",
            reasoner=reasoner,
            max_queued=env.max_queued,
            min_free_disk_mb=max(0, env.min_free_disk_mb),
            max_connections=env.http_max_connections,
            header_timeout_s=env.http_header_timeout_s,
            keepalive_s=env.http_keepalive_s,
        )
        try:
            check_bind(settings.host, settings.api_token)
        except OrchestratorError as exc:
            raise ConfigError(str(exc)) from None
        return settings


def ping_services(clients: Mapping[str, Any], timeout_s: float = HEALTH_TIMEOUT_S) -> dict[str, dict[str, Any]]:
    """``{service: {live, latency_ms, backend[, error]}}``, every service pinged in parallel."""

    def ping(client) -> dict[str, Any]:
        try:
            reply, rtt = client.health(timeout_s)
        except Exception as exc:  # noqa: BLE001 - a dead service is a row, not an error
            return {"live": False, "latency_ms": None, "backend": None, "error": str(exc)}
        return {"live": bool(reply.ready), "latency_ms": round(rtt * 1e3, 2), "backend": reply.backend}

    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, len(clients))) as pool:
        futures = {name: pool.submit(ping, client) for name, client in clients.items()}
        return {name: future.result() for name, future in futures.items()}


class OrchestratorCore:
    """The orchestrator's zenoh core (health only) owning the episode manager and the HTTP server."""

    def __init__(self, manager: EpisodeManager, server: HttpServer, reasoner: str) -> None:
        self.manager = manager
        self.server = server
        self.backend_name = reasoner  # what `pigey up` shows as this service's backend
        self.extra_addresses = (f"http:{server.url}",)  # health lists it: `pigey up` prints the viewer's URL

    def interrupt(self) -> None:
        self.manager.cancel_running()

    def close(self) -> None:
        self.manager.shutdown()
        self.server.stop()


def scene_resetter(robot) -> Callable[[EpisodeRequest], None]:
    """``prepare`` for the manager: reset the simulated world when an episode names a scene."""

    def prepare(request: EpisodeRequest) -> None:
        if request.scene is None:
            return
        health, _ = robot.health(HEALTH_TIMEOUT_S)
        if robot_bridge.RESET.name not in health.methods or robot_bridge.SIM_STATE.name not in health.methods:
            raise OrchestratorError(
                f"'scene' needs the simulator; the robot bridge runs the {health.backend} backend (set up the real "
                "scene by hand and leave 'scene' out)"
            )
        robot.call(robot_bridge.RESET, ResetRequest(scene=request.scene, seed=request.seed))

    return prepare


def build(context: ServiceContext) -> OrchestratorCore:
    settings = HttpSettings.from_settings(context.settings.orchestrator, options=context.options)
    backends = RemoteBackends.from_connections(context.connections)
    clients = {name: context.connections.client(SERVICES[name]) for name in BACKEND_SERVICES}
    manager = EpisodeManager(
        lambda: backends,
        settings.trace_dir,
        prepare=scene_resetter(clients["robot_bridge"]),
        max_queue=settings.max_queued,
        stop_arm=backends.stop,  # an episode of the previous run was still moving it
        min_free_bytes=settings.min_free_disk_mb * 2**20,
    )
    app = create_app(
        manager,
        api_token=settings.api_token,
        services_health=lambda: ping_services(clients),
        default_reasoner=settings.reasoner,
    )
    try:
        server = HttpServer(
            app,
            settings.host,
            settings.port,
            max_connections=settings.max_connections,
            header_timeout_s=settings.header_timeout_s,
            keepalive_s=settings.keepalive_s,
        ).start()
    except OrchestratorError as exc:
        manager.shutdown()
        raise ConfigError(str(exc)) from None
    log.info(
        "HTTP API and viewer on %s (token %s; traces in %s; reasoner %s)",
        server.url,
        "required" if settings.api_token else "off",
        os.path.abspath(settings.trace_dir),
        settings.reasoner,
        extra={"event": "http_serving", "url": server.url},
    )
    return OrchestratorCore(manager, server, settings.reasoner)
