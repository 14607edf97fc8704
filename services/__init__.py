"""The five Pigey services (layer 3 of 4; see :mod:`pigey` for the layers).

Each service is a pure core plus a factory the shared runtime serves. A service imports only the
protocol (:mod:`pigey_protocol`) and the library (:mod:`pigey`: runtime, kinematics, errors, the
task format), never another service and never an app; the orchestrator never imports a simulator
module. The runtime finds each service's factory, and each service its backends, through entry
points declared in ``pyproject.toml`` (groups ``pigey.services``, ``pigey.robot_backends``,
``pigey.detectors``, ``pigey.vla_backends``, ``pigey.reasoners``, …). ``tests/test_architecture.py``
enforces all of this with import-linter.
"""
