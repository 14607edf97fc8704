"""The paraphrase batteries of the offline reasoner's instruction parser, as data.

Each ``tests/paraphrases/battery_N.yaml`` holds instructions a user might type to the tabletop robot,
each with the goal a careful reader finds in it in the goal notation (``tests/paraphrases/NOTATION.md``,
parsed and compared by ``tests/paraphrases/notation.py``), and instructions the robot must refuse with
a word the refusal must name. A case is compared with the parse result by meaning (a selector by the
kinds it can select, a conditional up to its complementary test with swapped branches, ...). A case or
refusal with a ``bug`` is one the parser gets wrong: it must still fail (strictly, so a fix says to remove
the line). Every battery must be as large as it says and repeat, or nearly repeat, no probe,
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


@pytest.fixture(autouse=True, scope="module")
def _no_embeddings():
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("PIGEY_EMBEDDINGS", "none")
        yield


class GoalLostInJson(Exception):
    """A parsed goal that ``goal.to_json`` and ``goal.from_json`` do not give back: not an expected failure
    of a case's known bug, so it fails the battery even where the case has one."""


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


def _case_fails(battery: notation.Battery, case: notation.Case) -> str | None:
    """Why the case's instruction does not parse into the goal its notation describes (compared by meaning),
    or None. A goal not in the notation, or one lost in JSON, raises: no ``bug`` excuses those."""
    expected = battery.expected(case)
    try:
        goal = parse(case.text)
    except ReasonerError as exc:
        return f"refused: {exc}"
    _round_trip(goal)
    bad = notation.check(goal, expected)
    return f"parsed as {goal!r}, expected {case.goal}: " + "; ".join(bad) if bad else None


def _refusal_fails(refusal: notation.Refusal) -> str | None:
    """Why parsing the instruction does not fail with a ReasonerError naming ``names`` as what it did not
    understand, or None."""
    try:
        parse(refusal.text)
    except ReasonerError as exc:
        message = str(exc)
        named = message.split(f" in {refusal.text!r}")[0]  # "... did not understand '<part>'" before the instruction
        if repr(refusal.text) in message and refusal.names.lower() in named.lower():
            return None
        return f"refused without naming {refusal.names!r}: {message}"
    return "accepted"


@pytest.mark.parametrize("battery", BATTERIES, ids=lambda b: b.name)
def test_paraphrases(battery):
    """Every case without a ``bug`` parses into its goal and every refusal without one is refused naming its
    word; every row with a ``bug`` still fails (strictly: a fix must remove the bug line, as an XPASS would
    ask). One test per battery, not per row: ~10,000 rows cost ~4 ms each in pytest's bookkeeping alone."""
    rows = [(row, _case_fails(battery, row)) for row in battery.cases]
    rows += [(row, _refusal_fails(row)) for row in battery.refuse]
    wrong = [f"line {row.line}: {row.text!r}: {why}" for row, why in rows if why and not row.bug]
    fixed = [
        f"line {row.line}: {row.text!r} passes; remove its bug ({row.bug})" for row, why in rows if row.bug and not why
    ]
    assert not wrong and not fixed, "\n".join([*wrong, *fixed])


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
    # "the same colour as the doll", the doll being the one moved, is the moved object's own colour
    own = _sel(kinds=frozenset({"bowl"}), relations=(g.Relation(g.Rel.MATCHES_COLOUR, None),))
    of_doll = _sel(kinds=frozenset({"bowl"}), relations=(g.Relation(g.Rel.MATCHES_COLOUR, DOLL),))
    for dest in (own, of_doll):
        for written in ("put(doll, in, bowl matches_colour)", "put(doll, in, bowl matches_colour[doll])"):
            assert not notation.check(g.Place(DOLL, dest, g.Placement.IN), written)
    assert notation.check(g.Place(DOLL, own, g.Placement.IN), "put(doll, in, bowl matches_colour[cup])")


def test_the_parser_benchmark_reports_its_figures(monkeypatch):
    from apps.bench import parser as bench

    texts = [case.text for battery in BATTERIES for case in battery.cases][:40]
    monkeypatch.setattr(bench, "_instructions", lambda: texts)
    result = bench.run_parser_bench(rounds=1)
    assert result["instructions"] == 40 and result["parse_median_ms"] > 0
    assert result["parse_p99_ms"] >= result["parse_median_ms"] and "baseline_read_median_ms" in result
