"""Fuzz the orchestrator's HTTP API from its own OpenAPI schema: every operation, path parameters and
JSON bodies drawn by hypothesis (valid-shaped episode requests with wrong or extreme values, arbitrary
JSON, non-JSON bytes). No case may get a 5xx; every 4xx carries a readable message."""

from __future__ import annotations

import re
import urllib.parse

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from test_orchestrator_http import Harness

JSON_LEAVES = (
    st.none()
    | st.booleans()
    | st.integers(-(2**70), 2**70)
    | st.floats(allow_nan=False, allow_infinity=False)
    | st.text(max_size=30)
)
JSON = st.recursive(
    JSON_LEAVES,
    lambda inner: st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=10), inner, max_size=4),
    max_leaves=12,
)


@pytest.fixture(scope="module")
def api(tmp_path_factory):
    harness = Harness(tmp_path_factory.mktemp("fuzz"), max_queue=4)
    operations = []
    for path, items in harness.client.get("/openapi.json").json()["paths"].items():
        for method, op in items.items():
            operations.append((method.upper(), path, "requestBody" in op))
    yield harness, operations
    harness.close()


def episode_bodies(schema_fields: list[str]):
    """Episode-shaped bodies: the schema's own fields, each with an arbitrary JSON value."""
    return st.dictionaries(st.sampled_from(schema_fields), JSON, max_size=len(schema_fields))


FIELDS = [
    "instruction",
    "reasoner",
    "condition",
    "max_steps",
    "max_consecutive_failures",
    "rollout_steps",
    "script",
    "scene",
    "seed",
]


@settings(
    max_examples=250, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow]
)
@given(
    data=st.data(),
    body=episode_bodies(FIELDS) | JSON,
    param=st.text(max_size=40) | st.sampled_from(["..", "../../etc/passwd", "%00", "a" * 500, "step_001_wrist.png"]),
    raw=st.none() | st.binary(max_size=40),
)
def test_no_request_gets_a_server_error(api, data, body, param, raw):
    harness, operations = api
    method, path, has_body = data.draw(st.sampled_from(operations))
    url = re.sub(r"\{[^}]+\}", urllib.parse.quote(param, safe="") or "x", path)
    kwargs = {}
    if has_body or method == "POST":
        kwargs = (
            {"content": raw, "headers": {"content-type": "application/json"}} if raw is not None else {"json": body}
        )
    if path.endswith("/events"):
        kwargs["timeout"] = 2.0
    response = harness.client.request(method, url, **kwargs)
    assert response.status_code < 500, (method, url, kwargs, response.status_code, response.text[:300])
    if 400 <= response.status_code < 500 and response.headers.get("content-type", "").startswith("application/json"):
        detail = response.json()
        assert detail.get("message") or detail.get("detail"), detail


def test_oversize_bodies_are_refused_with_413(api):
    harness, _ = api
    big = b'{"instruction": "' + b"x" * 2_000_000 + b'"}'
    response = harness.client.post("/v1/episodes", content=big, headers={"content-type": "application/json"})
    assert response.status_code == 413 and "limited to" in response.json()["message"]

    def chunks():
        for _ in range(40):
            yield b"x" * 50_000

    response = harness.client.post("/v1/episodes", content=chunks(), headers={"content-type": "application/json"})
    assert response.status_code == 413
    assert harness.client.get("/v1/episodes").status_code == 200  # still serving
