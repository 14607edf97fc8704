"""The one registry of service implementations: service name -> factory that builds its core.

Factories are imported lazily so a process imports only the service it runs (the orchestrator
does not load MuJoCo). A factory takes a :class:`ServiceContext` and returns a core object
(see :mod:`pigey_protocol.server`).
"""

from __future__ import annotations

import dataclasses
import importlib
from collections.abc import Callable
from typing import Any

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
    try:
        target = SERVICE_FACTORIES[service]
    except KeyError:
        raise ConfigError(f"unknown service {service!r}; known: {', '.join(SERVICE_FACTORIES)}") from None
    module_name, _, attr = target.partition(":")
    return getattr(importlib.import_module(module_name), attr)
