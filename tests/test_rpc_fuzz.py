"""Malformed requests to every method of every real service: each gets a typed error (never an
``internal`` one, never a crash), and every service still answers afterwards.

Mutations of each method's example request, seeded: wrongly typed fields (a number where a string
goes, a map where a list goes, …), a missing field, an unknown field, NaN / infinity / huge numbers
in numeric fields, truncated and random bytes. The services run as in deployment (one process each,
behind a router), with their real cores: the MuJoCo robot bridge, perception, TAMP, the VLA server.
"""

from __future__ import annotations

import math
import random

import msgpack
import pytest
from local_stacks import backend_stack
from pigey_protocol.codec import MSGPACK
from pigey_protocol.errors import ErrorReply
from pigey_protocol.services import SERVICES
from pigey_protocol.transport import ZenohClientTransport

from apps.run import BACKEND_SERVICES

MUTATIONS_PER_METHOD = 12
ODD_VALUES = ["a string", -7, 3.5, True, None, [1, "x"], {"k": [None]}, b"\x00\xff", -(2**63)]
NUMERIC_EDGES = [math.nan, math.inf, -math.inf, 1e308, -1e308, 2**63 - 1]


@pytest.fixture(scope="module")
def stack():
    with backend_stack("fuzz", log_level="error") as local:
        yield local


def _ext_hook(code: int, data: bytes) -> msgpack.ExtType:
    return msgpack.ExtType(code, data)


def mutations(example_payload: bytes, rng: random.Random) -> list[bytes]:
    base = msgpack.unpackb(example_payload, ext_hook=_ext_hook, raw=False, strict_map_key=False)
    out: list[bytes] = [
        b"",
        example_payload[: max(1, len(example_payload) // 2)],
        bytes(rng.randrange(256) for _ in range(40)),
    ]
    fields = list(base) if isinstance(base, dict) else []
    while len(out) < MUTATIONS_PER_METHOD:
        body = dict(base) if isinstance(base, dict) else {}
        choice = rng.randrange(4)
        if choice == 0 or not fields:
            body[f"unknown_{rng.randrange(1000)}"] = rng.choice(ODD_VALUES)
        elif choice == 1:
            body.pop(rng.choice(fields))
            if body == base:
                continue
        elif choice == 2:
            key = rng.choice(fields)
            wrong = [v for v in ODD_VALUES if type(v) is not type(base[key])]
            body[key] = rng.choice(wrong)
        else:
            numeric = [k for k in fields if isinstance(base[k], int | float) and not isinstance(base[k], bool)]
            if not numeric:
                continue
            body[rng.choice(numeric)] = rng.choice(NUMERIC_EDGES)
        out.append(msgpack.packb(body, use_bin_type=True))
    return out


@pytest.mark.parametrize("service", BACKEND_SERVICES)
def test_malformed_requests_get_typed_errors_and_the_service_survives(stack, service):
    assert stack.session is not None
    transport = ZenohClientTransport(stack.session, stack.config.namespace)
    spec = SERVICES[service]
    rng = random.Random(f"fuzz-{service}")
    cases = internal = 0
    for method in spec.methods:
        if method.name == "health":
            continue
        payload = MSGPACK.encode(method.request.example())
        for body in mutations(payload, rng):
            cases += 1
            ok, data = transport.call(service, method.name, body, min(method.timeout_s, 20.0))
            if ok:
                MSGPACK.decode(data, method.reply)  # a valid reply is fine: the mutation kept it valid
                continue
            error = MSGPACK.decode(data, ErrorReply)
            assert error.message, (method.name, error)
            if error.code.value == "internal":
                internal += 1
                pytest.fail(f"{service}.{method.name} answered internal for {body[:80]!r}: {error.message}")
        health = transport.call(service, "health", MSGPACK.encode(spec.methods[0].request()), 5.0)
        assert health[0], f"{service} stopped answering after fuzzing {method.name}"
    assert stack.children[service].process.poll() is None, f"{service} crashed"
    assert cases >= MUTATIONS_PER_METHOD * (len(spec.methods) - 1) and internal == 0
