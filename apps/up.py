"""``pigey up``: a local zenoh router plus every service as a child process, in the foreground.

It waits until each service's liveliness token appears (the service is built and serving),
prints where each listens, and on Ctrl-C (SIGINT) or SIGTERM stops the children (SIGTERM,
then SIGKILL after a grace period) and the router. A child that dies is reported; the others
keep serving, and the dead one can be restarted by hand with ``pigey serve <service>``.
"""

from __future__ import annotations

import dataclasses
import logging
import os
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Sequence
from typing import TextIO

import zenoh
from pigey_protocol import ServiceClient
from pigey_protocol.services import SERVICES, service_spec
from pigey_protocol.transport import ZenohClientTransport, ZenohConfig, live_services, open_session

from pigey.errors import ConfigError, PigeyError
from pigey.runtime.config import RuntimeConfig
from pigey.settings import subprocess_env

log = logging.getLogger("pigey.up")

STACK_ORDER = ("robot_bridge", "perception", "tamp", "vla_server", "orchestrator")


@dataclasses.dataclass
class Child:
    service: str
    process: subprocess.Popen
    reported_exit: bool = False


class LocalStack:
    """Router + service processes for one namespace. Use as a context manager."""

    def __init__(
        self,
        config: RuntimeConfig,
        services: Sequence[str] = STACK_ORDER,
        *,
        router_listen: str | None = None,
        start_router: bool = True,
        extra_env: dict[str, str] | None = None,
        service_args: dict[str, list[str]] | None = None,
        service_python: dict[str, str] | None = None,
    ) -> None:
        """``service_python`` runs a service with another interpreter (the libero robot bridge runs
        from ``.venv-libero``); the others run with this process's."""
        for name in services:
            service_spec(name)
        self.services = list(services)
        self.start_router = start_router
        self.router_endpoint = router_listen or (config.zenoh.connect[0] if config.zenoh.connect else "")
        if not self.router_endpoint:
            raise ConfigError("pigey up needs a router endpoint: --router-listen or --zenoh-connect")
        # Children connect to the router as clients; a wildcard listen address is reached on loopback.
        connect = self.router_endpoint.replace("0.0.0.0", "127.0.0.1").replace("[::]", "[::1]")
        self.config = dataclasses.replace(config, zenoh=ZenohConfig(mode="client", connect=(connect,)))
        self.extra_env = dict(extra_env or {})
        self.service_args = dict(service_args or {})
        self.service_python = dict(service_python or {})
        self.router: zenoh.Session | None = None
        self.session: zenoh.Session | None = None
        self.children: dict[str, Child] = {}

    # -- start ---------------------------------------------------------------------------------

    def __enter__(self) -> LocalStack:
        try:
            self.start()
        except BaseException:
            self.stop()
            raise
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop()

    def start(self) -> None:
        if self.start_router:
            try:
                self.router = open_session(ZenohConfig(mode="router", connect=(), listen=(self.router_endpoint,)))
            except Exception as exc:
                raise PigeyError(
                    f"cannot start the zenoh router on {self.router_endpoint}: {exc}. "
                    "Is another `pigey up` running? Pick another port with --router-listen."
                ) from exc
        self.session = open_session(self.config.zenoh, attempts=10)
        already = live_services(self.session, self.config.namespace, timeout_s=0.5) & set(self.services)
        if already:
            raise PigeyError(
                f"namespace {self.config.namespace!r} already has live {', '.join(sorted(already))}; "
                "stop that stack or use --namespace"
            )
        for name in self.services:
            self._spawn(name)

    def _spawn(self, name: str) -> None:
        # the child stops by itself if this process dies without stopping it (a crash, SIGKILL)
        env = subprocess_env(**self.config.child_env(), PIGEY_PARENT_PID=str(os.getpid()), **self.extra_env)
        python = self.service_python.get(name, sys.executable)
        cmd = [python, "-m", "pigey", "serve", name, *self.service_args.get(name, [])]
        self.children[name] = Child(name, subprocess.Popen(cmd, env=env, stdin=subprocess.DEVNULL))

    def restart(self, name: str, timeout_s: float = 60.0) -> None:
        """Start ``name`` again after it died (or stop and start it), and wait until it is live."""
        old = self.children.get(name)
        if old is not None and old.process.poll() is None:
            old.process.terminate()
            old.process.wait(timeout=10)
        self._spawn(name)
        self.wait_live(timeout_s)

    def wait_live(self, timeout_s: float = 60.0) -> float:
        """Block until every service is live; returns the seconds it took. Raises if one dies."""
        assert self.session is not None
        started = time.monotonic()
        wanted = set(self.services)
        while True:
            live = live_services(self.session, self.config.namespace, timeout_s=0.5)
            if wanted <= live:
                return time.monotonic() - started
            for child in self.children.values():
                code = child.process.poll()
                if code is not None and child.service not in live:
                    raise PigeyError(f"{child.service} exited with code {code} before it was live; see its log above")
            if time.monotonic() - started > timeout_s:
                missing = ", ".join(sorted(wanted - live))
                raise PigeyError(f"not live after {timeout_s:.0f} s: {missing}")
            time.sleep(0.1)

    # -- report --------------------------------------------------------------------------------

    def health_table(self, timeout_s: float = 5.0) -> list[dict[str, object]]:
        """One row per service: pid, backend, where it listens, health round trip (ms)."""
        assert self.session is not None
        transport = ZenohClientTransport(self.session, self.config.namespace)
        rows = []
        for name in self.services:
            row: dict[str, object] = {"service": name, "pid": self.children[name].process.pid}
            try:
                health, rtt = ServiceClient(SERVICES[name], transport).health(timeout_s)
                row.update(
                    backend=health.backend,
                    ready=health.ready,
                    listens=" ".join(health.transports),
                    methods=len(health.methods),
                    health_ms=round(rtt * 1e3, 2),
                )
            except PigeyError as exc:
                row.update(error=str(exc))
            except Exception as exc:  # noqa: BLE001 - an RpcError is reported, not raised
                row.update(error=str(exc))
            rows.append(row)
        return rows

    def reap(self) -> list[tuple[str, int]]:
        """Children that exited since the last call: (service, exit code)."""
        dead = []
        for child in self.children.values():
            code = child.process.poll()
            if code is not None and not child.reported_exit:
                child.reported_exit = True
                dead.append((child.service, code))
        return dead

    # -- stop ----------------------------------------------------------------------------------

    def stop(self, grace_s: float = 10.0) -> None:
        for child in self.children.values():
            if child.process.poll() is None:
                child.process.send_signal(signal.SIGTERM)
        deadline = time.monotonic() + grace_s
        for child in self.children.values():
            try:
                child.process.wait(timeout=max(0.1, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                log.warning("%s did not stop within %.0f s; killing it", child.service, grace_s)
                child.process.kill()
                child.process.wait()
        if self.session is not None:
            self.session.close()
            self.session = None
        if self.router is not None:
            self.router.close()
            self.router = None


def viewer_url(rows: list[dict[str, object]]) -> str | None:
    """The web viewer's URL: the ``http:`` address the orchestrator's health lists, or None."""
    for r in rows:
        for address in str(r.get("listens", "")).split():
            if r["service"] == "orchestrator" and address.startswith("http:"):
                return address.removeprefix("http:").rstrip("/") + "/"
    return None


def print_table(rows: list[dict[str, object]], out: TextIO) -> None:
    """The start-up table: one row per service, then the viewer's URL when the orchestrator serves it."""
    cols = ["service", "pid", "backend", "health_ms", "listens"]
    widths = {c: max(len(c), *(len(str(r.get(c, ""))) for r in rows)) for c in cols}
    out.write("  ".join(c.ljust(widths[c]) for c in cols) + "\n")
    for r in rows:
        if "error" in r:
            out.write(f"{str(r['service']).ljust(widths['service'])}  ERROR {r['error']}\n")
        else:
            out.write("  ".join(str(r.get(c, "")).ljust(widths[c]) for c in cols) + "\n")
    url = viewer_url(rows)
    if url is not None:
        out.write(f"viewer: {url}  (HTTP API: {url}docs)\n")
    out.flush()


def run_up(
    config: RuntimeConfig,
    services: Sequence[str],
    *,
    router_listen: str,
    start_router: bool,
    startup_timeout_s: float,
    extra_env: dict[str, str] | None = None,
) -> int:
    stop = threading.Event()

    def on_signal(signum: int, _frame: object) -> None:
        stop.set()

    signal.signal(signal.SIGINT, on_signal)
    signal.signal(signal.SIGTERM, on_signal)
    out = sys.stdout
    with LocalStack(
        config, services, router_listen=router_listen, start_router=start_router, extra_env=extra_env
    ) as stack:
        if start_router:
            out.write(f"zenoh router listening on {stack.router_endpoint}\n")
        took = stack.wait_live(startup_timeout_s)
        print_table(stack.health_table(), out)
        out.write(
            f"all {len(stack.services)} services live in namespace {config.namespace!r} after {took:.1f} s; "
            "Ctrl-C stops them\n"
        )
        out.flush()
        while not stop.wait(0.5):
            for service, code in stack.reap():
                log.error("%s exited with code %s; restart it with `pigey serve %s`", service, code, service)
        out.write("stopping...\n")
        out.flush()
    out.write("stopped\n")
    return 0
