"""Plan files: parsing, formatting, and merging consecutive moves."""

from __future__ import annotations

import pytest

from danli_plan.errors import PlanFileError
from danli_plan.plan import PlanStep, format_plan, merge_moves, parse_plan, read_plan


def S(text: str) -> PlanStep:
    action, *args = text.split()
    return PlanStep(action, tuple(args))


def test_plan_step_text() -> None:
    assert str(PlanStep("Goto", ("start", "Mug_0"))) == "(Goto start Mug_0)"
    assert str(PlanStep("noop", ())) == "(noop)"


def test_parse_plan_keeps_case_and_skips_comments_and_blank_lines() -> None:
    text = "; plan for p1\n\n(Goto Hall Kitchen)\n  (pickup mug kitchen)   ; grab it\n; cost = 4 (general cost)\n"
    assert parse_plan(text) == (S("Goto Hall Kitchen"), S("pickup mug kitchen"))


def test_parse_plan_accepts_step_numbers_durations_and_extra_spaces() -> None:
    text = "0: (goto hall kitchen) [1]\n1:(pickup  mug\tkitchen)\n(noop)"
    assert parse_plan(text) == (S("goto hall kitchen"), S("pickup mug kitchen"), PlanStep("noop", ()))


def test_parse_empty_plan() -> None:
    assert parse_plan("") == ()
    assert parse_plan("; solved trivially\n") == ()


def test_parse_plan_rejects_a_line_without_parentheses() -> None:
    with pytest.raises(PlanFileError) as info:
        parse_plan("(goto a b)\n\ngoto b c\n", "plan.txt")
    assert str(info.value) == "plan.txt:3: expected an action such as `(pickup mug_0)`, found `goto b c`"


def test_parse_plan_rejects_empty_parentheses() -> None:
    with pytest.raises(PlanFileError, match=r"^<plan>:1: expected an action name inside the parentheses, found `\(\)`$"):
        parse_plan("( )")


def test_read_plan(tmp_path) -> None:
    path = tmp_path / "plan.txt"
    path.write_text("(goto a b)\n")
    assert read_plan(path) == (S("goto a b"),)
    with pytest.raises(PlanFileError, match=r"missing\.txt: cannot read the plan file .*check the path"):
        read_plan(tmp_path / "missing.txt")


def test_format_plan() -> None:
    plan = (S("Goto hall kitchen"), S("pickup mug kitchen"))
    assert format_plan(plan) == "(Goto hall kitchen)\n(pickup mug kitchen)\n"
    assert format_plan(plan, 4.0) == "(Goto hall kitchen)\n(pickup mug kitchen)\n; cost = 4\n"
    assert format_plan(plan, 11.5) == "(Goto hall kitchen)\n(pickup mug kitchen)\n; cost = 11.5\n"
    assert format_plan((), 0) == "; cost = 0\n"


def test_format_then_parse_round_trip() -> None:
    plan = (S("Goto hall kitchen"), S("pickup Mug_0 kitchen"), PlanStep("noop", ()))
    assert parse_plan(format_plan(plan, 7)) == plan


def test_format_plan_writes_a_large_cost_exactly() -> None:
    assert format_plan((S("a b"),), 1234567) == "(a b)\n; cost = 1234567\n"


# --- merge_moves -----------------------------------------------------------------------------------


def test_merge_two_moves_into_one() -> None:
    assert merge_moves((S("goto a b"), S("goto b c")), "goto") == (S("goto a c"),)


def test_merge_a_chain_of_moves() -> None:
    plan = (S("goto a b"), S("goto b c"), S("goto c d"), S("pickup x d"), S("goto d e"), S("goto e f"))
    assert merge_moves(plan, "goto") == (S("goto a d"), S("pickup x d"), S("goto d f"))


def test_a_move_and_its_way_back_vanish() -> None:
    assert merge_moves((S("goto a b"), S("goto b a")), "goto") == ()
    assert merge_moves((S("pickup x a"), S("goto a b"), S("goto b a"), S("drop x a")), "goto") == \
        (S("pickup x a"), S("drop x a"))


def test_a_detour_back_to_an_earlier_move_is_merged_with_it() -> None:
    plan = (S("goto a b"), S("goto b c"), S("goto c b"), S("goto b d"))
    assert merge_moves(plan, "goto") == (S("goto a d"),)


def test_merge_is_case_insensitive_and_keeps_the_spelling() -> None:
    plan = (S("Goto start Mug_0"), S("GOTO Mug_0 Sink_1"), S("goto sink_1 START"))
    assert merge_moves(plan, "goto") == ()
    assert merge_moves(plan[:2], "GoTo") == (PlanStep("GOTO", ("start", "Sink_1")),)


def test_merge_leaves_other_actions_and_lone_moves_alone() -> None:
    plan = (S("goto a b"), S("pickup x b"), S("goto b c"))
    assert merge_moves(plan, "goto") == plan
    assert merge_moves((), "goto") == ()
    assert merge_moves((S("move a b"), S("move b c")), "goto") == (S("move a b"), S("move b c"))


def test_moves_that_do_not_chain_are_not_merged() -> None:
    plan = (S("goto a b"), S("goto c d"))
    assert merge_moves(plan, "goto") == plan
