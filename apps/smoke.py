"""``pigey smoke``: bring up the local stack, call every method of every service, stop it.

Each method is called once with a small valid request over zenoh. The check is that every
call comes back with its declared reply type or a typed error within its deadline; methods a
service does not implement yet answer ``unavailable``. Exit 0 when every service was live and
every call answered; 1 otherwise.
"""

from __future__ import annotations

import dataclasses
import json
import sys
import time

from pigey_protocol import RpcError, ServiceClient
from pigey_protocol.services import SERVICES
from pigey_protocol.testing import free_port, private_namespace
from pigey_protocol.transport import ZenohClientTransport

from apps.up import STACK_ORDER, LocalStack, print_table
from pigey.runtime.config import RuntimeConfig

CALL_TIMEOUT_S = 10.0


def run_smoke(config: RuntimeConfig, *, router_listen: str | None, as_json: bool) -> int:
    # A private namespace, and quiet children: the report on stdout is the point here.
    config = dataclasses.replace(config, namespace=private_namespace("smoke"), log_level="warning")
    router = router_listen or f"tcp/127.0.0.1:{free_port()}"
    out = sys.stdout
    started = time.monotonic()
    http_port = str(free_port())  # the orchestrator's HTTP API, away from a running stack's 8080
    with LocalStack(
        config, STACK_ORDER, router_listen=router, service_args={"orchestrator": ["--http-port", http_port]}
    ) as stack:
        took = stack.wait_live(120.0)
        health = stack.health_table()
        assert stack.session is not None
        transport = ZenohClientTransport(stack.session, config.namespace)
        calls = []
        for name in STACK_ORDER:
            client = ServiceClient(SERVICES[name], transport)
            for method in SERVICES[name].methods:
                t0 = time.perf_counter()
                try:
                    client.call(method, method.request.example(), timeout_s=min(CALL_TIMEOUT_S, method.timeout_s))
                    answer, answered = "ok", True
                except RpcError as err:
                    answer, answered = err.code.value, err.code.value != "timeout"
                calls.append(
                    {
                        "service": name,
                        "method": method.name,
                        "answer": answer,
                        "answered": answered,
                        "ms": round((time.perf_counter() - t0) * 1e3, 2),
                    }
                )
    ok = all("error" not in row for row in health) and all(c["answered"] for c in calls)
    summary = {
        "ok": ok,
        "namespace": config.namespace,
        "router": router,
        "live_after_s": round(took, 2),
        "wall_s": round(time.monotonic() - started, 2),
        "services": health,
        "calls": calls,
    }
    if as_json:
        out.write(json.dumps(summary) + "\n")
    else:
        out.write(f"stack live after {took:.1f} s on router {router}, namespace {config.namespace}\n")
        print_table(health, out)
        out.write(f"\n{'call':36} answer\n")
        for c in calls:
            out.write(f"{c['service'] + '.' + c['method']:36} {c['answer']} ({c['ms']} ms)\n")
        out.write(
            f"\nsmoke {'passed' if ok else 'FAILED'}: {len(calls)} calls, every one answered a typed reply\n"
            if ok
            else "\nsmoke FAILED: see the rows above\n"
        )
    return 0 if ok else 1
