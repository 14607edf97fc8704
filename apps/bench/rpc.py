"""``pigey bench rpc``: round-trip latency of the project's RPC layer next to raw zenoh.

Topology (as deployed): a zenoh router and the client in this process, the server in a child
process connected to the router. The child serves a small bench service through the project's
ServiceServer (zenoh and JSON lines) and, on the same zenoh session, two raw queryables that
reply with the same bytes from a plain callback. Payloads: a 1 KB request echoed back
("small"), and a 640x480x3 uint8 image reply ("image"). Measurements of the project path and
of raw zenoh are interleaved call by call so machine noise hits both alike.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import statistics
import subprocess
import sys
import time
from collections.abc import Callable, Iterator

import numpy as np
import zenoh
from pigey_protocol import Array, Message, ServiceClient, ServiceServer
from pigey_protocol.services import HEALTH, MethodSpec, ServiceSpec
from pigey_protocol.testing import local_router, private_namespace
from pigey_protocol.transport import (
    JsonLinesClientTransport,
    JsonLinesServerTransport,
    ZenohClientTransport,
    ZenohConfig,
    ZenohServerTransport,
    open_session,
)

from pigey.settings import subprocess_env

SMALL_BYTES = 1024
IMAGE_SHAPE = (480, 640, 3)


class EchoRequest(Message):
    data: bytes


class EchoReply(Message):
    data: bytes


class ImageRequest(Message):
    height: int
    width: int


class ImageReply(Message):
    image: Array((None, None, 3), "uint8")


ECHO = MethodSpec("echo", EchoRequest, EchoReply, "Echo the bytes back.")
IMAGE = MethodSpec("image", ImageRequest, ImageReply, "An RGB image of the requested size.")
BENCH_SPEC = ServiceSpec("rpc_bench", "RPC benchmark service.", (HEALTH, ECHO, IMAGE))


class BenchCore:
    backend_name = "bench"

    def __init__(self) -> None:
        self._image = np.random.default_rng(0).integers(0, 255, IMAGE_SHAPE, dtype=np.uint8)

    def echo(self, request: EchoRequest) -> EchoReply:
        return EchoReply(data=request.data)

    def image(self, request: ImageRequest) -> ImageReply:
        if (request.height, request.width) != IMAGE_SHAPE[:2]:
            return ImageReply(image=np.zeros((request.height, request.width, 3), np.uint8))
        return ImageReply(image=self._image)


def serve_bench(router_endpoint: str, namespace: str) -> None:
    """Child process: the bench service (both transports) and the raw queryables."""
    session = open_session(ZenohConfig(mode="client", connect=(router_endpoint,)), attempts=20)
    image_bytes = bytes(IMAGE_SHAPE[0] * IMAGE_SHAPE[1] * IMAGE_SHAPE[2])

    def raw_echo(query: zenoh.Query) -> None:
        query.reply(query.key_expr, query.payload.to_bytes())

    def raw_image(query: zenoh.Query) -> None:
        query.reply(query.key_expr, image_bytes)

    raw = [
        session.declare_queryable(f"rawbench/{namespace}/echo", raw_echo),
        session.declare_queryable(f"rawbench/{namespace}/image", raw_image),
    ]
    jsonl = JsonLinesServerTransport("127.0.0.1", 0)
    server = ServiceServer(BENCH_SPEC, BenchCore(), [ZenohServerTransport(session), jsonl], namespace=namespace)
    server.start()
    print(f"READY {jsonl.port}", flush=True)
    try:
        with contextlib.suppress(KeyboardInterrupt):
            server.serve_forever()
    finally:
        for q in raw:
            q.undeclare()
        session.close()


@contextlib.contextmanager
def bench_server(router_endpoint: str, namespace: str) -> Iterator[int]:
    cmd = [sys.executable, "-m", "apps.bench.rpc", "--serve", router_endpoint, namespace]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, text=True, env=subprocess_env(PIGEY_LOG_LEVEL="warning"))
    try:
        assert proc.stdout is not None
        line = proc.stdout.readline()
        if not line.startswith("READY "):
            raise RuntimeError(f"bench server did not start (got {line!r})")
        yield int(line.split()[1])
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()


def _time_calls(fn: Callable[[], object], n: int) -> list[float]:
    samples = []
    for _ in range(n):
        t0 = time.perf_counter()
        fn()
        samples.append(time.perf_counter() - t0)
    return samples


def _stats(samples: list[float]) -> tuple[float, float]:
    ordered = sorted(samples)
    return statistics.median(ordered) * 1e3, ordered[min(len(ordered) - 1, int(0.9 * len(ordered)))] * 1e3


def run_rpc_bench(iterations: int = 1000) -> dict:
    """Measure and return the JSON-ready result (milliseconds)."""
    namespace = private_namespace("bench")
    with local_router() as router_endpoint, bench_server(router_endpoint, namespace) as jsonl_port:
        session = open_session(ZenohConfig(mode="client", connect=(router_endpoint,)), attempts=20)
        try:
            zclient = ServiceClient(BENCH_SPEC, ZenohClientTransport(session, namespace))
            jclient = ServiceClient(BENCH_SPEC, JsonLinesClientTransport("127.0.0.1", jsonl_port))
            small = EchoRequest(data=os.urandom(SMALL_BYTES))
            image = ImageRequest(height=IMAGE_SHAPE[0], width=IMAGE_SHAPE[1])
            raw_small_payload = small.data

            def raw_get(key: str, payload: bytes) -> Callable[[], bytes]:
                def call() -> bytes:
                    for reply in session.get(key, payload=payload, timeout=5.0):
                        return reply.ok.payload.to_bytes()
                    raise RuntimeError(f"raw zenoh get on {key} got no reply")

                return call

            cases = {
                ("zenoh", "small"): lambda: zclient.call(ECHO, small),
                ("zenoh", "image"): lambda: zclient.call(IMAGE, image),
                ("jsonl", "small"): lambda: jclient.call(ECHO, small),
                ("jsonl", "image"): lambda: jclient.call(IMAGE, image),
                ("raw", "small"): raw_get(f"rawbench/{namespace}/echo", raw_small_payload),
                ("raw", "image"): raw_get(f"rawbench/{namespace}/image", b""),
            }
            _wait_for(cases[("zenoh", "small")])
            checks = zclient.call(IMAGE, image).image
            assert checks.shape == IMAGE_SHAPE and zclient.call(ECHO, small).data == small.data
            samples: dict[tuple[str, str], list[float]] = {k: [] for k in cases}
            for fn in cases.values():  # warm up every path
                _time_calls(fn, 20)
            # Interleave call by call, so drift and noise from other load hit every path alike.
            for i in range(iterations):
                for key, fn in cases.items():
                    if key[1] == "image" and i % 2:
                        continue  # half as many image samples: each is ~1 MB
                    t0 = time.perf_counter()
                    fn()
                    samples[key].append(time.perf_counter() - t0)
            jclient.close()
        finally:
            session.close()
    result: dict[str, dict] = {}
    for transport in ("zenoh", "jsonl"):
        result[transport] = {}
        for payload in ("small", "image"):
            med, p90 = _stats(samples[(transport, payload)])
            raw_med, raw_p90 = _stats(samples[("raw", payload)])
            result[transport][payload] = {
                "median_ms": round(med, 4),
                "p90_ms": round(p90, 4),
                "raw_median_ms": round(raw_med, 4),
                "raw_p90_ms": round(raw_p90, 4),
                "ratio": round(med / raw_med, 3),
                "samples": len(samples[(transport, payload)]),
            }
    result["setup"] = {
        "small_request_bytes": SMALL_BYTES,
        "image_reply_shape": list(IMAGE_SHAPE),
        "topology": "client and router in one process, server in another; zenoh client mode on loopback",
        "raw": "zenoh session.get against a callback queryable replying the same bytes, same session",
    }
    return result


def _wait_for(fn: Callable[[], object], timeout_s: float = 20.0) -> None:
    deadline = time.monotonic() + timeout_s
    while True:
        try:
            fn()
            return
        except Exception:
            if time.monotonic() > deadline:
                raise
            time.sleep(0.1)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="apps.bench.rpc")
    parser.add_argument("--serve", nargs=2, metavar=("ROUTER", "NAMESPACE"), help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.serve:
        serve_bench(*args.serve)
        return 0
    print(json.dumps(run_rpc_bench()))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
