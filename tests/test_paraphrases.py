"""The paraphrase batteries of the offline reasoner's instruction parser, as data.

Each ``tests/paraphrases/battery_N.yaml`` holds instructions a user might type to the tabletop robot,
each with the goal a careful reader finds in it in the goal notation (``tests/paraphrases/NOTATION.md``,
parsed and compared by ``tests/paraphrases/notation.py``), and instructions the robot must refuse with
a word the refusal must name. A case is compared with the parse result by meaning (a selector by the
kinds it can select, a conditional up to its complementary test with swapped branches, ...). A case or
refusal with a ``bug`` is one the parser gets wrong: ``xfail(strict=True)`` with that reason, so a fix
shows up as an XPASS. Every battery must be as large as it says and repeat, or nearly repeat, no probe,
held-out task or instruction of an earlier battery. The first-run figures of each battery (how the
parser did before it was fixed against it) are in ``tests/paraphrases/RESULTS.md``. Parse-only and fast:
no model loads (``PIGEY_EMBEDDINGS=none``).
"""

from __future__ import annotations

import json
import re

import pytest
from paraphrases import notation
from paraphrases.notation import NotationError

from services.orchestrator.errors import ReasonerError
from services.orchestrator.reasoners import goal as g
from services.orchestrator.reasoners.instruction import parse
from services.orchestrator.reasoners.knowledge import load

BATTERIES = notation.batteries()
# a case's bug makes its test xfail only for a failed expectation, never for a goal not in the notation
_EXPECTED_FAILURE = (AssertionError, pytest.fail.Exception)


@pytest.fixture(autouse=True, scope="module")
def _no_embeddings():
    # once for the module's ~5,800 cases (a function-scoped monkeypatch cost a setup and teardown each)
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("PIGEY_EMBEDDINGS", "none")
        yield


def _params(rows: str) -> list:
    out = []
    for battery in BATTERIES:
        for row in getattr(battery, rows):
            marks = [pytest.mark.xfail(strict=True, reason=row.bug, raises=_EXPECTED_FAILURE)] if row.bug else []
            out.append(pytest.param(battery, row, id=f"{battery.name}: {row.text}", marks=marks))
    return out


class GoalLostInJson(Exception):
    """A parsed goal that ``goal.to_json`` and ``goal.from_json`` do not give back: not an expected failure
    of a case's known bug, so it fails the case even where the case is marked xfail."""


KINDS, PREDICATES = frozenset(load().kinds), frozenset(load().descriptions)


def _round_trip(goal: g.Step) -> None:
    """The parsed goal survives a JSON round trip (the typed goal's contract, ``reasoners/goal.py``; checked
    here on every goal the batteries parse, so each instruction is parsed once in the test run)."""
    data = json.loads(json.dumps(g.to_json(goal)))
    try:
        back = g.from_json(data, kinds=KINDS, predicates=PREDICATES)
    except ReasonerError as exc:
        raise GoalLostInJson(f"{data}: {exc}") from exc
    if back != goal:
        raise GoalLostInJson(f"{goal!r} came back from JSON as {back!r}: {data}")


@pytest.mark.parametrize("battery, case", _params("cases"))
def test_paraphrase(battery, case):
    """The instruction parses into the goal its notation describes (compared by meaning), and that goal
    survives a JSON round trip."""
    expected = battery.expected(case)
    try:
        goal = parse(case.text)
    except ReasonerError as exc:
        # a known bug's refusal is reported by its message alone: formatting the parser's traceback for each
        # of the xfails took ~0.1 s apiece; any other case keeps the traceback
        pytest.fail(f"{case.text!r}: {exc}", pytrace=not case.bug)
    _round_trip(goal)
    bad = notation.check(goal, expected)
    assert not bad, f"{case.text!r} parsed as {goal!r}, expected {case.goal}:\n  " + "\n  ".join(bad)


@pytest.mark.parametrize("battery, refusal", _params("refuse"))
def test_refusal_names_what_was_not_understood(battery, refusal):
    """Parsing fails with a ReasonerError that names ``names`` as what it did not understand."""
    with pytest.raises(ReasonerError) as info:
        parse(refusal.text)
    message = str(info.value)
    assert repr(refusal.text) in message
    named = message.split(f" in {refusal.text!r}")[0]  # "... did not understand '<part>'" before the instruction
    assert refusal.names.lower() in named.lower(), message


# -- each battery is as large as it says and new --------------------------------------------------


def test_batteries_are_numbered_from_one():
    assert [b.number for b in BATTERIES] == list(range(1, len(BATTERIES) + 1))


@pytest.mark.parametrize("battery", BATTERIES, ids=lambda b: b.name)
def test_battery_size(battery):
    assert len(battery.cases) >= battery.at_least.get("cases", 1)
    assert len(battery.refuse) >= battery.at_least.get("refuse", 0)
    texts = [notation.norm(t) for t in battery.texts()]
    repeated = sorted({t for t in texts if texts.count(t) > 1})
    assert not repeated, repeated


@pytest.mark.parametrize("battery", BATTERIES, ids=lambda b: b.name)
def test_no_instruction_repeats_a_probe_or_an_earlier_battery(battery):
    """None identical or near-identical (``notation.near``) to a probe, a held-out task or an
    instruction of an earlier battery (by number), except the near ones the battery lists as known
    (``near_repeats_allowed``, never identical)."""
    seen = set(notation.task_instructions())
    for earlier in BATTERIES:
        if earlier.number < battery.number:
            seen |= set(earlier.texts())
    allowed = {notation.norm(t) for t in battery.near_repeats_allowed}
    close = [(t, s) for t, s in notation.near_repeats(battery.texts(), seen) if t == s or t not in allowed]
    assert not close, close


# -- the notation itself ----------------------------------------------------------------------------


def _objects_sheet() -> tuple[list[str], dict[str, set[str]]]:
    """OBJECTS.md: the kind names (its first table) and the category words with their kinds (the second)."""
    kinds_part, categories_part = (notation.HERE / "OBJECTS.md").read_text().split("Categories and properties")
    row = re.compile(r"^\| `([a-z]+)`[^|]*\| ([^|]+?) \|$", re.M)
    names = [word for word, _ in row.findall(kinds_part)]
    categories = {word: {k.strip() for k in kinds.split(",")} for word, kinds in row.findall(categories_part)}
    return names, categories


def test_the_notation_words_denote_what_the_objects_sheet_says():
    names, categories = _objects_sheet()
    assert len(names) == 18
    assert {notation.kind_name(w) for w in names} == set(notation.all_kinds())
    assert set(categories) == set(notation.CATEGORY_WORDS)
    for word, kinds in categories.items():
        assert notation.category_kinds(word) == {notation.kind_name(k) for k in kinds}, word


@pytest.mark.parametrize(
    "text, where",
    [
        ("put(cup, into, basket)", "column 10, at 'into'"),
        ("put(cup, in, basket", "at the end"),
        ("hold(spoon)", "unknown word 'spoon'"),
        ("hold(container)", None),  # the category: fine
        ("hold(red|cup)", "alternatives"),
        ("hold(cup next_to)", "needs its reference in brackets"),
        ("if(full(cup), hold(doll))", "expected a condition"),
        ("hold(all 2 cup)", "a second quantity"),
        ("seq(hold(cup))", "at least two steps"),
        ("hold(cup) hold(doll)", "expected the end"),
        ("hold(predicates[sharpness])", "not a knowledge predicate"),
    ],
)
def test_bad_notation_says_where(text, where):
    if where is None:
        notation.parse(text)
        return
    with pytest.raises(NotationError) as info:
        notation.parse(text, line=7, where="battery_0.yaml")
    assert "battery_0.yaml: line 7" in str(info.value) and where in str(info.value), str(info.value)


def _sel(text: str = "x", **kw) -> g.Selector:
    return g.Selector(text=text, **kw)


CUP, BOWL, DOLL = _sel(kinds=frozenset({"cup"})), _sel(kinds=frozenset({"bowl"})), _sel(kinds=frozenset({"doll"}))


def test_the_checker_compares_by_meaning():
    sharp = _sel(predicates=("sharp",))
    assert not notation.check(g.Hold(sharp), "hold(knife|scissors)")
    assert not notation.check(g.Hold(sharp), "hold(sharp)")
    assert notation.check(g.Hold(sharp), "hold(knife)")
    assert not notation.check(g.Hold(_sel(any_of=("sharp", "toxic"))), "hold(dangerous)")
    # the complementary test with the branches swapped
    put = g.Place(DOLL, CUP, g.Placement.IN)
    assert not notation.check(
        g.Conditional(g.Condition(g.Test.OCCUPIED, CUP), None, put), "if(empty(cup), put(doll, in, cup))"
    )
    assert notation.check(
        g.Conditional(g.Condition(g.Test.OCCUPIED, CUP), put, None), "if(empty(cup), put(doll, in, cup))"
    )
    # the two locators are one; exclusions in any order
    located = _sel(kinds=frozenset({"doll"}), relations=(g.Relation(g.Rel.LOCATED_ON, BOWL),))
    assert not notation.check(g.Hold(located), "hold(doll in[bowl])")
    everything = _sel(quantity=g.ALL, exclude=(CUP, BOWL))
    assert not notation.check(g.Place(everything, BOWL, g.Placement.IN), "put(all * except[bowl, cup], in, bowl)")
    assert notation.check(g.Place(everything, BOWL, g.Placement.IN), "put(all * except[bowl], in, bowl)")
    # quantities and kinds at least
    assert not notation.check(g.Stack(_sel(kinds=frozenset({"cup"}), quantity=g.Exactly(2))), "stack(all|2 cup)")
    assert notation.check(g.Stack(_sel(kinds=frozenset({"cup"}), quantity=g.ONE)), "stack(all|2 cup)")
    assert not notation.check(g.Hold(_sel(kinds=None)), "hold(box+)")
    assert notation.check(g.Hold(CUP), "hold(box+)")
    assert not notation.check(g.InOrder((g.Restore(), g.Imitate())), "seq(restore, imitate)")


def test_the_parser_benchmark_reports_its_figures(monkeypatch):
    from apps.bench import parser as bench

    texts = [case.text for battery in BATTERIES for case in battery.cases][:40]
    monkeypatch.setattr(bench, "_instructions", lambda: texts)
    result = bench.run_parser_bench(rounds=1)
    assert result["instructions"] == 40 and result["parse_median_ms"] > 0
    assert result["parse_p99_ms"] >= result["parse_median_ms"] and "baseline_read_median_ms" in result
