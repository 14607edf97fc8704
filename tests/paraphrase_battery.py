"""What every blind paraphrase battery checks about itself: that it is as large as it says, and that
none of its instructions repeats, or nearly repeats, a probe, a held-out task or an instruction of an
earlier battery (otherwise a "first run" would measure wordings the parser was already fixed on).

Near means, after normalising case and punctuation, at most one word changed, added or dropped, or
92 % of the characters alike; the cheap bounds come first, so comparing every pair takes seconds.
"""

from __future__ import annotations

import difflib
import pathlib
import re
from collections.abc import Iterable, Sequence
from typing import Any

import yaml

ROOT = pathlib.Path(__file__).resolve().parents[1]


def norm(text: str) -> str:
    return " ".join(re.findall(r"[a-z0-9']+", text.lower()))


def words_apart(a: list[str], b: list[str]) -> int:
    """The word-level edit distance between two instructions."""
    row = list(range(len(b) + 1))
    for i, x in enumerate(a, 1):
        prev, row[0] = row[0], i
        for j, y in enumerate(b, 1):
            prev, row[j] = row[j], min(row[j] + 1, row[j - 1] + 1, prev + (x != y))
    return row[-1]


def near(t: str, s: str) -> bool:
    """``t`` and ``s`` (normalised) differ by at most one word, or are 92 % alike by characters."""
    tw, sw = t.split(), s.split()
    if abs(len(tw) - len(sw)) <= 1 and words_apart(tw, sw) <= 1:
        return True
    m = difflib.SequenceMatcher(None, t, s, autojunk=False)
    return m.real_quick_ratio() >= 0.92 and m.quick_ratio() >= 0.92 and m.ratio() >= 0.92


def instructions(cases: Sequence[Any], rejected: Sequence[tuple]) -> list[str]:
    """The instruction texts of a battery: its ``pytest.param`` cases and its refusals."""
    return [c.values[0] for c in cases] + [r[0] for r in rejected]


def task_instructions() -> set[str]:
    """The 30 probes' instructions and the held-out task files'."""
    files = [*ROOT.glob("tasks/*/*.yaml"), *ROOT.glob("tests/heldout_tasks/*.yaml")]
    return {str(yaml.safe_load(p.read_text()).get("instruction", "")) for p in files}


def assert_battery_size(
    cases: Sequence[Any], rejected: Sequence[tuple], *, cases_at_least: int, rejected_at_least: int
):
    ours = instructions(cases, rejected)
    assert len(cases) >= cases_at_least and len(rejected) >= rejected_at_least
    assert len({norm(t) for t in ours}) == len(ours)  # no duplicates


def assert_nothing_repeated(
    cases: Sequence[Any], rejected: Sequence[tuple], earlier: Iterable[tuple[Sequence[Any], Sequence[tuple]]]
) -> None:
    seen = {norm(t) for t in task_instructions() if t}
    for earlier_cases, earlier_rejected in earlier:
        seen |= {norm(t) for t in instructions(earlier_cases, earlier_rejected)}
    close = [(t, s) for t in map(norm, instructions(cases, rejected)) for s in seen if near(t, s)]
    assert not close, close
