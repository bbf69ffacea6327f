"""Reusing the static part of grounding (danli_plan.pddl.static_cache) across problems on the same objects and
static facts, as the agent's replans are: the ground task and the plans are those of a fresh grounding, and a
change of the objects or of a static fact grounds afresh."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

from hypothesis import given, settings
from hypothesis import strategies as st

from danli_plan.compiler import compile_problem
from danli_plan.pddl.grounder import STATIC_GROUNDINGS, Grounder, static_predicates
from danli_plan.pddl.static_cache import StaticCache
from danli_plan.pddl.syntax import Atom, Problem
from danli_plan.plan import parse_plan
from danli_plan.planners import REFERENCE_PLANNER
from danli_plan.planners.ground_search import GroundSearch, SearchEnd
from danli_plan.planning import plan_subgoals
from danli_plan.subgoal import parse_subgoal
from danli_plan.validate import validate_plan
from danli_plan.world_io import load_world_and_domain

KITCHEN = Path(__file__).resolve().parent.parent / "examples" / "kitchen.json"
DOMAIN, WORLD = load_world_and_domain(KITCHEN)
BASES = {text: compile_problem(DOMAIN, WORLD, parse_subgoal(text)).problem
         for text in ("Mug isClean", "Mug simbotIsFilledWithCoffee", "Bread isSliced")}
STATICS = static_predicates(DOMAIN.pddl)


def _fluents(problem: Problem) -> list[Atom]:
    return sorted((a for a in problem.init if a.predicate not in STATICS), key=str)


@st.composite
def _replans(draw: st.DrawFn) -> tuple[Problem, Problem]:
    """A problem and a later one on the same objects and statics: fluents dropped, the pose elsewhere, other distances."""
    base = BASES[draw(st.sampled_from(sorted(BASES)))]
    dropped = draw(st.sets(st.sampled_from(_fluents(base)), max_size=4))
    pose = draw(st.sampled_from(sorted(base.objects)))
    init = {a for a in base.init - dropped if a.predicate != "robotat"} | {Atom("robotat", (pose,))}
    distances = sorted(base.numeric, key=str)
    changed = draw(st.dictionaries(st.sampled_from(distances), st.integers(0, 40), max_size=12))
    return base, replace(base, init=frozenset(init), numeric={**base.numeric, **{k: float(v) for k, v in changed.items()}})


@settings(max_examples=30, deadline=None, derandomize=True)
@given(pair=_replans())
def test_a_reused_static_grounding_gives_the_task_and_plan_of_a_fresh_one(pair: tuple[Problem, Problem]) -> None:
    first, later = pair
    cache: StaticCache = StaticCache()
    Grounder(DOMAIN.pddl, first, cache).ground()
    reused = Grounder(DOMAIN.pddl, later, cache).ground()
    fresh = Grounder(DOMAIN.pddl, later, None).ground()
    assert cache.hits == 1
    assert reused == fresh
    if isinstance(fresh.goal, bool):
        return
    found, expected = GroundSearch(reused).run(max_expansions=3_000), GroundSearch(fresh).run(max_expansions=3_000)
    assert found == expected
    if found.end is SearchEnd.SOLVED:
        verdict = validate_plan(DOMAIN.pddl, later, parse_plan("\n".join(f"({step})" for step in found.plan), "<search>"))
        assert verdict.valid and verdict.cost == found.cost


def test_other_objects_or_static_facts_ground_afresh() -> None:
    base = BASES["Mug isClean"]
    cache: StaticCache = StaticCache()
    Grounder(DOMAIN.pddl, base, cache).ground()
    fewer_places = replace(base, init=frozenset(a for a in base.init if a != Atom("canbeplacedto", ("mug_0", "countertop_0"))))
    task = Grounder(DOMAIN.pddl, fewer_places, cache).ground()
    assert cache.hits == 0 and cache.misses == 2
    assert task == Grounder(DOMAIN.pddl, fewer_places, None).ground()
    assert any(a.name == "place mug_0 cabinet_9" for a in task.actions)
    assert not any(a.name == "place mug_0 countertop_0" for a in task.actions)


def test_the_planner_replans_the_same_plan_on_a_warm_cache() -> None:
    """Planning through the module's cache: a second identical call reuses it and plans the same (with the
    reference planner: the default's plan may depend on the clock)."""
    subgoals = parse_subgoal("Mug isClean")
    STATIC_GROUNDINGS.clear()
    first, _ = plan_subgoals(DOMAIN, WORLD, subgoals, REFERENCE_PLANNER)
    again, _ = plan_subgoals(DOMAIN, WORLD, subgoals, REFERENCE_PLANNER)
    assert (STATIC_GROUNDINGS.hits, STATIC_GROUNDINGS.misses) == (1, 1)
    assert first.solved and again.plan == first.plan and again.cost == first.cost
