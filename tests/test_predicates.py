"""Success predicates: parsing, geometry of on/in/under, counting, ordering and combinators."""

from __future__ import annotations

import pytest

from pigey.task.predicates import (
    NEAR_DEFAULT_M,
    ON_XY_FALLBACK_M,
    POSE_TOLERANCE_M,
    UNMOVED_TOLERANCE_M,
    BodySnapshot,
    EpisodeRecord,
    Event,
    PredicateError,
    WorldSnapshot,
    check_ids,
    evaluate,
    parse,
)

# Half extents (x, y) and height of simplified bodies, metres.
SHAPES = {
    "doll": (0.07, 0.026, 0.052, False),
    "plate": (0.11, 0.11, 0.012, False),
    "bowl": (0.093, 0.093, 0.056, True),
    "cup": (0.04, 0.04, 0.09, True),
    "basket": (0.12, 0.085, 0.09, True),
    "container": (0.075, 0.075, 0.15, True),
    "glue": (0.016, 0.016, 0.072, False),
    "block": (0.025, 0.025, 0.05, False),
    "tape": (0.034, 0.034, 0.026, False),
}


def body(id_: str, x: float, y: float, z: float = 0.0, kind: str | None = None) -> BodySnapshot:
    kind = kind or id_.rstrip("0123456789_")
    hx, hy, h, container = SHAPES[kind]
    return BodySnapshot(
        id_, kind, (x, y, z), 0.0, (x - hx, y - hy, z), (x + hx, y + hy, z + h), container, kind == "plate"
    )


def world(*bodies: BodySnapshot, contacts=(), grasped=None, t: float = 0.0) -> WorldSnapshot:
    return WorldSnapshot(t, {b.id: b for b in bodies}, frozenset(frozenset(c) for c in contacts), grasped)


def record(*states: WorldSnapshot, initial: WorldSnapshot | None = None) -> EpisodeRecord:
    return EpisodeRecord(initial=initial or states[0], snapshots=list(states))


def holds(expr: str, *states: WorldSnapshot, initial: WorldSnapshot | None = None) -> bool:
    return parse(expr).evaluate(record(*states, initial=initial))


PLATE = body("plate", 0.5, 0.0)
PLATE_TOP = 0.012


# --- on --------------------------------------------------------------------------------------------


def test_on_true_when_resting_on_the_plate_in_contact():
    assert holds("on(doll, plate)", world(PLATE, body("doll", 0.52, 0.03, PLATE_TOP), contacts=[("doll", "plate")]))


def test_on_true_without_contact_when_within_one_centimetre_above():
    assert holds("on(doll, plate)", world(PLATE, body("doll", 0.5, 0.0, PLATE_TOP + 0.008)))


def test_on_false_when_hovering_higher_without_contact():
    assert not holds("on(doll, plate)", world(PLATE, body("doll", 0.5, 0.0, PLATE_TOP + 0.02)))


def test_on_false_when_centre_is_off_the_plate():
    doll = body("doll", 0.5 + 0.11 - 0.003, 0.0, PLATE_TOP)  # inside the aabb but within the 5 mm margin
    assert not holds("on(doll, plate)", world(PLATE, doll, contacts=[("doll", "plate")]))


def test_on_false_when_inside_a_bowl_rather_than_on_it():
    bowl = body("bowl", 0.5, 0.0)
    doll = body("doll", 0.5, 0.0, 0.005)
    assert not holds("on(doll, bowl)", world(bowl, doll, contacts=[("doll", "bowl")]))
    assert holds("in(doll, bowl)", world(bowl, doll, contacts=[("doll", "bowl")]))


def test_on_false_while_grasped():
    state = world(PLATE, body("doll", 0.5, 0.0, PLATE_TOP), contacts=[("doll", "plate")], grasped="doll")
    assert not holds("on(doll, plate)", state)


def test_on_small_support_uses_libero_xy_distance_fallback():
    glue = body("glue", 0.5, 0.0)
    top = 0.072
    near = body("block", 0.5 + ON_XY_FALLBACK_M - 0.005, 0.0, top)  # outside glue's shrunk aabb, within 3 cm
    far = body("block", 0.5 + ON_XY_FALLBACK_M + 0.005, 0.0, top)
    assert holds("on(block, glue)", world(glue, near, contacts=[("block", "glue")]))
    assert not holds("on(block, glue)", world(glue, far, contacts=[("block", "glue")]))


def test_on_table():
    assert holds("on(doll, table)", world(body("doll", 0.4, 0.0)))
    assert not holds("on(doll, table)", world(body("doll", 0.4, 0.0, 0.05)))
    assert holds("on(doll, table)", world(body("doll", 0.4, 0.0, 0.05), contacts=[("doll", "table")]))


# --- in and under ----------------------------------------------------------------------------------


def test_in_true_inside_the_bowl():
    assert holds("in(doll, bowl)", world(body("bowl", 0.5, 0.0), body("doll", 0.52, 0.02, 0.006)))


def test_in_false_when_outside_the_bowl_footprint():
    assert not holds("in(doll, bowl)", world(body("bowl", 0.5, 0.0), body("doll", 0.7, 0.0)))


def test_in_false_when_held_above_the_rim():
    assert not holds("in(doll, bowl)", world(body("bowl", 0.5, 0.0), body("doll", 0.5, 0.0, 0.08)))
    assert not holds("in(doll, bowl)", world(body("bowl", 0.5, 0.0), body("doll", 0.5, 0.0, 0.006), grasped="doll"))


def test_in_false_for_a_receptacle_that_is_not_a_container():
    assert not holds("in(doll, plate)", world(PLATE, body("doll", 0.5, 0.0, PLATE_TOP)))


def test_in_is_transitive_through_nested_containers():
    state = world(body("basket", 0.5, 0.0), body("cup", 0.5, 0.0, 0.005), body("glue", 0.5, 0.0, 0.01))
    assert holds("and(in(glue, cup), in(cup, basket), in(glue, basket))", state)
    assert not holds("or(in(basket, cup), in(cup, glue))", state)  # the outer one is not inside the inner one


def test_doll_under_the_container_is_under_it_not_in_it():
    covered = world(body("container", 0.5, 0.0), body("doll", 0.5, 0.0), contacts=[("doll", "table")])
    assert holds("under(doll, container)", covered)
    assert not holds("in(doll, container)", covered)
    lifted = world(body("container", 0.5, 0.0, 0.2), body("doll", 0.5, 0.0), grasped="container")
    assert not holds("under(doll, container)", lifted)


def test_the_container_kind_can_itself_be_in_a_basket():
    state = world(body("basket", 0.5, 0.0), body("container", 0.5, 0.0, 0.005), body("doll", 0.3, 0.3))
    assert holds("in(container, basket)", state)
    assert not holds("under(doll, container)", state)


# --- grasped, near, pose_near, unmoved ------------------------------------------------------------


def test_grasped():
    assert holds("grasped(doll)", world(body("doll", 0.4, 0.0, 0.1), grasped="doll"))
    assert not holds("grasped(doll)", world(body("doll", 0.4, 0.0), body("cup", 0.6, 0.0), grasped="cup"))
    assert not holds("grasped(doll)", world(body("doll", 0.4, 0.0)))


def test_near_uses_xy_distance_with_default_and_explicit_tolerance():
    state = world(body("cup", 0.5, 0.0), body("bowl", 0.5 + NEAR_DEFAULT_M - 0.01, 0.0, 0.3))
    assert holds("near(bowl, cup)", state)  # z is ignored
    assert not holds("near(bowl, cup, 0.05)", state)
    assert holds("near(cup, [0.52, 0.01], 0.05)", state)
    assert not holds("near(cup, [0.7, 0.0])", state)


def test_pose_near_initial_with_default_and_explicit_tolerance():
    start = world(body("doll", 0.4, 0.0))
    nudged = world(body("doll", 0.4 + POSE_TOLERANCE_M - 0.01, 0.0))
    lifted = world(body("doll", 0.4, 0.0, 0.05))
    assert holds("pose_near(doll, initial)", nudged, initial=start)
    assert not holds("pose_near(doll, initial, 0.01)", nudged, initial=start)
    assert not holds("pose_near(doll, initial)", lifted, initial=start)


def test_unmoved_all_and_with_except():
    start = world(body("doll", 0.4, 0.0), body("cup", 0.6, 0.2), PLATE)
    moved = world(body("doll", 0.5, 0.0, PLATE_TOP), body("cup", 0.6 + UNMOVED_TOLERANCE_M / 2, 0.2), PLATE)
    assert holds("unmoved(*)", start, initial=start)
    assert not holds("unmoved(*)", moved, initial=start)
    assert holds("unmoved(*, except=[doll])", moved, initial=start)
    assert not holds("unmoved(*, except=[doll], tol=0.01)", moved, initial=start)
    assert holds("unmoved(cup, plate)", moved, initial=start)
    assert not holds("unmoved(doll)", moved, initial=start)
    assert holds("unmoved(*, except=[doll, cup], tol=0.001)", moved, initial=start)


def test_unmoved_skips_removed_objects_and_relations_on_them_are_false():
    start = world(body("doll", 0.4, 0.0), body("cup", 0.6, 0.2))
    removed = world(body("doll", 0.4, 0.0))
    assert holds("unmoved(*)", removed, initial=start)
    assert not holds("grasped(cup)", removed, initial=start)
    assert not holds("near(cup, doll, 1.0)", removed, initial=start)
    assert not holds("pose_near(cup, initial)", removed, initial=start)


# --- count -----------------------------------------------------------------------------------------

TWO_IN_CUP = world(
    body("cup", 0.5, 0.0),
    body("glue", 0.5, 0.0, 0.005),
    body("glue_2", 0.51, 0.01, 0.005, kind="glue"),
    body("block", 0.3, 0.3),
)


@pytest.mark.parametrize(
    ("expr", "expected"),
    [
        ("count(in(*, cup)) == 2", True),
        ("count(in(*, cup)) == 3", False),
        ("count(in(*, cup)) != 2", False),
        ("count(in(*, cup)) != 1", True),
        ("count(in(*, cup)) < 3", True),
        ("count(in(*, cup)) < 2", False),
        ("count(in(*, cup)) <= 2", True),
        ("count(in(*, cup)) > 1", True),
        ("count(in(*, cup)) > 2", False),
        ("count(in(*, cup)) >= 2", True),
        ("count(in(*, cup)) >= 3", False),
        ("count(on(*, table)) == 2", True),  # cup and block; the glue sticks are in the cup
        ("count(and(in(*, cup), not(near(*, cup, 0.005)))) == 1", True),
    ],
)
def test_count_comparisons(expr, expected):
    assert holds(expr, TWO_IN_CUP) is expected


def test_count_wildcard_excludes_the_named_objects():
    state = world(body("cup", 0.5, 0.0), body("doll", 0.5, 0.0, 0.1))
    assert holds("count(near(*, cup)) == 1", state)  # cup itself is not counted


def test_count_can_be_evaluated_initially():
    start = world(body("cup", 0.5, 0.0), body("glue", 0.5, 0.0, 0.005), body("doll", 0.3, 0.2))
    end = world(body("cup", 0.5, 0.0), body("glue", 0.7, 0.0), body("doll", 0.3, 0.2))
    expr = (
        "or(and(initially(count(in(*, cup)) == 0), in(doll, cup)), and(not(initially(count(in(*, cup)) == 0)), true))"
    )
    assert holds(expr, end, initial=start)
    assert not holds("initially(count(in(*, cup)) == 0)", end, initial=start)
    assert holds("count(in(*, cup)) == 0", end, initial=start)


# --- sequence, temporal, combinators ---------------------------------------------------------------

CUP_ON_PLATE = world(PLATE, body("basket", 0.5, 0.35), body("cup", 0.5, 0.0, PLATE_TOP), t=1.0)
CUP_IN_BASKET = world(PLATE, body("basket", 0.5, 0.35), body("cup", 0.5, 0.35, 0.005), t=2.0)
CUP_ON_TABLE = world(PLATE, body("basket", 0.5, 0.35), body("cup", 0.3, -0.3), t=0.0)
MS4 = "and(sequence(on(cup, plate), in(cup, basket)), in(cup, basket))"


def test_sequence_true_when_achieved_in_order():
    assert holds(MS4, CUP_ON_TABLE, CUP_ON_PLATE, CUP_ON_TABLE, CUP_IN_BASKET)


def test_sequence_false_when_achieved_in_the_wrong_order():
    assert not holds("sequence(on(cup, plate), in(cup, basket))", CUP_ON_TABLE, CUP_IN_BASKET, CUP_ON_PLATE)
    assert holds("sequence(in(cup, basket), on(cup, plate))", CUP_ON_TABLE, CUP_IN_BASKET, CUP_ON_PLATE)


def test_sequence_false_when_a_step_is_missing_and_needs_distinct_snapshots():
    assert not holds("sequence(on(cup, plate), in(cup, basket))", CUP_ON_TABLE, CUP_IN_BASKET)
    assert not holds("sequence(on(cup, plate), on(cup, plate))", CUP_ON_TABLE, CUP_ON_PLATE)
    assert holds("sequence(on(cup, plate), on(cup, plate))", CUP_ON_PLATE, CUP_ON_PLATE)


def test_ms4_final_state_is_required_too():
    assert not holds(MS4, CUP_ON_PLATE, CUP_IN_BASKET, CUP_ON_TABLE)


def test_ever_and_always():
    assert holds("ever(on(cup, plate))", CUP_ON_TABLE, CUP_ON_PLATE, CUP_ON_TABLE)
    assert not holds("always(on(cup, plate))", CUP_ON_TABLE, CUP_ON_PLATE)
    assert holds("always(on(plate, table))", CUP_ON_TABLE, CUP_ON_PLATE, CUP_IN_BASKET)


def test_holds_at_an_intermediate_snapshot():
    rec = record(CUP_ON_TABLE, CUP_ON_PLATE, CUP_IN_BASKET)
    assert parse("on(cup, plate)").holds(rec, 1)
    assert not parse("sequence(on(cup, plate), in(cup, basket))").holds(rec, 1)
    assert parse("sequence(on(cup, plate), in(cup, basket))").holds(rec, 2)
    assert not parse("on(cup, plate)").holds(rec, None)  # None: the initial state


def test_empty_snapshot_list_makes_the_initial_state_final():
    rec = EpisodeRecord(initial=CUP_ON_PLATE, events=[Event(0.0, "relocate", ("cup",))])
    assert parse("on(cup, plate)").evaluate(rec)


@pytest.mark.parametrize(
    ("expr", "expected"),
    [
        ("true", True),
        ("false", False),
        ("and(true, true)", True),
        ("and(true, false)", False),
        ("and(on(cup, plate))", True),
        ("or(false, on(cup, plate))", True),
        ("or(false, false)", False),
        ("not(false)", True),
        ("not(on(cup, plate))", False),
        ("and(on(cup, plate), not(in(cup, basket)), or(grasped(cup), true))", True),
    ],
)
def test_combinators(expr, expected):
    assert holds(expr, CUP_ON_PLATE) is expected


def test_evaluate_helper_parses_strings():
    assert evaluate("on(cup, plate)", record(CUP_ON_PLATE))
    assert evaluate(parse("on(cup, plate)"), record(CUP_ON_PLATE))


# --- parsing ---------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("expr", "position", "expected"),
    [
        ("on(a b)", 5, "','"),
        ("on(a, b", 7, "')'"),
        ("foo(a, b)", 0, "a predicate name"),
        ("on(a, b) on(c, d)", 9, "the end of the expression"),
        ("on(*, b)", 3, "an object id"),
        ("on(a, a)", 0, "two different objects"),
        ("count(in(a, cup)) == 2", 0, "a * wildcard"),
        ("count(in(*, cup))", 17, "a comparison"),
        ("count(in(*, cup)) == two", 21, "a non-negative integer"),
        ("count(in(*, cup)) == 1.5", 21, "a non-negative integer"),
        ("count(count(in(*, cup)) == 1) == 1", 6, "cannot be nested"),
        ("pose_near(a, start)", 13, "the keyword initial"),
        ("near(a, b, -1)", 11, "a positive tolerance"),
        ("near(a, b, 0.1, 2)", 14, "')'"),
        ("unmoved()", 8, "* or object ids"),
        ("unmoved(*, exclude=[a])", 11, "except=[...]"),
        ("unmoved(*, except=a)", 18, "'['"),
        ("grasped(in(a, b))", 8, "not a predicate call"),
        ("in(a, table)", 6, "only allowed as the second argument of on"),
        ("not(true, false)", 8, "takes one predicate"),
        ("and()", 4, "a predicate"),
        ("on(a, b) & on(c, d)", 9, "unexpected character '&'"),
        ("", 0, "predicate"),
    ],
)
def test_parse_errors_report_position_and_expectation(expr, position, expected):
    with pytest.raises(PredicateError) as info:
        parse(expr)
    assert info.value.position == position, str(info.value)
    assert expected in str(info.value)
    if expr:
        assert f"at position {position}:\n  {expr}\n  {' ' * position}^" in str(info.value)


def test_unknown_predicate_name_suggests_a_close_one():
    with pytest.raises(PredicateError, match="did you mean 'grasped'"):
        parse("grasp(doll)")


@pytest.mark.parametrize(
    "expr",
    [
        "on(a, b)",
        "count(in(*, cup)) >= 2",
        "and(sequence(on(cup, plate), in(cup, basket)), unmoved(*, except=[cup], tol=0.05))",
        "or(not(grasped(a)), near(a, [0.4, -0.1], 0.05), pose_near(b, initial, 0.02))",
        "initially(ever(always(under(doll, cover))))",
        "unmoved(a, b, tol=0.03)",
    ],
)
def test_canonical_text_round_trips(expr):
    pred = parse(expr)
    assert parse(str(pred)) == pred


def test_whitespace_is_insignificant():
    assert parse("  and( on( a ,b ),count( in( * , c ) )==1 ) ") == parse("and(on(a, b), count(in(*, c)) == 1)")


# --- ids -------------------------------------------------------------------------------------------


def test_unknown_id_at_evaluation_lists_known_ids():
    with pytest.raises(
        PredicateError, match=r"unknown object id 'dol' \(did you mean 'doll'\?\); known ids: \['doll', 'plate'\]"
    ):
        holds("on(dol, plate)", world(PLATE, body("doll", 0.5, 0.0)))


def test_check_ids_at_load_time():
    pred = parse("and(on(doll, plate), count(in(*, bowl)) == 1, unmoved(*, except=[cup]))")
    assert pred.ids() == {"doll", "plate", "bowl", "cup"}
    check_ids(pred, ["doll", "plate", "bowl", "cup", "mouse"])
    with pytest.raises(PredicateError, match=r"unknown object id\(s\) \['cup'\]"):
        check_ids(pred, ["doll", "plate", "bowl"])


def test_snapshot_validation():
    with pytest.raises(PredicateError, match="key each body by its own id"):
        WorldSnapshot(0.0, {"x": body("doll", 0.4, 0.0)})
    with pytest.raises(PredicateError, match="two different ids"):
        WorldSnapshot(0.0, {}, frozenset({frozenset({"doll"})}))
    with pytest.raises(PredicateError, match="3 finite numbers"):
        BodySnapshot("doll", "doll", (0.0, 0.0), 0.0, (0, 0, 0), (1, 1, 1))
    state = WorldSnapshot(0.0, {}, [("doll", "table")])
    assert state.touching("table", "doll")
    assert body("doll", 0.4, 0.0) == body("doll", 0.4, 0.0)
    assert body("doll", 0.4, 0.0) != body("doll", 0.41, 0.0)


# --- sides (robot's point of view: +y is the robot's left, smaller x is in front) ------------------


@pytest.mark.parametrize(
    "x,y,true_for",
    [
        (0.50, 0.20, "left_of"),  # beyond the plate's edge (0.11) along +y
        (0.50, -0.20, "right_of"),
        (0.32, 0.00, "in_front_of"),
        (0.68, 0.05, "behind"),
        (0.62, 0.17, "left_of"),  # diagonal, still inside the 45-degree cone
    ],
)
def test_sides_of_a_reference(x, y, true_for):
    state = world(PLATE, body("cup", x, y))
    for name in ("left_of", "right_of", "in_front_of", "behind"):
        assert holds(f"{name}(cup, plate)", state) == (name == true_for), name


def test_sides_need_the_object_beyond_the_reference_and_not_held():
    on_plate_edge = world(PLATE, body("cup", 0.5, 0.08, z=PLATE_TOP))  # over the plate, not beside it
    assert not holds("left_of(cup, plate)", on_plate_edge)
    far_across = world(PLATE, body("cup", 0.8, 0.15))  # more behind than to the left
    assert not holds("left_of(cup, plate)", far_across) and holds("behind(cup, plate)", far_across)
    held = world(PLATE, body("cup", 0.5, 0.2, z=0.1), grasped="cup")
    assert not holds("left_of(cup, plate)", held)
    with pytest.raises(PredicateError, match="itself"):
        parse("left_of(cup, cup)")
