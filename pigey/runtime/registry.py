"""The one registry of service implementations: service name -> factory that builds its core.

Factories are imported lazily so a process imports only the service it runs (the orchestrator
does not load MuJoCo). A factory takes a :class:`ServiceContext` and returns a core object
(see :mod:`pigey_protocol.server`).
"""

from __future__ import annotations

import dataclasses
import difflib
import importlib
import os
from collections.abc import Callable, Mapping
from typing import Any, TypeVar

from pigey_protocol.services import SERVICES

from ..errors import ConfigError
from .config import RuntimeConfig
from .connections import ServiceConnections

# A service whose implementation has not landed is served by the placeholder, whose every
# method answers `unavailable`; each service's issue replaces its line with its own factory.
_PLACEHOLDER = "pigey.runtime.placeholder:build"
SERVICE_FACTORIES: dict[str, str] = {
    "robot_bridge": "services.robot_bridge.service:build",
    "perception": "services.perception.service:build",
    "tamp": "services.tamp.service:build",
    "vla_server": "services.vla_server.service:build",
    "orchestrator": "services.orchestrator.service:build",
}
assert SERVICE_FACTORIES.keys() == SERVICES.keys(), "every service in the protocol needs a factory"


@dataclasses.dataclass
class ServiceContext:
    """What a core factory receives: the process configuration and clients for other services."""

    service: str
    config: RuntimeConfig
    connections: ServiceConnections
    options: dict[str, Any] = dataclasses.field(default_factory=dict)  # service-specific flags


def factory_for(service: str) -> Callable[[ServiceContext], Any]:
    return load_target(choose(SERVICE_FACTORIES, service, "service"))


T = TypeVar("T")


def choose(options: Mapping[str, T], name: str, what: str, error: type[Exception] = ConfigError) -> T:
    """``options[name]``, or ``error`` saying what exists (with a did-you-mean) — every registry's lookup."""
    if name in options:
        return options[name]
    close = difflib.get_close_matches(name, list(options), n=1)
    hint = f" Did you mean {close[0]!r}?" if close else ""
    raise error(f"unknown {what} {name!r}.{hint} Known: {', '.join(options)}")


def load_target(target: str) -> Any:
    """The object a ``"package.module:attribute.sub"`` string names, imported on demand."""
    module_name, _, attr = target.partition(":")
    value: Any = importlib.import_module(module_name)
    for part in attr.split("."):
        value = getattr(value, part)
    return value


def build_backend(
    context: ServiceContext,
    backends: Mapping[str, Callable[[ServiceContext], T]],
    env_var: str,
    default: str,
    what: str,
) -> T:
    """A service's backend: ``context.options["backend"]``, else ``$env_var``, else ``default``."""
    name = context.options.get("backend") or os.environ.get(env_var, default)
    return choose(backends, name, what)(context)
