"""The offline reasoner's optional model fallback (``PIGEY_OFFLINE_FALLBACK_URL``): a refused instruction
goes once to an OpenAI-compatible server (here a local fake, through the real ``openai`` SDK) with the
goal's JSON schema as the required output; the answer passes the typed goal checks or the refusal stands."""

from __future__ import annotations

import json

import pytest
from fakes.fake_chat_server import Reply
from fakes.fake_openai_server import FakeOpenAI

from services.orchestrator.errors import ReasonerError
from services.orchestrator.reasoners import goal as g
from services.orchestrator.reasoners.base import TurnView
from services.orchestrator.reasoners.fallback import GoalFallback
from services.orchestrator.reasoners.offline import OfflineReasoner

REFUSED = "Kindly relocate the doll unto yonder bowl, forthwith and posthaste."
GOAL = {
    "step": "place",
    "obj": {"text": "the doll", "kinds": ["doll"]},
    "relation": "in",
    "dest": {"text": "yonder bowl", "kinds": ["bowl"]},
}


@pytest.fixture(autouse=True)
def _offline(monkeypatch):
    monkeypatch.setenv("PIGEY_EMBEDDINGS", "none")
    for name in ("PIGEY_OFFLINE_FALLBACK_URL", "PIGEY_OFFLINE_FALLBACK_MODEL", "PIGEY_OFFLINE_FALLBACK_KEY"):
        monkeypatch.delenv(name, raising=False)


def _view(step: int) -> TurnView:
    return TurnView(REFUSED, step, 40, (), None, None, {}, [], {})


def _answering(text: str) -> FakeOpenAI:
    return FakeOpenAI(lambda history, body: Reply(text))


def _refusal() -> ReasonerError:
    with pytest.raises(ReasonerError) as info:
        OfflineReasoner().begin(REFUSED, ())
    return info.value


def test_the_instruction_is_refused_without_a_fallback():
    assert "did not understand" in str(_refusal())


def test_a_refused_instruction_is_read_by_the_model_and_checked(monkeypatch):
    fake = _answering(json.dumps(GOAL))
    with fake.serve() as url:
        monkeypatch.setenv("PIGEY_OFFLINE_FALLBACK_URL", url + "/v1")
        monkeypatch.setenv("PIGEY_OFFLINE_FALLBACK_MODEL", "qwen-fake")
        reasoner = OfflineReasoner()
        reasoner.begin(REFUSED, ())
    assert isinstance(reasoner.goal, g.Place) and reasoner.goal.obj.kinds == {"doll"}
    assert reasoner.goal.relation is g.Placement.IN and reasoner.goal.dest.kinds == {"bowl"}
    (request,) = fake.bodies  # asked once
    assert request["model"] == "qwen-fake"
    assert request["response_format"]["type"] == "json_schema"
    assert request["response_format"]["json_schema"]["schema"] == g.JSON_SCHEMA
    assert REFUSED in request["messages"][-1]["content"] and "did not understand" in request["messages"][-1]["content"]
    # the reading is said in the first turn's thought (the trace), once
    first = reasoner.decide(_view(0))
    assert "fallback model 'qwen-fake'" in first.thought and '"kinds": ["doll"]' in first.thought
    again = reasoner.decide(_view(1))
    assert "fallback" not in again.thought


@pytest.mark.parametrize(
    "answer, says",
    [
        ("I think you want the doll in the bowl.", "answered no JSON"),
        (json.dumps({**GOAL, "obj": {"text": "the laptop", "kinds": ["laptop"]}}), "unknown kinds ['laptop']"),
        (json.dumps({**GOAL, "relation": "under"}), "'under' is not one of in, on"),
        (json.dumps({"step": "juggle"}), "'juggle' is not one of place"),
        (json.dumps({"step": "refuse", "reason": "no such verb"}), "refuses too: no such verb"),
    ],
)
def test_an_answer_that_fails_the_goal_checks_leaves_the_refusal(monkeypatch, answer, says):
    with _answering(answer).serve() as url:
        monkeypatch.setenv("PIGEY_OFFLINE_FALLBACK_URL", url + "/v1")
        message = str(_refusal())
    assert "did not understand" in message and says in message


def test_an_unreachable_server_leaves_the_refusal(monkeypatch):
    fake = FakeOpenAI(errors=[500, 500, 500])
    with fake.serve() as url:
        monkeypatch.setenv("PIGEY_OFFLINE_FALLBACK_URL", url + "/v1")
        message = str(_refusal())
    assert "did not understand" in message and "gave no reading" in message


def test_a_fenced_json_answer_is_read():
    with _answering("```json\n" + json.dumps(GOAL) + "\n```").serve() as url:
        reading = GoalFallback(url + "/v1").read(REFUSED, ReasonerError("refused"))
    assert reading.raw == GOAL and isinstance(reading.goal, g.Place)


def test_a_url_that_is_not_http_is_a_clear_error():
    with pytest.raises(ReasonerError, match="is not an http"):
        GoalFallback.from_env({"PIGEY_OFFLINE_FALLBACK_URL": "localhost:8080"})
    assert GoalFallback.from_env({}) is None
