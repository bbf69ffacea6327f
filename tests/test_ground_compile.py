"""danli's grounding compiled for engines: plans of the compiled task validate on the lifted problem, and its
optimum is the lifted optimum, whatever is compiled away (conditional effects, as plain splits or as chains of
steps, negative conditions, a disjunctive goal); costs dropped only when asked."""

from __future__ import annotations

import pytest

from danli_plan.compiler import compile_problem
from danli_plan.pddl.grounder import Grounder
from danli_plan.pddl.parser import parse_domain, parse_problem
from danli_plan.plan import parse_plan
from danli_plan.planners import ground_compile
from danli_plan.planners.features import Feature
from danli_plan.planners.ground_compile import GOAL_ATOM, compile_ground
from danli_plan.planning import solve_task
from danli_plan.subgoal import parse_subgoal
from danli_plan.validate import validate_plan
from tests.helpers.ground_search import cheapest_plan
from tests.helpers.worlds import KITCHEN_CORNER, world

LAMPS = """(define (domain lamps) (:requirements :typing :conditional-effects :negative-preconditions :action-costs)
 (:types switch lamp - object)
 (:predicates (on ?l - lamp) (wired ?s - switch ?l - lamp) (pressed ?s - switch) (broken ?l - lamp))
 (:functions (total-cost))
 (:action press :parameters (?s - switch) :precondition (not (pressed ?s))
  :effect (and (pressed ?s) (forall (?l - lamp) (when (and (wired ?s ?l) (not (on ?l))) (on ?l)))
               (forall (?l - lamp) (when (and (wired ?s ?l) (on ?l)) (not (on ?l)))) (increase (total-cost) 2)))
 (:action fix :parameters (?l - lamp) :precondition (broken ?l) :effect (and (not (broken ?l)) (increase (total-cost) 5))))"""

NOTHING = frozenset[Feature]()
EVERYTHING = frozenset(Feature)


def _lamps(goal: str):
    domain = parse_domain(LAMPS)
    text = ("(define (problem p) (:domain lamps) (:objects s1 s2 - switch l1 l2 l3 - lamp) "
            "(:init (wired s1 l1) (wired s1 l2) (wired s2 l2) (wired s2 l3) (on l2) (broken l3)) "
            f"(:goal {goal}) (:metric minimize (total-cost)))")
    return domain, parse_problem(text, domain)


def _corner(teach, subgoal: str):
    compiled = compile_problem(teach, world(teach, *KITCHEN_CORNER), parse_subgoal(subgoal))
    return teach.pddl, compiled.problem


def _check(domain, problem, supported: frozenset[Feature]) -> float:
    """The compiled task's cheapest plan validates on the lifted problem at the same cost; returns the cost."""
    task = compile_ground(Grounder(domain, problem).ground(), supported)
    found = cheapest_plan(task)
    assert found is not None
    cost, names = found
    verdict = validate_plan(domain, problem, parse_plan("\n".join(task.lifted_plan(names)), "<compiled>"))
    assert verdict.valid, verdict.reason
    assert verdict.cost == cost
    return cost


@pytest.mark.parametrize("supported", [NOTHING, EVERYTHING, frozenset({Feature.NEGATIVE_CONDITIONS, Feature.ACTION_COSTS}),
                                       frozenset({Feature.CONDITIONAL_EFFECTS, Feature.ACTION_COSTS})])
@pytest.mark.parametrize("goal", ["(and (on l1) (not (on l2)))", "(or (on l3) (and (on l1) (on l2)))", "(and (on l3) (not (broken l3)))"])
def test_lamps_optimum_is_the_lifted_optimum(goal: str, supported: frozenset[Feature]) -> None:
    domain, problem = _lamps(goal)
    lifted = solve_task(domain, problem, LAMPS, "fast-downward-opt", timeout_s=30)
    assert lifted.solved
    cost = _check(domain, problem, supported | {Feature.ACTION_COSTS})
    assert cost == lifted.cost


@pytest.mark.parametrize("subgoal", ["Mug isClean", "Mug isFilledWithCoffee"])
@pytest.mark.parametrize("chain_above", [ground_compile.CHAIN_ABOVE, 1])
def test_household_optimum_is_the_lifted_optimum(teach, subgoal: str, chain_above: int, monkeypatch) -> None:
    monkeypatch.setattr(ground_compile, "CHAIN_ABOVE", chain_above)  # 1: every action with conditional effects as a chain
    domain, problem = _corner(teach, subgoal)
    lifted = solve_task(domain, problem, teach.pddl_text, "fast-downward-opt", timeout_s=30)
    assert lifted.solved
    assert _check(domain, problem, frozenset({Feature.ACTION_COSTS})) == lifted.cost


def test_what_is_compiled_is_said_and_nothing_is_left() -> None:
    domain, problem = _lamps("(or (on l3) (and (on l1) (on l2)))")
    task = compile_ground(Grounder(domain, problem).ground(), NOTHING)
    assert task.compiled == (Feature.CONDITIONAL_EFFECTS, Feature.DISJUNCTIVE_CONDITIONS, Feature.ACTION_COSTS,
                             Feature.NEGATIVE_CONDITIONS)
    assert all(not e.conditions for a in task.actions for e in a.effects)
    assert all(value for a in task.actions for _, value in a.precondition) and all(value for _, value in task.goal)
    assert task.goal == ((GOAL_ATOM, True),) and all(a.cost == 0 for a in task.actions)


def test_an_engine_with_conditional_effects_keeps_them_unless_they_conflict(teach) -> None:
    task = compile_ground(Grounder(*_corner(teach, "Mug isClean")).ground(), EVERYTHING)
    assert task.compiled == () and any(e.conditions for a in task.actions for e in a.effects)
    domain, problem = _lamps("(on l1)")  # `press` may both add and delete `(on l2)`: split, whatever the engine reads
    lamps = compile_ground(Grounder(domain, problem).ground(), EVERYTHING)
    assert [a.lifted for a in lamps.actions].count("press s1") == 4  # (on l1) and (on l2) each on or off


def test_a_split_too_large_is_an_error_that_names_the_action(teach, monkeypatch) -> None:
    monkeypatch.setattr(ground_compile, "MAX_VARIANTS", 1)
    domain, problem = _corner(teach, "Mug isClean")
    with pytest.raises(ground_compile.SplitTooLarge, match="split into more than 1 variants"):
        compile_ground(Grounder(domain, problem).ground(), NOTHING)
