"""Runtime configuration of a service or client process: CLI flags over environment over defaults.

The variables (``PIGEY_NAMESPACE``, ``PIGEY_ZENOH_*``, ``PIGEY_TRANSPORTS``, ``PIGEY_JSONL_*``,
``PIGEY_ENDPOINT_<SERVICE>``, ``PIGEY_MAX_PAYLOAD_BYTES``, ``PIGEY_LOG_*``) are
:class:`pigey.settings.RuntimeSettings`; ``pigey config`` lists them. :func:`load_config` merges
them with the connection flags and checks the result.
"""

from __future__ import annotations

import argparse
import dataclasses
import re
from collections.abc import Mapping

from pigey_protocol import keys
from pigey_protocol.services import SERVICES
from pigey_protocol.transport.base import DEFAULT_MAX_PAYLOAD_BYTES
from pigey_protocol.transport.zenoh import ZenohConfig, ZenohConfigError

from ..errors import ConfigError
from ..security import check_secret
from ..settings import RuntimeSettings

TRANSPORTS = ("zenoh", "jsonl")
DEFAULT_ROUTER_ENDPOINT = "tcp/127.0.0.1:7447"
DEFAULT_JSONL_PORTS = {"robot_bridge": 7611, "perception": 7612, "tamp": 7613, "vla_server": 7614, "orchestrator": 7615}
_JSONL_ENDPOINT = re.compile(r"^jsonl://(?P<host>[^:/\s]+|\[[0-9a-fA-F:]+\]):(?P<port>\d{1,5})$")


@dataclasses.dataclass(frozen=True)
class Endpoint:
    """How a client reaches one service."""

    kind: str  # "zenoh" or "jsonl"
    host: str = ""
    port: int = 0

    @staticmethod
    def parse(text: str, service: str) -> Endpoint:
        text = text.strip()
        if text == "zenoh":
            return Endpoint("zenoh")
        match = _JSONL_ENDPOINT.match(text)
        if not match or not 0 < int(match["port"]) < 65536:
            raise ConfigError(f"endpoint for {service} is {text!r}; use 'zenoh' or 'jsonl://HOST:PORT'")
        return Endpoint("jsonl", match["host"].strip("[]"), int(match["port"]))


@dataclasses.dataclass(frozen=True)
class RuntimeConfig:
    namespace: str = keys.DEFAULT_NAMESPACE
    zenoh: ZenohConfig = ZenohConfig()
    transports: tuple[str, ...] = ("zenoh",)
    jsonl_host: str = "127.0.0.1"
    jsonl_port: int | None = None  # None: the service's default port
    jsonl_token: str | None = dataclasses.field(default=None, repr=False)  # shared secret; never printed
    jsonl_max_connections: int = 64
    jsonl_idle_timeout_s: float | None = 300.0  # None: never
    endpoints: Mapping[str, Endpoint] = dataclasses.field(default_factory=dict)
    max_payload_bytes: int = DEFAULT_MAX_PAYLOAD_BYTES
    log_level: str = "info"
    log_format: str = "auto"

    def jsonl_port_for(self, service: str) -> int:
        return self.jsonl_port if self.jsonl_port is not None else DEFAULT_JSONL_PORTS.get(service, 0)

    def endpoint_for(self, service: str) -> Endpoint:
        return self.endpoints.get(service, Endpoint("zenoh"))

    def child_env(self) -> dict[str, str]:
        """Environment variables that reproduce this configuration in a child process."""
        env = {
            "PIGEY_NAMESPACE": self.namespace,
            "PIGEY_ZENOH_MODE": self.zenoh.mode,
            "PIGEY_ZENOH_CONNECT": ",".join(self.zenoh.connect),
            "PIGEY_ZENOH_LISTEN": ",".join(self.zenoh.listen),
            "PIGEY_TRANSPORTS": ",".join(self.transports),
            "PIGEY_JSONL_HOST": self.jsonl_host,
            "PIGEY_JSONL_MAX_CONNECTIONS": str(self.jsonl_max_connections),
            "PIGEY_JSONL_IDLE_TIMEOUT_S": str(self.jsonl_idle_timeout_s or 0),
            "PIGEY_MAX_PAYLOAD_BYTES": str(self.max_payload_bytes),
            "PIGEY_LOG_LEVEL": self.log_level,
            "PIGEY_LOG_FORMAT": self.log_format,
        }
        if self.jsonl_token:
            env["PIGEY_JSONL_TOKEN"] = self.jsonl_token
        if self.zenoh.config_file:
            env["PIGEY_ZENOH_CONFIG"] = self.zenoh.config_file
        for service, endpoint in self.endpoints.items():
            env[f"PIGEY_ENDPOINT_{service.upper()}"] = (
                "zenoh" if endpoint.kind == "zenoh" else f"jsonl://{endpoint.host}:{endpoint.port}"
            )
        return env


def add_runtime_arguments(parser: argparse.ArgumentParser) -> None:
    """The connection flags every Pigey program shares (each overrides its environment variable)."""
    g = parser.add_argument_group("connection (flags override PIGEY_* environment variables)")
    g.add_argument("--namespace", help="key namespace of this stack [PIGEY_NAMESPACE, default 'default']")
    g.add_argument("--zenoh-mode", choices=["client", "peer", "router"], help="[PIGEY_ZENOH_MODE, default client]")
    g.add_argument(
        "--zenoh-connect",
        action="append",
        metavar="ENDPOINT",
        help=f"zenoh endpoint to connect to, repeatable [PIGEY_ZENOH_CONNECT, default {DEFAULT_ROUTER_ENDPOINT}]",
    )
    g.add_argument(
        "--zenoh-listen", action="append", metavar="ENDPOINT", help="zenoh endpoint to listen on, repeatable"
    )
    g.add_argument("--zenoh-config", metavar="FILE", help="zenoh JSON5 config file (TLS, ACL) [PIGEY_ZENOH_CONFIG]")
    g.add_argument("--transport", action="append", choices=TRANSPORTS, help="serve on this transport, repeatable")
    g.add_argument("--jsonl-host", help="JSON-lines listen address [PIGEY_JSONL_HOST, default 127.0.0.1]")
    g.add_argument("--jsonl-port", type=int, help="JSON-lines port, 0 = any free [PIGEY_JSONL_PORT]")
    g.add_argument("--log-level", help="[PIGEY_LOG_LEVEL, default info]")
    g.add_argument("--log-format", choices=["json", "text", "auto"], help="[PIGEY_LOG_FORMAT, default auto]")


def _split(value: str | None) -> tuple[str, ...] | None:
    if value is None:
        return None
    return tuple(item.strip() for item in value.split(",") if item.strip())


def _in_range(number: int, name: str, low: int, high: int) -> int:
    if not low <= number <= high:
        raise ConfigError(f"{name}={number} is out of range [{low}, {high}]")
    return number


def load_config(args: argparse.Namespace | None = None, env: Mapping[str, str] | None = None) -> RuntimeConfig:
    """Build the configuration from parsed flags (see :func:`add_runtime_arguments`) and the runtime
    settings read from ``env`` (default: the process environment)."""
    s = RuntimeSettings.from_env(env)
    a = vars(args) if args is not None else {}

    def pick(flag: str, value: str | None) -> str | None:
        return a[flag] if a.get(flag) is not None else value

    namespace = pick("namespace", s.namespace) or keys.DEFAULT_NAMESPACE
    try:
        keys.check_chunk(namespace, "namespace")
    except ValueError as exc:
        raise ConfigError(str(exc)) from None

    connect = tuple(a["zenoh_connect"]) if a.get("zenoh_connect") else _split(s.zenoh_connect)
    listen = tuple(a["zenoh_listen"]) if a.get("zenoh_listen") else _split(s.zenoh_listen)
    mode = pick("zenoh_mode", s.zenoh_mode) or "client"
    try:
        zenoh_config = ZenohConfig(
            mode=mode,  # type: ignore[arg-type]
            connect=connect if connect is not None else (DEFAULT_ROUTER_ENDPOINT,),
            listen=listen or (),
            config_file=pick("zenoh_config", s.zenoh_config) or None,
        )
    except ZenohConfigError as exc:
        raise ConfigError(str(exc)) from None

    transports = tuple(a["transport"]) if a.get("transport") else _split(s.transports) or ("zenoh",)
    for t in transports:
        if t not in TRANSPORTS:
            raise ConfigError(f"transport {t!r} unknown; use {' or '.join(TRANSPORTS)}")
    transports = tuple(dict.fromkeys(transports))

    port_value = a.get("jsonl_port")
    if port_value is None and s.jsonl_port is not None:
        port_value = _in_range(s.jsonl_port, "PIGEY_JSONL_PORT", 0, 65535)
    if port_value is not None and not 0 <= port_value <= 65535:
        raise ConfigError(f"--jsonl-port {port_value} is out of range [0, 65535]")

    endpoints = {}
    for service in SERVICES:
        text = s.endpoint(service)
        if text:
            endpoints[service] = Endpoint.parse(text, service)

    max_payload = _in_range(s.max_payload_bytes, "PIGEY_MAX_PAYLOAD_BYTES", 1024, 1 << 31)

    log_format = pick("log_format", s.log_format) or "auto"
    if log_format not in ("json", "text", "auto"):
        raise ConfigError(f"PIGEY_LOG_FORMAT={log_format!r}; use json, text or auto")
    log_level = (pick("log_level", s.log_level) or "info").lower()
    if log_level not in ("debug", "info", "warning", "error", "critical"):
        raise ConfigError(f"log level {log_level!r} unknown; use debug, info, warning or error")

    return RuntimeConfig(
        namespace=namespace,
        zenoh=zenoh_config,
        transports=transports,
        jsonl_host=pick("jsonl_host", s.jsonl_host) or "127.0.0.1",
        jsonl_port=port_value,
        jsonl_token=check_secret("PIGEY_JSONL_TOKEN", s.jsonl_token),
        jsonl_max_connections=_in_range(s.jsonl_max_connections, "PIGEY_JSONL_MAX_CONNECTIONS", 1, 100_000),
        jsonl_idle_timeout_s=s.jsonl_idle_timeout_s if s.jsonl_idle_timeout_s > 0 else None,
        endpoints=endpoints,
        max_payload_bytes=max_payload,
        log_level=log_level,
        log_format=log_format,
    )
