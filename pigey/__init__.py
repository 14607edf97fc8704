"""Pigey's library layer: what every service and app shares, and nothing that is a service.

The project is four layers; each imports only the layers below it (``tests/test_architecture.py``
runs the import contract in ``pyproject.toml`` that keeps it so):

1. ``protocol/pigey_protocol`` — messages, codec, keys, typed errors, transports. No project imports.
2. ``pigey`` (this package) — the library: :mod:`pigey.runtime` (serving a core, configuration,
   logs, connections, the entry-point registry), :mod:`pigey.kinematics`, :mod:`pigey.errors`,
   :mod:`pigey.task` (the task-file format: schema, loading and validation, predicates, built-in
   scenes). It names no service.
3. ``services/<name>`` — the five services; each imports layers 1–2 only, never another service.
   They are found through entry points (``[project.entry-points."pigey.services"]``).
4. ``apps`` — the ``pigey`` CLI, ``pigey eval``, ``pigey bench`` and the bring-up (run, up, smoke),
   which may import anything.

The library is named ``pigey`` because it is what a service author imports (``pigey.runtime``,
``pigey.task``); the apps are a separate package so that nothing in the library can reach them.
"""

from pigey_protocol import VERSION as __version__

__all__ = ["__version__"]
