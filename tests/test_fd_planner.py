"""Fast Downward on danli's grounding (danli_plan.planners.fd_planner): a small problem grounded in this
process gives the same task and the same plan (of the reference planner, which ignores the clock) as one
grounded in the sandboxed child, and a planner named
twice is made once."""

from __future__ import annotations

from pathlib import Path
from unittest import mock

from hypothesis import given, settings
from hypothesis import strategies as st

from danli_plan.compiler import compile_problem
from danli_plan.planners import REFERENCE_PLANNER, fd_planner
from danli_plan.planning import _named_planner, plan_subgoals
from danli_plan.sandbox import run_isolated
from danli_plan.subgoal import parse_subgoal
from danli_plan.world_io import load_world_and_domain

KITCHEN = Path(__file__).resolve().parent.parent / "examples" / "kitchen.json"
SUBGOALS = ("Mug isPickedUp", "Plate isClean", "Mug simbotIsFilledWithCoffee", "Apple parentReceptacles Plate",
            "Bread isSliced", "Potato isCooked", "HousePlant isFilledWithLiquid", "SinkBasin_0 isClear")
DOMAIN, WORLD = load_world_and_domain(KITCHEN)


@settings(max_examples=10, deadline=None)
@given(texts=st.lists(st.sampled_from(SUBGOALS), min_size=1, max_size=2, unique=True))
def test_grounding_here_is_the_grounding_in_the_child(texts: list[str]) -> None:
    subgoals = [s for text in texts for s in parse_subgoal(text)]
    problem = compile_problem(DOMAIN, WORLD, subgoals).problem
    for inline_s in (0.0, 5.0):
        here = fd_planner.ground(DOMAIN.pddl, problem, inline_s)
        assert here == run_isolated(fd_planner.ground, (DOMAIN.pddl, problem, inline_s), 30.0, 4096)
    inline, _ = plan_subgoals(DOMAIN, WORLD, subgoals, REFERENCE_PLANNER)  # the default's plan depends on the clock
    with mock.patch.object(fd_planner, "INLINE_OBJECTS", -1):
        isolated, _ = plan_subgoals(DOMAIN, WORLD, subgoals, REFERENCE_PLANNER)
    assert inline.status == isolated.status and inline.plan == isolated.plan and inline.cost == isolated.cost


def test_a_planner_named_twice_is_made_once() -> None:
    assert _named_planner("fast-downward") is _named_planner("fast-downward")
    assert _named_planner("fast-downward-opt") is not _named_planner("fast-downward")
