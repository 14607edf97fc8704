"""``InProcessClient``: the ``ServiceClient`` call interface over a core in the same process.

For the benchmark, embedded stacks and tests that want real cores without a transport:
``InProcessClient(robot_bridge.SPEC, bridge_core).call(robot_bridge.OBSERVE, request)`` calls
``bridge_core.observe(request)``. Methods the core lacks raise ``Unavailable``, as a server would.
"""

from __future__ import annotations

from typing import Any

from pigey_protocol.errors import BadRequest, Unavailable
from pigey_protocol.services import MethodSpec, ServiceSpec


class InProcessClient:
    def __init__(self, spec: ServiceSpec, core: Any) -> None:
        self.spec = spec
        self.core = core

    def call(self, method: MethodSpec | str, request: Any = None, *, timeout_s: float | None = None) -> Any:
        spec = self.spec.method(method) if isinstance(method, str) else method
        if not self.spec.has(spec.name):
            raise BadRequest(f"method {spec.name!r} is not part of service {self.spec.name}")
        handler = getattr(self.core, spec.name, None)
        if handler is None:
            raise Unavailable(f"{self.spec.name}.{spec.name} is not implemented by {type(self.core).__name__}")
        return handler(request if request is not None else spec.request())

    def close(self) -> None:
        """Nothing to release (the interface matches ``ServiceClient``)."""
