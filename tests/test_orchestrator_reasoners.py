"""Every reasoner passes one contract; the API reasoners drive whole episodes through the real SDKs.

The Anthropic and OpenAI reasoners talk to local fake servers (``tests/fakes/fake_anthropic_server.py``,
``tests/fakes/fake_openai_server.py``) through the real ``anthropic`` and ``openai`` SDKs: the
fakes answer each request with the tool call a policy picks from the conversation so far, so a
whole episode on :class:`FakeBackends` runs: Perceive, Pick cup, DropAbove basket, Perceive, Done.
"""

from __future__ import annotations

import contextlib
import json
import logging
import threading
import time
from collections.abc import Callable, Iterator
from typing import Any

import numpy as np
import pytest
from fakes.fake_anthropic_server import FakeAnthropic
from fakes.fake_backends import FakeBackends
from fakes.fake_chat_server import FakeChatServer, History, Reply, pick_and_place
from fakes.fake_openai_server import FakeOpenAI

from services.orchestrator.errors import ReasonerError
from services.orchestrator.loop import Episode, EpisodeConfig
from services.orchestrator.reasoners.api import RetryPolicy, call_with_retries
from services.orchestrator.reasoners.base import REASONERS, Reasoner, TurnView, build_reasoner
from services.orchestrator.reasoners.openai_reasoner import parse_arguments
from services.orchestrator.reasoners.prompt import ONE_TOOL_PER_TURN, REMINDER, encode_image, system_prompt
from services.orchestrator.tools import TOOLS, TOOLS_BY_NAME, ToolResult, validate

INSTRUCTION = "put the cup in the basket"
PLAN = ["Perceive", "Pick", "DropAbove", "Perceive", "Done"]
SECRET = "sk-test-SECRET-never-logged-7f3a9c"
FAST = {"backoff_s": 0.01, "max_backoff_s": 0.05, "retries": 2, "timeout_s": 60.0}  # generous: CI cores are busy
API_ENV = (
    "ANTHROPIC_API_KEY",
    "ANTHROPIC_AUTH_TOKEN",
    "ANTHROPIC_BASE_URL",
    "ANTHROPIC_PROFILE",
    "ANTHROPIC_CONFIG_DIR",
    "ANTHROPIC_CUSTOM_HEADERS",
    "PIGEY_ANTHROPIC_MODEL",
    "PIGEY_ANTHROPIC_PROMPT_CACHE",
    "OPENAI_API_KEY",
    "OPENAI_BASE_URL",
    "PIGEY_OPENAI_BASE_URL",
    "PIGEY_OPENAI_MODEL",
    "PIGEY_OPENAI_IMAGES",
    "PIGEY_OPENAI_TOOLS",
    "PIGEY_REASONER_RETRIES",
    "PIGEY_REASONER_BACKOFF_S",
    "PIGEY_REASONER_TIMEOUT_S",
)


@pytest.fixture(autouse=True)
def clean_env(monkeypatch, tmp_path):
    for name in API_ENV:
        monkeypatch.delenv(name, raising=False)
    monkeypatch.setenv("ANTHROPIC_CONFIG_DIR", str(tmp_path / "no-anthropic-config"))


@contextlib.contextmanager
def anthropic_reasoner(monkeypatch, fake: FakeChatServer | None = None, **options) -> Iterator[tuple[Reasoner, Any]]:
    """The anthropic reasoner as ``build_reasoner`` makes it, pointed at a fake through the SDK's own env."""
    fake = fake or FakeAnthropic()
    with fake.serve() as url:
        monkeypatch.setenv("ANTHROPIC_API_KEY", SECRET)
        monkeypatch.setenv("ANTHROPIC_BASE_URL", url)
        yield build_reasoner("anthropic", **{**FAST, **options}), fake


@contextlib.contextmanager
def openai_reasoner(monkeypatch, fake: FakeChatServer | None = None, **options) -> Iterator[tuple[Reasoner, Any]]:
    fake = fake or FakeOpenAI()
    with fake.serve() as url:
        monkeypatch.setenv("PIGEY_OPENAI_BASE_URL", url + "/v1")
        monkeypatch.setenv("PIGEY_OPENAI_MODEL", "qwen-vl-fake")
        monkeypatch.setenv("OPENAI_API_KEY", SECRET)
        yield build_reasoner("openai", **{**FAST, **options}), fake


@contextlib.contextmanager
def local_reasoner(name: str, **options) -> Iterator[tuple[Reasoner, None]]:
    yield build_reasoner(name, **options), None


FACTORIES: dict[str, Callable[..., Any]] = {
    "offline": lambda mp: local_reasoner("offline"),
    "scripted": lambda mp: local_reasoner(
        "scripted",
        calls=["Perceive", ("Pick", {"label": "cup"}), ("DropAbove", {"target_label": "basket"}), "Perceive", "Done"],
    ),
    "anthropic": anthropic_reasoner,
    "openai": openai_reasoner,
}
API_FACTORIES = {"anthropic": anthropic_reasoner, "openai": openai_reasoner}


def run_episode(reasoner: Reasoner, tmp_path, backends: FakeBackends | None = None, **config):
    return Episode(INSTRUCTION, reasoner, backends or FakeBackends(), str(tmp_path), EpisodeConfig(**config)).run()


def first_view() -> TurnView:
    return TurnView(INSTRUCTION, 0, 40, TOOLS, None, None, {"latest_labels": []}, [], {})


# -- (a) the contract, over every registered reasoner ------------------------------------------------


@pytest.mark.parametrize("name", sorted(REASONERS))
def test_reasoner_contract_first_call_is_a_known_tool_and_an_episode_ends_done(name, monkeypatch, tmp_path):
    assert name in FACTORIES, f"reasoner {name!r} is registered but has no contract-test factory here"
    with FACTORIES[name](monkeypatch) as (reasoner, _):
        assert isinstance(reasoner, Reasoner)
        reasoner.begin(INSTRUCTION, TOOLS)
        decision = reasoner.decide(first_view())
        assert decision.call is not None, decision.thought
        assert decision.call.name in TOOLS_BY_NAME
        validate(decision.call)
        assert isinstance(decision.thought, str)
        reasoner.close()

        result = run_episode(reasoner, tmp_path)
    assert result.final_status == "done", result.message
    assert result.tool_calls[-2:] == [
        {"name": "Perceive", "args": {}, "ok": True, "failure": None},
        {"name": "Done", "args": {}, "ok": True, "failure": None},
    ]
    assert result.reasoner == name


# -- (b) the API reasoners over their fake servers ------------------------------------------------------


def _image_positions(fake: FakeChatServer, body: dict[str, Any]) -> list[int]:
    """Indices of the messages that carry image blocks."""
    out = []
    for i, message in enumerate(body["messages"]):
        content = message.get("content")
        if not isinstance(content, list):
            continue
        blocks = list(content)
        for block in content:
            if block.get("type") == "tool_result" and isinstance(block.get("content"), list):
                blocks += block["content"]
        if any(b.get("type") in ("image", "image_url") for b in blocks):
            out.append(i)
    return out


def test_anthropic_episode_sends_tools_system_prompt_newest_images_and_a_result_per_tool_use(monkeypatch, tmp_path):
    with anthropic_reasoner(monkeypatch, model="claude-test-model") as (reasoner, fake):
        result = run_episode(reasoner, tmp_path)
    assert result.final_status == "done", result.message
    assert len(fake.requests) == len(PLAN)
    for request in fake.requests:
        assert request["path"] == "/v1/messages"
        headers = request["headers"]
        assert SECRET in headers.get("x-api-key", "") + headers.get("authorization", "")  # the key goes to the API
        body = request["body"]
        assert body["model"] == "claude-test-model"
        assert [t["name"] for t in body["tools"]] == [t.name for t in TOOLS]
        assert body["tools"][1]["input_schema"] == TOOLS_BY_NAME["Pick"].input_schema
        assert body["system"] == [
            {"type": "text", "text": system_prompt(TOOLS), "cache_control": {"type": "ephemeral"}}
        ]
        assert INSTRUCTION in body["messages"][0]["content"][0]["text"]
        messages = body["messages"]
        assert [m["role"] for m in messages] == ["user", "assistant"] * (len(messages) // 2) + ["user"]
        # every tool_use is answered by a tool_result in the next message
        for i, message in enumerate(messages):
            if message["role"] != "assistant":
                continue
            uses = [b["id"] for b in message["content"] if b["type"] == "tool_use"]
            answered = [b["tool_use_id"] for b in messages[i + 1]["content"] if b["type"] == "tool_result"]
            assert uses == answered
        # images: only in the newest message; exactly one copy of the full memory
        positions = _image_positions(fake, body)
        assert positions in ([], [len(messages) - 1])
        texts = str(messages)
        assert texts.count("Episode memory:") == 1
    # the request after Perceive carries both cameras; after Pick only the wrist image it returned
    newest = [b for b in fake.bodies[1]["messages"][-1]["content"][0]["content"] if b["type"] == "image"]
    assert len(newest) == 2 and newest[0]["source"]["media_type"] == "image/png"
    after_pick = [b for b in fake.bodies[2]["messages"][-1]["content"][0]["content"] if b["type"] == "image"]
    assert len(after_pick) == 1
    assert "omitted" in str(fake.bodies[2]["messages"][2])  # the Perceive images were pruned
    assert reasoner.requests == len(PLAN) and reasoner.usage["input_tokens"] == 100 * len(PLAN)


def test_anthropic_prompt_cache_can_be_turned_off(monkeypatch, tmp_path):
    monkeypatch.setenv("PIGEY_ANTHROPIC_PROMPT_CACHE", "0")
    with anthropic_reasoner(monkeypatch) as (reasoner, fake):
        assert run_episode(reasoner, tmp_path).final_status == "done"
    assert all(body["system"] == system_prompt(TOOLS) for body in fake.bodies)


def test_openai_episode_sends_tools_system_prompt_newest_images_and_a_result_per_tool_call(monkeypatch, tmp_path):
    with openai_reasoner(monkeypatch) as (reasoner, fake):
        result = run_episode(reasoner, tmp_path)
    assert result.final_status == "done", result.message
    assert len(fake.requests) == len(PLAN)
    for request in fake.requests:
        assert request["path"] == "/v1/chat/completions"
        assert request["headers"]["authorization"] == f"Bearer {SECRET}"
        body = request["body"]
        assert body["model"] == "qwen-vl-fake"
        assert [t["function"]["name"] for t in body["tools"]] == [t.name for t in TOOLS]
        assert body["tools"][1]["function"]["parameters"] == TOOLS_BY_NAME["Pick"].input_schema
        messages = body["messages"]
        assert messages[0] == {"role": "system", "content": system_prompt(TOOLS)}
        assert INSTRUCTION in messages[1]["content"]  # the first turn has no images: plain text
        for i, message in enumerate(messages):
            for tc in message.get("tool_calls") or []:
                assert isinstance(tc["function"]["arguments"], str)
                followers = [m for m in messages[i + 1 :] if m["role"] == "tool"]
                assert tc["id"] in [m["tool_call_id"] for m in followers[: len(message["tool_calls"])]]
        positions = _image_positions(fake, body)
        assert positions in ([], [len(messages) - 1])
        assert str(messages).count("Episode memory:") == 1
    after_perceive = fake.bodies[1]["messages"][-1]["content"]
    urls = [p["image_url"]["url"] for p in after_perceive if p["type"] == "image_url"]
    assert len(urls) == 2 and all(u.startswith("data:image/png;base64,") for u in urls)


def test_openai_images_can_be_turned_off_for_text_only_models(monkeypatch, tmp_path):
    monkeypatch.setenv("PIGEY_OPENAI_IMAGES", "0")
    with openai_reasoner(monkeypatch) as (reasoner, fake):
        result = run_episode(reasoner, tmp_path)
    assert result.final_status == "done", result.message
    assert all(_image_positions(fake, body) == [] for body in fake.bodies)
    assert "Images that follow" not in str(fake.bodies[-1])


@pytest.mark.parametrize("api", sorted(API_FACTORIES))
def test_only_the_first_of_several_tool_calls_runs_and_the_rest_get_an_error_result(api, monkeypatch, tmp_path):
    def policy(history: History, body: dict[str, Any]) -> Reply:
        if not history:
            return Reply("look, then grab", [("Perceive", {}), ("Pick", {"label": "cup"})])
        return pick_and_place()(history[:1] + history[2:], body)  # the Pick of the first reply never ran

    fake = FakeAnthropic(policy) if api == "anthropic" else FakeOpenAI(policy)
    with API_FACTORIES[api](monkeypatch, fake) as (reasoner, _):
        result = run_episode(reasoner, tmp_path)
    assert result.final_status == "done", result.message
    assert [c["name"] for c in result.tool_calls] == PLAN
    second = str(fake.bodies[1]["messages"])
    assert ONE_TOOL_PER_TURN in second


@pytest.mark.parametrize("api", sorted(API_FACTORIES))
def test_a_reply_without_a_tool_call_gets_one_reminder(api, monkeypatch, tmp_path):
    state = {"silent": 1}

    def policy(history: History, body: dict[str, Any]) -> Reply:
        if state["silent"]:
            state["silent"] -= 1
            return Reply("I think the cup is on the table.")
        return pick_and_place()(history, body)

    fake = FakeAnthropic(policy) if api == "anthropic" else FakeOpenAI(policy)
    with API_FACTORIES[api](monkeypatch, fake) as (reasoner, _):
        result = run_episode(reasoner, tmp_path)
    assert result.final_status == "done", result.message
    assert len(fake.requests) == len(PLAN) + 1
    assert REMINDER in str(fake.bodies[1]["messages"][-1])
    if api == "anthropic":
        assert fake.bodies[1]["tool_choice"] == {"type": "any"}


@pytest.mark.parametrize("api", sorted(API_FACTORIES))
def test_a_model_that_never_calls_a_tool_ends_reasoner_error(api, monkeypatch, tmp_path):
    fake = (FakeAnthropic if api == "anthropic" else FakeOpenAI)(lambda history, body: Reply("no."))
    with API_FACTORIES[api](monkeypatch, fake) as (reasoner, _):
        result = run_episode(reasoner, tmp_path)
    assert result.final_status == "reasoner_error"
    assert "no usable tool call" in result.message
    assert len(fake.requests) == 2 and result.steps == 0


def test_openai_malformed_arguments_are_sent_back_and_the_corrected_call_runs(monkeypatch, tmp_path):
    state = {"bad": 1}

    def policy(history: History, body: dict[str, Any]) -> Reply:
        if history and history[-1][0] == "Perceive" and len(history) == 1 and state["bad"]:
            state["bad"] -= 1
            return Reply("pick the cup", [("Pick", '{"label": "cup"')])
        good = [h for h in history if h != ("Pick", {})]
        return pick_and_place()(good, body)

    with openai_reasoner(monkeypatch, FakeOpenAI(policy)) as (reasoner, fake):
        result = run_episode(reasoner, tmp_path)
    assert result.final_status == "done", result.message
    assert [c["name"] for c in result.tool_calls] == PLAN
    tool_messages = [m for m in fake.bodies[2]["messages"] if m["role"] == "tool"]
    assert "not valid JSON" in tool_messages[-1]["content"]


def json_text_policy(history: History, body: dict[str, Any]) -> Reply:
    """The pick-and-place plan, each call written as JSON in the text (servers without a tool-call parser)."""
    turns = sum(1 for m in body["messages"] if m["role"] == "assistant")
    ((name, args),) = pick_and_place()([("earlier", {})] * turns, body).calls
    return Reply("Next: " + json.dumps({"name": name, "arguments": args}))


@pytest.mark.parametrize("native_tools", ["1", "0"])
def test_openai_accepts_a_tool_call_written_as_json_text(native_tools, monkeypatch, tmp_path):
    monkeypatch.setenv("PIGEY_OPENAI_TOOLS", native_tools)
    with openai_reasoner(monkeypatch, FakeOpenAI(json_text_policy)) as (reasoner, fake):
        result = run_episode(reasoner, tmp_path)
    assert result.final_status == "done", result.message
    assert [c["name"] for c in result.tool_calls] == PLAN
    assert "Result of Pick" in str(fake.bodies[2]["messages"][-1])  # results come back as user messages
    system = fake.bodies[0]["messages"][0]["content"]
    if native_tools == "0":  # no tools sent; the system prompt asks for JSON in the text
        assert all("tools" not in body for body in fake.bodies)
        assert "no native tool calling" in system
    else:
        assert all("tools" in body for body in fake.bodies) and "no native tool calling" not in system


def test_parse_arguments_accepts_objects_and_empty_and_names_what_is_wrong():
    assert parse_arguments('{"label": "cup"}') == ({"label": "cup"}, None)
    assert parse_arguments("") == ({}, None)
    assert parse_arguments(None) == ({}, None)
    assert "not valid JSON" in parse_arguments("{label: cup}")[1]
    assert "JSON object" in parse_arguments("[1, 2]")[1]


def test_open_loop_condition_plans_without_feedback(monkeypatch, tmp_path):
    with anthropic_reasoner(monkeypatch) as (reasoner, fake):
        result = run_episode(reasoner, tmp_path, condition="open_loop")
    assert result.final_status == "done", result.message
    assert "OPEN LOOP" in str(fake.bodies[-1]["messages"][-1])


def test_large_images_are_scaled_down_and_sent_as_png():
    image = encode_image("wrist", np.zeros((1440, 2560, 3), np.uint8))
    assert (image.width, image.height) == (1024, 576)
    assert image.data_url.startswith("data:image/png;base64,iVBOR")


# -- (c) retries --------------------------------------------------------------------------------------


@pytest.mark.parametrize("api", sorted(API_FACTORIES))
def test_a_rate_limit_is_retried_with_backoff(api, monkeypatch, tmp_path, caplog):
    fake = (FakeAnthropic if api == "anthropic" else FakeOpenAI)(errors=[429, 503])
    with caplog.at_level(logging.WARNING), API_FACTORIES[api](monkeypatch, fake) as (reasoner, _):
        result = run_episode(reasoner, tmp_path)
    assert result.final_status == "done", result.message
    assert fake.answered[:3] == [429, 503, 200]
    assert len(fake.requests) == len(PLAN) + 2
    assert "retry 1 of 2" in caplog.text and "HTTP 429" in caplog.text


@pytest.mark.parametrize("api", sorted(API_FACTORIES))
def test_a_persistent_server_error_ends_reasoner_error_quickly(api, monkeypatch, tmp_path):
    fake = (FakeAnthropic if api == "anthropic" else FakeOpenAI)(errors=[500] * 50)
    t0 = time.monotonic()
    with API_FACTORIES[api](monkeypatch, fake) as (reasoner, _):
        result = run_episode(reasoner, tmp_path)
    assert result.final_status == "reasoner_error"
    assert "failed 3 times in a row" in result.message and "HTTP 500" in result.message
    assert len(fake.requests) == 3
    assert time.monotonic() - t0 < 5


@pytest.mark.parametrize("api", sorted(API_FACTORIES))
def test_a_request_that_times_out_is_retried(api, monkeypatch, tmp_path):
    fake = (FakeAnthropic if api == "anthropic" else FakeOpenAI)(stalls=[1.2])
    with API_FACTORIES[api](monkeypatch, fake, timeout_s=0.5) as (reasoner, _):
        result = run_episode(reasoner, tmp_path)
    assert result.final_status == "done", result.message
    assert len(fake.requests) == len(PLAN) + 1


def test_cancel_stops_the_wait_between_retries(monkeypatch, tmp_path):
    with anthropic_reasoner(monkeypatch, FakeAnthropic(errors=[500] * 50), backoff_s=5.0, max_backoff_s=5.0) as (
        reasoner,
        fake,
    ):
        threading.Timer(0.3, reasoner.cancel).start()
        t0 = time.monotonic()
        result = run_episode(reasoner, tmp_path)
    assert result.final_status == "reasoner_error" and "cancelled" in result.message
    assert time.monotonic() - t0 < 3 and len(fake.requests) == 1


@pytest.mark.parametrize("api", sorted(API_FACTORIES))
def test_a_rejected_key_is_not_retried_and_says_which_variable_to_check(api, monkeypatch, tmp_path):
    fake = (FakeAnthropic if api == "anthropic" else FakeOpenAI)(errors=[401] * 5)
    with API_FACTORIES[api](monkeypatch, fake) as (reasoner, _):
        result = run_episode(reasoner, tmp_path)
    assert result.final_status == "reasoner_error"
    assert len(fake.requests) == 1
    assert ("ANTHROPIC_API_KEY" if api == "anthropic" else "OPENAI_API_KEY") in result.message


def test_retry_policy_backoff_doubles_up_to_the_cap_and_honours_retry_after():
    policy = RetryPolicy(retries=5, backoff_s=1.0, max_backoff_s=4.0)
    waits = [policy.delay_s(n) for n in range(1, 5)]
    assert [round(w) for w in waits] == [1, 2, 4, 4]
    assert policy.delay_s(1, retry_after_s=3.0) >= 3.0
    assert RetryPolicy.from_env({"PIGEY_REASONER_RETRIES": "1", "PIGEY_REASONER_BACKOFF_S": "0.5"}).retries == 1
    with pytest.raises(ReasonerError, match="PIGEY_REASONER_RETRIES"):
        RetryPolicy.from_env({"PIGEY_REASONER_RETRIES": "many"})


def test_retries_stop_at_the_first_non_transient_error():
    class StatusError(Exception):
        def __init__(self, status: int) -> None:
            self.status_code = status

    statuses = iter([429, 400])
    slept: list[float] = []

    def fn():
        raise StatusError(next(statuses))

    with pytest.raises(ReasonerError, match="refused the request"):
        call_with_retries(
            fn,
            RetryPolicy(backoff_s=0.5),
            provider="X",
            api_errors=(StatusError,),
            connection_errors=(),
            sleep=slept.append,
        )
    assert len(slept) == 1 and slept[0] >= 0.5


# -- (d) configuration ---------------------------------------------------------------------------------


def test_anthropic_without_a_key_says_to_set_anthropic_api_key():
    with pytest.raises(ReasonerError, match="ANTHROPIC_API_KEY"):
        build_reasoner("anthropic")


def test_openai_without_a_key_or_a_server_says_what_to_set(monkeypatch):
    with pytest.raises(ReasonerError, match="OPENAI_API_KEY.*PIGEY_OPENAI_BASE_URL"):
        build_reasoner("openai")
    monkeypatch.setenv("PIGEY_OPENAI_BASE_URL", "http://127.0.0.1:11434/v1")
    with pytest.raises(ReasonerError, match="PIGEY_OPENAI_MODEL"):
        build_reasoner("openai")
    monkeypatch.setenv("PIGEY_OPENAI_MODEL", "llava")
    reasoner = build_reasoner("openai")  # a local server needs no key
    assert reasoner.model == "llava" and reasoner.images


def test_anthropic_model_comes_from_the_environment(monkeypatch):
    monkeypatch.setenv("ANTHROPIC_API_KEY", SECRET)
    assert build_reasoner("anthropic").model == "claude-sonnet-4-5"
    monkeypatch.setenv("PIGEY_ANTHROPIC_MODEL", "claude-opus-4-1")
    assert build_reasoner("anthropic").model == "claude-opus-4-1"


# -- (e) the key never reaches traces or logs -----------------------------------------------------------


@pytest.mark.parametrize("api", sorted(API_FACTORIES))
def test_the_api_key_never_appears_in_the_trace_or_the_logs(api, monkeypatch, tmp_path, caplog):
    fake = (FakeAnthropic if api == "anthropic" else FakeOpenAI)(errors=[429])
    with caplog.at_level(logging.DEBUG), API_FACTORIES[api](monkeypatch, fake) as (reasoner, _):
        done = run_episode(reasoner, tmp_path / "ok")
        fake.errors = [401]
        refused = run_episode(reasoner, tmp_path / "refused")
    assert done.final_status == "done" and refused.final_status == "reasoner_error"
    assert SECRET not in caplog.text and SECRET not in repr(reasoner.__dict__)
    files = [p for p in tmp_path.rglob("*") if p.is_file()]
    assert any(p.name == "events.jsonl" for p in files)
    for path in files:
        assert SECRET.encode() not in path.read_bytes(), path


def test_tool_result_without_images_adds_no_image_blocks(monkeypatch):
    with anthropic_reasoner(monkeypatch) as (reasoner, fake):
        reasoner.begin(INSTRUCTION, TOOLS)
        first = reasoner.decide(first_view())
        view = TurnView(
            INSTRUCTION, 1, 40, TOOLS, first.call, ToolResult(ok=False, rule_violated="x", message="no"), {}, [], {}
        )
        reasoner.decide(view)
    assert _image_positions(fake, fake.bodies[-1]) == []
    assert "No new images this turn." in str(fake.bodies[-1]["messages"][-1])
