"""Every bad argument the CLI can meet: one line on stderr, exit 2, fast, and no stack started.

In process, each case runs ``apps.cli.main`` with ``zenoh.open`` and ``subprocess.Popen`` replaced
by a trap that records the call and raises a ``BaseException`` (so no ``except Exception`` on the
way can hide it): a case passes only if the CLI refused before opening any zenoh session (router
or client) or spawning any service. Two cases run the real interpreter as well
(``tests/fakes/cli_without_stack.py``), to bound the whole command's wall time.
"""

from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path

import pytest
import zenoh

from apps.cli import main
from apps.eval.suite import select_tasks
from apps.run import find_task

FAKES = Path(__file__).parent / "fakes"
# The bound for an early error, in process. A refused command takes ~0.05-0.6 s here; a stack boot 14 s+.
MAIN_BOUND_S = 2.0


class StackStarted(BaseException):
    """Raised by the trap: a zenoh session was opened or a process spawned."""


@pytest.fixture
def cli(monkeypatch, capsys):
    """``cli(*argv) -> (exit code, stderr lines, seconds)`` with the stack trap armed."""
    spawned: list[str] = []

    def trap(what: str):
        def refuse(*args, **kwargs):
            spawned.append(what)
            raise StackStarted(what)

        return refuse

    monkeypatch.setattr(zenoh, "open", trap("zenoh.open"))
    monkeypatch.setattr(subprocess, "Popen", trap("subprocess.Popen"))
    for name in ("ANTHROPIC_API_KEY", "OPENAI_API_KEY", "PIGEY_OPENAI_BASE_URL", "OPENAI_BASE_URL", "PIGEY_REASONER"):
        monkeypatch.delenv(name, raising=False)
    # What a first command imports anyway (the CLI, the harness, the offline reasoner), so the bound times the checks.
    import apps.eval  # noqa: F401
    import services.orchestrator.reasoners.offline  # noqa: F401

    def run(*argv: str) -> tuple[int, list[str], float]:
        capsys.readouterr()
        started = time.monotonic()
        try:
            code = main(list(argv))
        except SystemExit as exit_:  # argparse's usage errors exit from parse_args
            code = exit_.code
        seconds = time.monotonic() - started
        err = capsys.readouterr().err
        assert not spawned, f"{argv}: a stack was started ({spawned})"
        return code, err.splitlines(), seconds

    return run


BAD = [
    (("run", "go", "--reasoner", "claude"), "unknown reasoner 'claude'. Did you mean 'anthropic'"),
    (("run", "go", "--reasoner", "anthropic"), "needs an API key: set ANTHROPIC_API_KEY"),
    (("run", "go", "--reasoner", "openai"), "needs OPENAI_API_KEY"),
    (("run", "go", "--reasoner", "offlin"), "Did you mean 'offline'"),
    (("run", "go", "--scene", "kitchn"), "unknown scene 'kitchn'; did you mean 'kitchen'?"),
    (("run", "go", "--scene", "missing.yaml"), "--scene: no such file 'missing.yaml'"),
    (("run", "--task", "PP33"), "unknown task 'PP33'; did you mean 'PP3'?"),
    (("run", "--task", "pp3", "--reasoner", "claude"), "unknown reasoner 'claude'"),
    (("run", "--task-file", "missing.yaml"), "--task-file: no such file 'missing.yaml'"),
    (("run", "go", "--seed", "-1"), "--seed must be 0 or more"),
    (("run", "go", "--max-steps", "0"), "--max-steps must be at least 1"),
    (("run",), "give an INSTRUCTION, --task ID or --task-file FILE"),
    (("run", "go", "--task", "PP3"), "not both"),
    (("eval", "--reasoner", "claude"), "unknown reasoner 'claude'"),
    (("eval", "--reasoner", "anthropic"), "needs an API key"),
    (("eval", "--tasks", "pp33"), "'pp33' is no task id, id prefix or category; did you mean 'PP3'?"),
    (("eval", "--conditions", "agentic,blind"), "--conditions: unknown ['blind']"),
    (("eval", "--trials", "0"), "--trials must be at least 1"),
    (("eval", "--task-file", "missing.yaml"), "--task-file: no such file"),
    (("scenes", "kitchn"), "unknown scene 'kitchn'; did you mean 'kitchen'?"),
    (("up", "--services", "tamp,perceptoin"), "unknown service 'perceptoin'. Did you mean 'perception'?"),
    (("health", "tampp"), "unknown service 'tampp'. Did you mean 'tamp'?"),
    (("bench", "rcp"), "'rcp' is not built yet"),
    (("run", "go", "--namespace", "a/b"), "namespace"),
    (("run", "go", "--condition", "blind"), "argument --condition: invalid choice: 'blind'"),
    (("run", "go", "--seed", "one"), "argument --seed: invalid int value: 'one'"),
]


@pytest.mark.parametrize(("argv", "message"), BAD, ids=[" ".join(a) for a, _ in BAD])
def test_a_bad_argument_prints_one_line_and_exits_2_before_any_stack_starts(cli, argv, message):
    code, lines, seconds = cli(*argv)
    assert code == 2
    assert len(lines) == 1, lines
    assert lines[0].startswith(f"pigey {argv[0]}: ") and message in lines[0], lines[0]
    assert seconds < MAIN_BOUND_S


def test_an_invalid_task_file_is_one_line_with_what_is_wrong(cli, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("id: X\ninstruction: go\nscene: {objects: [{id: a, kind: cupp, pose: {x: 0.5, y: 0}}]}\n")
    for argv in (("run", "--task-file", str(bad)), ("eval", "--task-file", str(bad))):
        code, lines, _ = cli(*argv)
        assert code == 2 and len(lines) == 1 and "cupp" in lines[0], lines


def test_task_ids_are_case_insensitive():
    assert find_task("pp3") == find_task("PP3") and find_task("pp3").stem == "PP3"
    assert find_task(" wk1 ").stem == "WK1"
    # pigey eval: an id in any case is that task (not every task of its prefix); a prefix is still a prefix
    assert [t.id for t in select_tasks("pp3,Er1")] == ["PP3", "ER1"]
    assert [t.id for t in select_tasks("pp")] == ["PP1", "PP2", "PP3", "PP4"]


@pytest.mark.parametrize(
    "argv",
    [("run", "put the cup in the bowl", "--scene", "kitchn"), ("eval", "--tasks", "PP", "--reasoner", "claude")],
)
def test_the_whole_command_refuses_within_seconds(argv, tmp_path):
    """The real interpreter, with the trap of ``cli_without_stack.py`` (exit 97 if a stack starts)."""
    started = time.monotonic()
    proc = subprocess.run(
        [sys.executable, str(FAKES / "cli_without_stack.py"), *argv],
        capture_output=True,
        text=True,
        timeout=60,
        cwd=tmp_path,
    )
    wall = time.monotonic() - started
    assert proc.returncode == 2, proc.stderr
    assert len(proc.stderr.splitlines()) == 1 and "did you mean" in proc.stderr.lower()
    main_s = float(proc.stdout.strip().rpartition("main_s=")[2])
    assert main_s < 3 * MAIN_BOUND_S  # cold imports included; typical 0.4-1.6 s
    assert wall < 15.0  # interpreter start-up included; a stack boot alone takes longer
