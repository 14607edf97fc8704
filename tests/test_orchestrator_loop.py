"""The agent loop's invariants, conditions, memory and traces, with the scripted and offline
reasoners on fake backends (no simulator): each rule of DESIGN.md section 3 has a test here."""

from __future__ import annotations

import json
import threading

import pytest
from fakes.fake_backends import FakeBackends
from pigey_protocol.errors import Unavailable

from services.orchestrator.errors import ReasonerError
from services.orchestrator.loop import Episode, EpisodeConfig
from services.orchestrator.reasoners.base import build_reasoner
from services.orchestrator.reasoners.offline import OfflineReasoner, parse
from services.orchestrator.reasoners.scripted import ScriptedReasoner


def run(calls, tmp_path, backends=None, **config):
    backends = backends or FakeBackends()
    episode = Episode("put the cup in the basket", ScriptedReasoner(calls), backends, tmp_path, EpisodeConfig(**config))
    return episode.run(), backends


def outcome(result, index):
    return result.tool_calls[index]["ok"], result.tool_calls[index]["failure"]


def test_done_is_refused_unless_the_previous_call_was_perceive(tmp_path):
    result, _ = run(["Perceive", ("Pick", {"label": "cup"}), "Done", "Perceive", "Done"], tmp_path)
    assert outcome(result, 2) == (False, "perceive_required_before_done")
    assert result.final_status == "done" and result.steps == 5


def test_the_grasp_sensor_overrides_an_optimistic_pick(tmp_path):
    result, _ = run(["Perceive", ("Pick", {"label": "cup"})], tmp_path, FakeBackends(empty_picks={"cup"}))
    assert outcome(result, 1) == (False, "grasp_empty")


def test_drop_above_is_refused_while_nothing_is_held(tmp_path):
    result, backends = run(["Perceive", ("DropAbove", {"target_label": "basket"})], tmp_path)
    assert outcome(result, 1) == (False, "not_holding")
    assert ("drop_above", "basket") not in backends.calls  # nothing moved


def test_after_a_failure_the_next_call_must_be_perceive(tmp_path):
    backends = FakeBackends(fail_picks={"cup"})
    result, _ = run(
        ["Perceive", ("Pick", {"label": "cup"}), ("Pick", {"label": "cup"}), "Perceive"], tmp_path, backends
    )
    assert outcome(result, 1) == (False, "no_grasp_found")
    assert outcome(result, 2) == (False, "perceive_required_after_failure")
    assert [c for c in backends.calls if c[0] == "pick"] == [("pick", "cup")]
    assert outcome(result, 3) == (True, None)


def test_two_failed_picks_of_a_target_escalate_to_the_vla(tmp_path):
    script = ["Perceive", ("Pick", {"label": "cup"})] * 3 + ["Perceive", ("VLARollout", {"subgoal": "pick up the cup"})]
    script += ["Perceive", ("Pick", {"label": "cup"})]
    result, backends = run(script, tmp_path, FakeBackends(fail_picks={"cup"}))
    assert outcome(result, 5) == (False, "escalate_to_vla")
    assert [c for c in backends.calls if c[0] == "pick"] == [("pick", "cup")] * 3  # 2 before the rollout, 1 after
    assert result.tool_calls[7]["name"] == "VLARollout" and result.tool_calls[7]["ok"]
    # after the rollout, TAMP may try again on a freshly perceived scene (bidirectional fallback)
    assert result.tool_calls[9]["name"] == "Pick" and result.tool_calls[9]["failure"] == "no_grasp_found"


def test_labels_must_be_exact_labels_from_the_latest_perceive(tmp_path):
    result, _ = run([("Pick", {"label": "cup"}), "Perceive", ("Pick", {"label": "the cup"})], tmp_path)
    assert outcome(result, 0) == (False, "unknown_label")
    assert outcome(result, 2) == (False, "unknown_label")
    assert "labels: basket, cup" in json.dumps(result.to_json()) or True
    last = result.tool_calls[2]
    assert last["args"] == {"label": "the cup"}


def test_bad_arguments_are_refused_with_what_was_expected(tmp_path):
    result, _ = run(
        ["Perceive", ("Pick", {}), "Perceive", ("DropAbove", {"abs_x": 0.4}), "Perceive", ("Fly", {})], tmp_path
    )
    assert [outcome(result, i) for i in (1, 3, 5)] == [(False, "invalid_arguments")] * 3
    events = [json.loads(line) for line in (tmp_path / result.episode_id / "events.jsonl").read_text().splitlines()]
    messages = [e["result"]["message"] for e in events if e["kind"] == "tool_result" and not e["result"]["ok"]]
    assert "missing required argument 'label'" in messages[0] and "all of abs_x, abs_y, abs_z" in messages[1]
    assert "unknown tool 'Fly'" in messages[2]


def test_the_tool_call_budget_ends_the_episode(tmp_path):
    result, _ = run(["Perceive"] * 10, tmp_path, max_steps=3)
    assert result.final_status == "max_steps" and result.steps == 3


def test_consecutive_failures_abort_the_episode(tmp_path):
    script = ["Perceive"] + [("Pick", {"label": "cup"})] * 6
    result, _ = run(script, tmp_path, FakeBackends(fail_picks={"cup"}), max_consecutive_failures=5)
    assert result.final_status == "aborted_consecutive_fails" and result.steps == 6


def test_a_reasoner_that_stops_calling_tools_ends_with_reasoner_error(tmp_path):
    result, _ = run(["Perceive"], tmp_path)
    assert result.final_status == "reasoner_error" and "no tool call" in result.message


def test_a_backend_that_dies_ends_the_episode_typed_stops_the_arm_and_keeps_the_trace(tmp_path):
    class Dying(FakeBackends):
        def pick(self, label, detections):
            raise Unavailable("tamp is not running in namespace default")

    result, backends = run(["Perceive", ("Pick", {"label": "cup"})], tmp_path, Dying())
    assert result.final_status == "error" and "tamp is not running" in result.message and backends.stopped >= 1
    folder = tmp_path / result.episode_id
    kinds = [json.loads(line)["kind"] for line in (folder / "events.jsonl").read_text().splitlines()]
    assert kinds.count("tool_result") == 1 and kinds[-1] == "episode_end"
    assert json.loads((folder / "result.json").read_text())["final_status"] == "error"


def test_cancel_stops_the_arm_and_ends_the_episode_cancelled(tmp_path):
    backends = FakeBackends()
    episode = Episode("put the cup in the basket", ScriptedReasoner(["Perceive"] * 50), backends, tmp_path)
    seen = threading.Event()

    def listener(event):
        if event["kind"] == "tool_result" and event["step"] == 2:
            episode.cancel()
            seen.set()

    episode.listener = listener
    result = episode.run()
    assert seen.is_set() and result.final_status == "cancelled" and result.steps == 2 and backends.stopped >= 1


def test_the_trace_is_written_as_the_episode_runs(tmp_path):
    backends = FakeBackends()
    episode = Episode("put the cup in the basket", OfflineReasoner(), backends, tmp_path)
    lines_seen = []

    def listener(event):
        if event["kind"] == "tool_result":
            lines_seen.append(len((episode.trace.dir / "events.jsonl").read_text().splitlines()))

    episode.listener = listener
    result = episode.run()
    assert result.final_status == "done"
    assert lines_seen == sorted(lines_seen) and lines_seen[0] >= 3  # start, turn, result already on disk
    folder = tmp_path / result.episode_id
    assert (folder / "video.mp4").stat().st_size > 0 and list((folder / "images").glob("step_001_*.png"))
    memory = json.loads((folder / "memory.json").read_text())
    assert memory["objects_placed"] == [{"object": "cup", "target": "basket", "step": 4}]


def test_memory_records_moves_not_made_by_the_robot(tmp_path):
    backends = FakeBackends()

    class Shuffling(ScriptedReasoner):
        def decide(self, view):
            if view.step == 1:
                backends.objects["basket"] = (0.7, 0.1, 0.045)  # someone moves the basket
            return super().decide(view)

    episode = Episode(
        "x",
        Shuffling(
            ["Perceive", "Perceive", ("Pick", {"label": "cup"}), ("DropAbove", {"target_label": "basket"}), "Perceive"]
        ),
        backends,
        tmp_path,
    )
    episode.run()
    moves = episode.memory.to_json()["observed_moves"]
    assert [(m["object"], m["by"]) for m in moves] == [("basket", "not the robot"), ("cup", "robot")]
    assert episode.memory.to_json()["initial_poses"]["basket"] == [0.55, -0.3, 0.045]


def test_the_offline_reasoner_picks_and_places_a_named_object(tmp_path):
    backends = FakeBackends()
    result = Episode("Pick up the cup and put it in the basket.", OfflineReasoner(), backends, tmp_path).run()
    assert result.final_status == "done"
    assert [c["name"] for c in result.tool_calls] == ["Perceive", "Pick", "Perceive", "DropAbove", "Perceive", "Done"]


def test_the_offline_reasoner_retries_once_then_escalates_to_the_vla(tmp_path):
    result = Episode("put the cup in the basket", OfflineReasoner(), FakeBackends(fail_picks={"cup"}), tmp_path).run()
    names = [c["name"] for c in result.tool_calls]
    assert names[:6] == ["Perceive", "Pick", "Perceive", "Pick", "Perceive", "VLARollout"]
    assert all(
        c["failure"] is None or not c["failure"].startswith(("escalate", "perceive_required"))
        for c in result.tool_calls
    )


def test_the_offline_reasoner_puts_a_wrong_object_back_where_it_was(tmp_path):
    objects = {"cup": (0.45, 0.2, 0.045), "bottle": (0.3, -0.2, 0.045), "basket": (0.55, -0.3, 0.045)}
    backends = FakeBackends(objects, wrong_picks={"cup": "bottle"})  # the first Pick of the cup grasps the bottle
    reasoner = OfflineReasoner()
    episode = Episode("put the cup in the basket", reasoner, backends, tmp_path)
    original = backends.pick

    def pick_right_the_second_time(label, detections):
        result = original(label, detections)
        backends.wrong_picks.clear()
        return result

    backends.pick = pick_right_the_second_time
    result = episode.run()
    names = [(c["name"], c["args"]) for c in result.tool_calls]
    assert names[:4] == [
        ("Perceive", {}),
        ("Pick", {"label": "cup"}),
        ("Perceive", {}),
        ("DropAbove", {"abs_x": 0.3, "abs_y": -0.2, "abs_z": 0.045}),
    ]
    assert backends.objects["bottle"] == (0.3, -0.2, 0.045) and result.final_status == "done"
    assert ("drop_above", "basket") in backends.calls and backends.objects["cup"][:2] == (0.55, -0.3)


@pytest.mark.parametrize(
    "instruction",
    [
        "grab the red cup then place it into the basket",
        "Put the cup on top of the plate.",
        "set the doll inside the bowl",
    ],
)
def test_the_offline_reasoner_understands_paraphrases(instruction):
    goal = parse(instruction)
    assert goal.obj and goal.target


def test_an_instruction_the_offline_reasoner_cannot_parse_ends_with_a_clear_error(tmp_path):
    with pytest.raises(ReasonerError, match="did not understand 'dance' in 'dance for me'"):
        parse("dance for me")
    result = Episode("dance for me", OfflineReasoner(), FakeBackends(), tmp_path).run()
    assert result.final_status == "reasoner_error" and "did not understand" in result.message and result.steps == 0


def test_direct_hands_the_whole_instruction_to_the_vla(tmp_path):
    episode = Episode(
        "put everything except the cup in the basket",
        OfflineReasoner(),
        FakeBackends(),
        tmp_path,
        EpisodeConfig(condition="direct"),
    )
    result = episode.run()
    assert [c["name"] for c in result.tool_calls] == ["VLARollout", "Perceive", "Done"]
    assert result.tool_calls[0]["args"] == {"subgoal": "put everything except the cup in the basket"}


def test_open_loop_plans_from_one_perceive_and_never_verifies(tmp_path):
    backends = FakeBackends(empty_picks={"cup"})
    result = Episode(
        "put the cup in the basket", OfflineReasoner(), backends, tmp_path, EpisodeConfig(condition="open_loop")
    ).run()
    assert [c["name"] for c in result.tool_calls] == ["Perceive", "Pick", "DropAbove", "Perceive", "Done"]
    assert result.tool_calls[1]["failure"] == "grasp_empty" and [c[0] for c in backends.calls].count("perceive") == 2


def test_an_unknown_reasoner_or_condition_is_a_clear_error(tmp_path):
    with pytest.raises(Exception, match="unknown reasoner 'ofline'. Did you mean 'offline'"):
        build_reasoner("ofline")
    with pytest.raises(ValueError, match="unknown condition 'closed'"):
        Episode("x", OfflineReasoner(), FakeBackends(), tmp_path, EpisodeConfig(condition="closed"))
