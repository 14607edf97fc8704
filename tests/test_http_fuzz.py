"""Fuzz the orchestrator's HTTP API from its own OpenAPI schema with schemathesis, against the real app
(real uvicorn on loopback, a token required, episodes on fake backends).

- every operation: bodies, path and query parameters and headers drawn from the schema, valid and
  invalid; schemathesis's checks (no 5xx, status codes and content types the schema declares, replies
  that match their schema, invalid data refused, valid data accepted);
- stateful: sequences that follow the schema's links (create an episode, then get it, follow its
  events, cancel it);
- requests without the token or with a wrong one get 401 / 403, never data.
"""

from __future__ import annotations

import pytest
import schemathesis
from hypothesis import HealthCheck, Phase, given, settings
from schemathesis.generation.modes import GenerationMode
from schemathesis.specs.openapi.checks import ignored_auth
from test_orchestrator_http import TOKEN, Harness

AUTH = {"Authorization": f"Bearer {TOKEN}"}
TIMEOUT_S = 15.0
FUZZ = settings(
    max_examples=15,
    deadline=None,
    derandomize=True,  # the same cases every run: a failure is a finding to fix, not a flake
    # no "explain" phase: it re-parses library sources with ast, which once failed inside hypothesis itself
    # (SystemError from ast with a KeyError in hypothesis's cache) and was reported as a flaky finding
    phases=[Phase.explicit, Phase.reuse, Phase.generate, Phase.target, Phase.shrink],
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow, HealthCheck.filter_too_much],
)


@pytest.fixture(scope="module")
def api(tmp_path_factory):
    harness = Harness(tmp_path_factory.mktemp("fuzz"), api_token=TOKEN, max_queue=4)
    yield harness
    harness.close()


@pytest.fixture(scope="module")
def api_schema(api):
    return schemathesis.openapi.from_url(f"{api.server.url}/openapi.json", headers=AUTH)


def _operations(api_schema) -> list:
    return [result.ok() for result in api_schema.get_all_operations()]


@pytest.mark.parametrize("mode", [GenerationMode.POSITIVE, GenerationMode.NEGATIVE])
def test_every_operation_answers_as_its_schema_says(api, api_schema, mode):
    # (schemathesis.pytest.from_fixture needs a pytest private attribute pytest 9 no longer has: the
    # operations are driven here with their own hypothesis strategies instead)
    operations = _operations(api_schema)
    assert len(operations) >= 9
    for operation in operations:

        @given(case=operation.as_strategy(generation_mode=mode))
        @FUZZ
        def check(case):
            response = case.call(base_url=api.server.url, headers=AUTH, timeout=TIMEOUT_S)
            case.validate_response(response, additional_checks=[ignored_auth])

        check()


def test_stateful_sequences_along_the_schema_links(api, api_schema):
    base = api_schema.as_state_machine()

    followed = []  # (operation, status) of calls on an episode the sequence created

    class Machine(base):  # type: ignore[misc, valid-type]
        def get_call_kwargs(self, case):
            return {"base_url": api.server.url, "headers": AUTH, "timeout": TIMEOUT_S}

        def after_call(self, response, case):
            super().after_call(response, case)
            if "{episode_id}" in case.operation.path and response.status_code < 300:
                followed.append((case.operation.label, response.status_code))

    Machine.run(settings=settings(FUZZ, max_examples=15, stateful_step_count=5))
    assert followed, "no sequence followed a link from a created episode"


def test_oversize_bodies_are_refused_with_413(api):
    big = b'{"instruction": "' + b"x" * 2_000_000 + b'"}'
    response = api.client.post("/v1/episodes", content=big, headers={"content-type": "application/json"})
    assert response.status_code == 413 and "limited to" in response.json()["message"]

    def chunks():
        for _ in range(40):
            yield b"x" * 50_000

    response = api.client.post("/v1/episodes", content=chunks(), headers={"content-type": "application/json"})
    assert response.status_code == 413
    assert api.client.get("/v1/episodes").status_code == 200  # still serving
