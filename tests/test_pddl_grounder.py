"""danli's grounder and SAS+ writer: statics folded in, reachability, goals as axioms, FD agrees."""

from __future__ import annotations

import pytest

from danli_plan.compiler import compile_problem
from danli_plan.pddl.grounder import Grounder, static_predicates
from danli_plan.pddl.parser import parse_domain, parse_problem
from danli_plan.pddl.sas import to_sas
from danli_plan.pddl.syntax import Atom
from danli_plan.planners.fast_downward import LAMA_FIRST, run_search
from danli_plan.planning import solve_task
from danli_plan.subgoal import parse_subgoal
from tests.helpers.worlds import KITCHEN_CORNER, obj, world

DOMAIN = """(define (domain lamps) (:requirements :typing :conditional-effects :negative-preconditions :action-costs)
 (:types switch lamp - object)
 (:predicates (on ?l - lamp) (wired ?s - switch ?l - lamp) (pressed ?s - switch) (broken ?l - lamp))
 (:functions (total-cost))
 (:action press :parameters (?s - switch) :precondition (not (pressed ?s))
  :effect (and (pressed ?s) (forall (?l - lamp) (when (and (wired ?s ?l) (not (broken ?l))) (on ?l))) (increase (total-cost) 2))))"""


def problem(goal: str, init: str = "(wired s1 l1) (wired s2 l2) (broken l3)"):
    domain = parse_domain(DOMAIN)
    text = (f"(define (problem p) (:domain lamps) (:objects s1 s2 - switch l1 l2 l3 - lamp) (:init {init}) (:goal {goal}) "
            "(:metric minimize (total-cost)))")
    return domain, parse_problem(text, domain)


def test_static_predicates_are_those_no_action_changes() -> None:
    domain, _ = problem("(on l1)")
    assert static_predicates(domain) == {"wired", "broken"}


def test_conditional_effects_are_joined_on_statics() -> None:
    domain, p = problem("(on l1)")
    task = Grounder(domain, p).ground()
    press_s1 = next(a for a in task.actions if a.name == "press s1")
    assert [e.atom for e in press_s1.effects] == [Atom("pressed", ("s1",)), Atom("on", ("l1",))]
    assert press_s1.cost == 2


def test_unreachable_goal_is_false_without_search() -> None:
    domain, p = problem("(on l3)", init="(wired s1 l3) (broken l3)")
    assert Grounder(domain, p).ground().goal is False


def test_disjunctive_goal_becomes_axioms_and_fd_solves_it() -> None:
    domain, p = problem("(or (and (on l1) (on l2)) (on l3))", init="(wired s1 l1) (wired s2 l2) (wired s1 l3)")
    sas = to_sas(Grounder(domain, p).ground())
    assert "begin_rule" in sas
    result = run_search(sas, LAMA_FIRST, timeout_s=20)
    assert result.status == "solved" and result.plan == ("press s1",) and result.cost == 2


@pytest.mark.parametrize("goal", ["Mug isFilledWithCoffee", "Mug isClean", "Apple parentReceptacles CoffeeMachine"])
def test_both_grounders_solve_the_same_problems(teach, goal: str) -> None:
    compiled = compile_problem(teach, world(teach, *KITCHEN_CORNER), parse_subgoal(goal))
    ours = solve_task(teach.pddl, compiled.problem, teach.pddl_text, "fast-downward")
    theirs = solve_task(teach.pddl, compiled.problem, teach.pddl_text, "fast-downward-translator")
    assert ours.status == theirs.status


def test_goal_already_true_gives_the_empty_plan(teach) -> None:
    compiled = compile_problem(teach, world(teach, obj("CounterTop_0"), obj("Mug_0", parents=("CounterTop_0",))),
                               parse_subgoal("Mug_0 parentReceptacles CounterTop_0"))
    result = solve_task(teach.pddl, compiled.problem, teach.pddl_text, "fast-downward")
    assert result.solved and result.plan == ()
