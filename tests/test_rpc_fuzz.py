"""Malformed requests to every method of every real service: each gets a typed error (never an
``internal`` one, never a crash), and every service still answers afterwards. Then hostile sizes and
shapes (a payload over the stack's limit, a deeply nested value, a huge array or list, an array whose
header lies about its size) and many concurrent callers mixing good and bad requests.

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


PAYLOAD_LIMIT = 4 * 1024 * 1024  # the stack's PIGEY_MAX_PAYLOAD_BYTES here (default 64 MiB)


@pytest.fixture(scope="module")
def stack():
    with backend_stack("fuzz", log_level="error", max_payload_bytes=PAYLOAD_LIMIT) as local:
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


def _first_method(service: str):
    return next(m for m in SERVICES[service].methods if m.name != "health")


def hostile_payloads(example: bytes) -> dict[str, bytes]:
    """Named payloads built on a method's example request."""
    base = msgpack.unpackb(example, ext_hook=_ext_hook, raw=False, strict_map_key=False)
    base = base if isinstance(base, dict) else {}
    field = next(iter(base), "x")

    def with_value(value) -> bytes:
        return msgpack.packb({**base, field: value}, use_bin_type=True)

    lying = {"__ndarray__": True, "dtype": "<f8", "shape": [1 << 20, 1 << 20], "data": msgpack.ExtType(1, b"\0" * 8)}
    return {
        "oversized": with_value("x" * (PAYLOAD_LIMIT + 1024)),
        # {field: [[[...[1]...]]]}, 5,000 deep, written by hand (msgpack-python refuses to pack it)
        "deeply_nested": b"\x81" + msgpack.packb(field) + b"\x91" * 5_000 + b"\x01",
        "huge_list": with_value(list(range(300_000))),
        "huge_map": with_value({str(i): i for i in range(100_000)}),
        "lying_array_header": with_value(lying),
        "object_dtype_array": with_value({**lying, "dtype": "|O", "shape": [1]}),
    }


@pytest.mark.parametrize("service", BACKEND_SERVICES)
def test_hostile_sizes_and_shapes_get_typed_errors_and_the_service_survives(stack, service):
    transport = ZenohClientTransport(stack.session, stack.config.namespace, max_payload_bytes=4 * PAYLOAD_LIMIT)
    method = _first_method(service)
    for name, body in hostile_payloads(MSGPACK.encode(method.request.example())).items():
        ok, data = transport.call(service, method.name, body, 30.0)
        if ok:
            MSGPACK.decode(data, method.reply)  # e.g. a list where the field takes one: valid reply
            continue
        error = MSGPACK.decode(data, ErrorReply)
        assert error.code.value != "internal", (service, method.name, name, error.message[:300])
        if name == "oversized":
            assert error.code.value == "too_large", (service, name, error)
        ok, _ = transport.call(service, "health", MSGPACK.encode(SERVICES[service].methods[0].request()), 10.0)
        assert ok, f"{service} stopped answering after {name}"
    assert stack.children[service].process.poll() is None, f"{service} crashed"


def test_concurrent_callers_mixing_good_and_bad_requests_all_get_answers(stack):
    """16 callers at once, each 12 calls across the services: health (must succeed) and malformed bodies
    (must get a typed error, never internal); nothing is lost or crosses over between callers."""
    import concurrent.futures

    def caller(index: int) -> list[str]:
        transport = ZenohClientTransport(stack.session, stack.config.namespace)
        rng, problems = random.Random(f"concurrent-{index}"), []
        for i in range(12):
            service = BACKEND_SERVICES[(index + i) % len(BACKEND_SERVICES)]
            spec = SERVICES[service]
            if i % 2 == 0:
                ok, data = transport.call(service, "health", MSGPACK.encode(spec.methods[0].request()), 20.0)
                reply = MSGPACK.decode(data, spec.methods[0].reply) if ok else None
                if reply is None or reply.service != service:
                    problems.append(f"{service}.health answered {data[:100]!r}")
                continue
            method = _first_method(service)
            body = rng.choice(mutations(MSGPACK.encode(method.request.example()), rng)[:3])  # undecodable ones
            ok, data = transport.call(service, method.name, body, 20.0)
            if not ok and MSGPACK.decode(data, ErrorReply).code.value == "internal":
                problems.append(f"{service}.{method.name} internal for {body[:40]!r}")
        return problems

    with concurrent.futures.ThreadPoolExecutor(max_workers=16) as pool:
        problems = [p for ps in pool.map(caller, range(16)) for p in ps]
    assert not problems, problems
    for service in BACKEND_SERVICES:
        assert stack.children[service].process.poll() is None, f"{service} crashed"
