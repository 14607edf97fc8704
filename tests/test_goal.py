"""The typed goal (``reasoners/goal.py``): enums and quantities checked on construction, a JSON round trip
(of one goal of each step here; of every parsed goal of the batteries in tests/test_paraphrases.py), and
the checks that a goal from outside (a model) must pass."""

from __future__ import annotations

import json

import pytest

from services.orchestrator.errors import ReasonerError
from services.orchestrator.reasoners import goal as g
from services.orchestrator.reasoners.knowledge import load

KINDS = frozenset(load().kinds)
PREDICATES = frozenset(load().descriptions)


# That every goal the parser gives for the paraphrase batteries survives a JSON round trip is checked
# per instruction by tests/test_paraphrases.py (test_paraphrase), where each instruction is parsed anyway.


def test_a_goal_of_each_step_survives_a_json_round_trip():
    cup, bowl = g.Selector("the cup", kinds=frozenset({"cup"})), g.Selector("the bowl", kinds=frozenset({"bowl"}))
    toys = g.Selector("the toys", predicates=("toy",), quantity=g.ALL, exclude=(cup,))
    place = g.Place(toys, bowl, g.Placement.IN)
    goals = [
        place,
        g.Hold(cup),
        g.Stack(g.Selector("two cups", kinds=frozenset({"cup"}), quantity=g.Exactly(2))),
        g.Conditional(g.Condition(g.Test.EMPTY, bowl), place, None),
        g.InOrder((g.Hold(cup), g.Restore(), g.Imitate())),
    ]
    for goal in goals:
        data = json.loads(json.dumps(g.to_json(goal)))
        assert g.from_json(data, kinds=KINDS, predicates=PREDICATES) == goal, data


def test_enums_and_quantities_are_checked_on_construction():
    with pytest.raises(ReasonerError, match="'under' is not one of"):
        g.Place(g.Selector("x"), g.Selector("y"), "under")
    with pytest.raises(ReasonerError, match="at least 1"):
        g.Exactly(0)
    with pytest.raises(ReasonerError, match="One\\(\\), All\\(\\) or Exactly"):
        g.Selector("x", quantity="all")
    assert g.Condition("empty", g.Selector("x")).test is g.Test.EMPTY
    assert (
        g.Test.EXISTS.negated is g.Test.ABSENT
        and g.Condition(g.Test.EMPTY, g.Selector("x")).negated().test is g.Test.OCCUPIED
    )


@pytest.mark.parametrize(
    "data, says",
    [
        (
            {"step": "hold", "obj": {"text": "a laptop", "kinds": ["laptop"]}},
            "goal.obj.kinds: unknown kinds ['laptop']",
        ),
        ({"step": "hold", "obj": {"text": "x", "predicates": ["shiny"]}}, "unknown ['shiny']"),
        ({"step": "hold", "obj": {"text": "x", "quantity": "some"}}, "'some' is not 'one', 'all' or a count"),
        ({"step": "if", "test": "empty", "subject": {"text": "x"}}, "needs a step for at least one"),
        ({"step": "in_order", "steps": []}, "non-empty list"),
        ({"step": "hold", "obj": {"text": "x", "relations": [{"kind": "under"}]}}, "relations[0].kind"),
        ([1, 2], "expected an object"),
    ],
)
def test_a_goal_from_outside_is_checked_with_a_clear_message(data, says):
    with pytest.raises(ReasonerError) as info:
        g.from_json(data, kinds=KINDS, predicates=PREDICATES)
    assert says in str(info.value)


def test_the_json_schema_names_every_step_and_enum():
    text = json.dumps(g.JSON_SCHEMA)
    for word in ("place", "hold", "stack", "if", "in_order", "restore", "imitate"):
        assert f'"{word}"' in text
    for enum in (g.Placement, g.Test, g.Rel, g.Side, g.Size, g.Extreme):
        assert all(f'"{m.value}"' in text for m in enum)
