"""``pigey eval --ray``: the workers' stacks as Ray actors on a local Ray cluster (2 CPUs, no
dashboard) give the same per-episode outcomes as ``--workers 2`` (child processes behind one
router), skip what ``runs.jsonl`` already has, and write the same files; without Ray, or with a
resource request the cluster cannot meet, the command stops with one line before any stack starts.

The full comparison (``pigey eval --ray auto --tasks PP --trials 2`` against ``--workers 2``,
every condition, through the CLI) and one LIBERO-PRO episode on an actor against a local worker
are marked slow."""

from __future__ import annotations

import dataclasses
import json
import logging
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

from apps.cli import main
from apps.eval import EvalOptions, run_eval
from apps.eval.executors import EXECUTORS, LocalExecutor, RayExecutor
from apps.eval.libero import DEFAULT_PYTHON, LiberoOptions, run_libero_eval
from pigey.runtime.config import load_config
from pigey.settings import forwarded_env

REPO = Path(__file__).resolve().parents[1]
OUTCOME = ("success", "final_status", "predicate_holds", "failure_mode", "perturbations_fired")


def _records(out: Path) -> list[dict]:
    return [json.loads(line) for line in (out / "runs.jsonl").read_text().splitlines() if line.strip()]


def _outcomes(records: list[dict]) -> dict[tuple, dict]:
    return {
        (r["task"], r["condition"], r["trial"]): {
            **{k: r[k] for k in OUTCOME},
            "tools": [c["name"] for c in r["tool_calls"]],
        }
        for r in records
    }


@pytest.fixture(scope="module")
def ray_cluster():
    ray = pytest.importorskip("ray", reason="pigey eval --ray needs ray (requirements-torch.lock)")
    ray.init(address="local", num_cpus=2, include_dashboard=False, logging_level=logging.WARNING)
    try:
        yield ray
    finally:
        ray.shutdown()


def test_the_registry_names_both_executors():
    assert EXECUTORS == {"local": LocalExecutor, "ray": RayExecutor}
    assert isinstance(EvalOptions().executor, LocalExecutor)


def test_ray_without_ray_installed_is_one_line_and_exit_2(monkeypatch, capsys, tmp_path):
    monkeypatch.setitem(sys.modules, "ray", None)  # `import ray` raises ImportError
    out = tmp_path / "eval"
    started = time.monotonic()
    rc = main(["eval", "--ray", "auto", "--tasks", "PP3", "--out", str(out), "--no-progress"])
    err = capsys.readouterr().err.strip()
    assert rc == 2
    assert err.count("\n") == 0 and err.startswith("pigey eval: --ray needs Ray"), err
    assert "ray==2.60.0" in err
    assert not out.exists()  # refused before any stack or output
    assert time.monotonic() - started < 30.0  # generous: no stack started (a stack takes longer)


@pytest.mark.parametrize(
    "argv, message",
    [
        (["--ray-gpus-per-worker", "1"], "--ray-gpus-per-worker needs --ray ADDRESS"),
        (["--ray", "auto", "--ray-router-listen", "tcp/0.0.0.0:7447"], "--ray-router-listen needs --ray-router shared"),
        (["--ray", "auto", "--ray-gpus-per-worker", "-1"], "must be 0 or more"),
        (["--ray", "auto", "--ray-router", "shared", "--ray-router-listen", "0.0.0.0:7447"], "takes tcp/HOST:PORT"),
        (["--ray", "ray://head:10001"], "Ray Client needs ray[client]"),
        (["--ray", "127.0.0.1:1"], "no Ray head answers at 127.0.0.1:1"),
    ],
)
def test_bad_ray_flags_are_one_line_and_exit_2(argv, message, capsys, tmp_path):
    rc = main(["eval", "--tasks", "PP3", "--out", str(tmp_path / "eval"), "--no-progress", *argv])
    err = capsys.readouterr().err.strip()
    assert rc == 2 and err.count("\n") == 0 and message in err, err
    assert not (tmp_path / "eval").exists()


def test_the_driver_forwards_its_settings_but_no_secret_and_no_connection_setting():
    env = {
        "PIGEY_VLA_BACKEND": "torch",
        "PIGEY_ROBOT_LEASE_TTL_S": "5",
        "PIGEY_RUN_CHILD_LOG": "info",
        "ANTHROPIC_API_KEY": "sk-secret",
        "PIGEY_OPENPI_API_KEY": "k",
        "PIGEY_NAMESPACE": "driver-ns",
        "PIGEY_ZENOH_CONNECT": "tcp/127.0.0.1:7447",
        "HOME": "/root",
    }
    assert forwarded_env(env) == {
        "PIGEY_VLA_BACKEND": "torch",
        "PIGEY_ROBOT_LEASE_TTL_S": "5",
        "PIGEY_RUN_CHILD_LOG": "info",
    }


def test_a_gpu_request_the_cluster_cannot_meet_is_refused_before_any_actor(ray_cluster, tmp_path):
    options = EvalOptions(
        tasks="PP3",
        conditions=["agentic"],
        trials=2,
        workers=2,
        out=tmp_path / "eval",
        progress=False,
        executor=RayExecutor(address="local", gpus_per_worker=1),
    )
    with pytest.raises(Exception, match=r"2 Ray workers x --ray-gpus-per-worker 1 need 2 GPU, the cluster has 0"):
        run_eval(load_config(None), options)
    assert not (tmp_path / "eval" / "runs.jsonl").exists()


@pytest.mark.slow  # ~50 s of one worker in a clean-clone `make test` (2026-12-21): make test-slow runs it
@pytest.mark.timeout(600)  # one local and one Ray stack round: ~45 s here; was 91 s for two local rounds at load 11
def test_ray_actors_give_the_local_workers_outcomes_and_skip_finished_episodes(
    ray_cluster, tmp_path, caplog, monkeypatch
):
    # A motion lease that cannot lapse between two renewals on a loaded machine (the default 0.5 s can,
    # and a lapse cancels a motion; at load 11 one local trial ended a false success where the Ray one
    # succeeded, cause not confirmed): the driver's setting reaches every stack, local children through
    # their environment and Ray actors through the forwarded settings.
    monkeypatch.setenv("PIGEY_ROBOT_LEASE_TTL_S", "5")
    config = dataclasses.replace(load_config(None), log_level="warning")
    # two trials on two workers: one round each (resuming a partly finished runs.jsonl is the executor-
    # independent part of run_eval, tested on local workers by test_eval.py; here: a finished one runs nothing)
    common = dict(tasks="PP3", conditions=["agentic"], trials=2, workers=2, progress=False)

    local_out = tmp_path / "local"
    local = run_eval(config, EvalOptions(**common, out=local_out))
    assert local["complete"] and local["ran"] == 2
    local_records = _records(local_out)

    # The Ray run: two actors that share one zenoh router opened by this process.
    ray_out = tmp_path / "ray"
    caplog.set_level(logging.INFO, logger="apps.eval.executors")
    executor = RayExecutor(address="local", router="shared")
    remote = run_eval(config, EvalOptions(**common, out=ray_out, executor=executor))
    assert remote["complete"] and remote["ran"] == 2

    started = [r.getMessage() for r in caplog.records if r.getMessage().startswith("ray worker ")]
    assert len(started) == 2 and len({line.split()[-1] for line in started}) == 2, started  # two namespaces
    assert any("shared zenoh router listening on tcp/0.0.0.0:" in r.getMessage() for r in caplog.records)

    ray_records = _records(ray_out)
    assert sorted(r["trial"] for r in ray_records) == [0, 1]
    assert _outcomes(ray_records) == _outcomes(local_records), [r.get("message") for r in local_records + ray_records]
    assert [sorted(r) for r in ray_records] == [sorted(r) for r in local_records]  # the same record fields
    for r in ray_records:
        assert Path(r["trace_dir"]).is_relative_to(ray_out) and Path(r["trace_dir"], "events.jsonl").is_file()

    # The same results files, the same scores (wall time aside).
    for name in ("results.json", "results.md"):
        assert (ray_out / name).is_file()
    clock = ("wall_s", "generated_at")
    on_disk = json.loads((ray_out / "results.json").read_text())
    expected = json.loads((local_out / "results.json").read_text())
    assert {k: v for k, v in on_disk.items() if k not in clock} == {k: v for k, v in expected.items() if k not in clock}

    caplog.clear()
    again = run_eval(config, EvalOptions(**common, out=ray_out, executor=executor))
    assert again["ran"] == 0 and again["complete"]  # everything done: no actor starts
    assert not [r for r in caplog.records if r.getMessage().startswith("ray worker ")]
    assert _records(ray_out) == ray_records  # kept, not rerun


@pytest.mark.slow
@pytest.mark.timeout(1800)
def test_cli_ray_auto_on_the_pick_and_place_tasks_matches_two_local_workers(tmp_path):
    env = {k: v for k, v in os.environ.items() if k != "RAY_ADDRESS"}  # auto: a new local cluster here
    env["PIGEY_ROBOT_LEASE_TTL_S"] = "5"  # no lease lapse under load (see the test above)
    outs = {}
    for name, flags in (("local", ["--workers", "2"]), ("ray", ["--ray", "auto", "--workers", "2"])):
        outs[name] = tmp_path / name
        cmd = [sys.executable, "-m", "pigey", "eval", "--tasks", "PP", "--trials", "2", "--no-progress", "--json"]
        done = subprocess.run(
            [*cmd, "--out", str(outs[name]), *flags], env=env, cwd=REPO, capture_output=True, text=True, timeout=1500
        )
        assert done.returncode == 0, done.stderr[-3000:]
    local, ray = (_records(outs[n]) for n in ("local", "ray"))
    assert len(local) == len(ray) == 4 * 3 * 2
    assert _outcomes(ray) == _outcomes(local)
    per_task = [json.loads((outs[n] / "results.json").read_text())["conditions"] for n in ("local", "ray")]
    assert per_task[0] == per_task[1]


@pytest.mark.slow
@pytest.mark.timeout(1800)
def test_libero_pro_on_a_ray_actor_matches_the_local_worker(ray_cluster, tmp_path, monkeypatch):
    if not DEFAULT_PYTHON.exists():
        pytest.skip("needs .venv-libero (scripts/setup.sh --libero)")
    monkeypatch.setenv("PIGEY_OFFLINE_KNOWLEDGE", "tabletop")  # run_libero_eval sets it; restored afterwards
    monkeypatch.setenv("PIGEY_ROBOT_LEASE_TTL_S", "5")
    config = dataclasses.replace(load_config(None), log_level="warning")
    common = dict(suites=["object_swap"], tasks=[0], conditions=["direct"], trials=1, workers=1, progress=False)
    local = run_libero_eval(config, LiberoOptions(**common, out=tmp_path / "local"))
    remote = run_libero_eval(
        config, LiberoOptions(**common, out=tmp_path / "ray", executor=RayExecutor(address="local"))
    )
    assert local["complete"] and remote["complete"]
    keys = ("task", "condition", "trial", "final_status", "libero_success", "success")
    (a,), (b,) = _records(tmp_path / "local"), _records(tmp_path / "ray")
    assert {k: a[k] for k in keys} == {k: b[k] for k in keys}
    assert [c["name"] for c in a["tool_calls"]] == [c["name"] for c in b["tool_calls"]]
