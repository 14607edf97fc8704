"""Plug-in lookup by entry points: service name -> factory, backend name -> builder, and so on.

Nothing here names a service. Each implementation is declared in ``pyproject.toml`` under
``[project.entry-points."<group>"]`` and read with :mod:`importlib.metadata`, so a package outside
this repository adds a backend by declaring an entry point in its own metadata. Entry points are
loaded on demand, so a process imports only what it runs (the orchestrator does not load MuJoCo).

Groups (the value is ``"module:attribute"``; what the attribute is depends on the group):

- ``pigey.services``: service name -> factory taking a :class:`ServiceContext`, returning a core
  (see :mod:`pigey_protocol.server`).
- ``pigey.robot_backends``, ``pigey.tamp_backends``, ``pigey.vla_backends``: backend name ->
  builder taking a :class:`ServiceContext`.
- ``pigey.detectors``, ``pigey.reasoners``, ``pigey.embedders``: name -> factory.

An unknown name gets a :class:`~pigey.errors.ConfigError` (or the caller's error type) with a
did-you-mean and the names that exist.
"""

from __future__ import annotations

import dataclasses
import difflib
import importlib
from collections.abc import Callable, Mapping
from importlib.metadata import EntryPoint, entry_points
from typing import Any, TypeVar

from ..errors import ConfigError
from ..settings import Settings
from .config import RuntimeConfig
from .connections import ServiceConnections

SERVICES_GROUP = "pigey.services"
ROBOT_BACKENDS = "pigey.robot_backends"
TAMP_BACKENDS = "pigey.tamp_backends"
VLA_BACKENDS = "pigey.vla_backends"
DETECTORS = "pigey.detectors"
REASONERS = "pigey.reasoners"
EMBEDDERS = "pigey.embedders"
GROUPS = (SERVICES_GROUP, ROBOT_BACKENDS, TAMP_BACKENDS, VLA_BACKENDS, DETECTORS, REASONERS, EMBEDDERS)


@dataclasses.dataclass
class ServiceContext:
    """What a core factory receives: the process configuration, clients for other services, and the
    settings (:mod:`pigey.settings`; each group is read when the factory asks for it)."""

    service: str
    config: RuntimeConfig
    connections: ServiceConnections
    options: dict[str, Any] = dataclasses.field(default_factory=dict)  # service-specific flags
    settings: Settings = dataclasses.field(default_factory=Settings)


def registered(group: str) -> dict[str, EntryPoint]:
    """Name -> entry point for every implementation installed under ``group``, sorted by name."""
    found = {ep.name: ep for ep in entry_points(group=group)}
    if not found:
        raise ConfigError(
            f"no entry points in group {group!r}: the pigey package's metadata is missing; "
            "reinstall it (`make setup`, or `pip install -e .` in the checkout)"
        )
    return dict(sorted(found.items()))


def load_registered(group: str, name: str, what: str, error: type[Exception] = ConfigError) -> Any:
    """The object entry point ``name`` of ``group`` names, imported now; ``error`` with a did-you-mean if none."""
    return choose(registered(group), name, what, error).load()


def factory_for(service: str) -> Callable[[ServiceContext], Any]:
    """The factory of ``service`` (group ``pigey.services``)."""
    return load_registered(SERVICES_GROUP, service, "service")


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


def build_backend(context: ServiceContext, group: str, name: str, what: str) -> Any:
    """A service's backend: ``context.options["backend"]``, else ``name``, built by ``group``'s entry point."""
    chosen = context.options.get("backend") or name
    return load_registered(group, chosen, what)(context)
