"""The PDDL writer: formulas and problems as text, and the parse -> write -> parse round trip."""

from __future__ import annotations

import pytest

from danli_plan.pddl import writer
from danli_plan.pddl.parser import parse_domain, parse_problem
from danli_plan.pddl.syntax import TRUE, And, Atom, Equals, Imply, Not, Or, Problem, Quantified
from tests.helpers.pddl_toy import TOY_DOMAIN

DOMAIN = TOY_DOMAIN

PROBLEM = """(define (problem p1) (:domain toy)
  (:objects Kitchen hall - room mug cup2 - cup toy1 - ball thing)
  (:init (at hall) (handempty) (in mug kitchen) (in toy1 hall) (dirty mug) (connected hall kitchen)
         (connected kitchen sink)
         (= (distance hall kitchen) 3) (= (distance kitchen hall) 4.25) (= (distance kitchen sink) 1e-3)
         (= (total-cost) 0))
  (:goal (and (in mug hall) (not (dirty mug)) (or (wet mug) (= hall kitchen))
              (imply (dirty cup2) (wet cup2))
              (forall (?c - cup) (exists (?r - room) (in ?c ?r)))))
  (:metric minimize (total-cost)))
"""


@pytest.fixture(scope="module")
def domain():
    return parse_domain(DOMAIN, "toy.pddl")


@pytest.fixture(scope="module")
def problem(domain) -> Problem:
    return parse_problem(PROBLEM, domain, "p1.pddl")


@pytest.mark.parametrize("f, text", [
    (Atom("handempty", ()), "(handempty)"),
    (Atom("in", ("mug", "?r")), "(in mug ?r)"),
    (Not(Atom("p", ("a",))), "(not (p a))"),
    (TRUE, "(and)"),
    (And((Atom("p", ()), Atom("q", ()))), "(and (p) (q))"),
    (Or((Atom("p", ()), Not(Atom("q", ())))), "(or (p) (not (q)))"),
    (Imply(Atom("p", ()), Atom("q", ())), "(imply (p) (q))"),
    (Equals("?x", "mug"), "(= ?x mug)"),
    (Quantified("forall", (("?x", "cup"), ("?y", "cup"), ("?r", "room")), Atom("in", ("?x", "?r"))),
     "(forall (?x ?y - cup ?r - room) (in ?x ?r))"),
    (Quantified("exists", (("?x", "object"),), Atom("p", ("?x",))), "(exists (?x - object) (p ?x))"),
])
def test_formula(f, text: str) -> None:
    assert writer.formula(f) == text


def test_typed_groups_consecutive_names_of_one_type() -> None:
    assert writer.typed((("a", "t"), ("b", "t"), ("c", "u"), ("d", "t"))) == "a b - t c - u d - t"
    assert writer.typed(()) == ""


def test_problem_text_is_sorted_and_complete(problem: Problem) -> None:
    text = writer.problem(problem)
    assert text.startswith("(define (problem p1) (:domain toy)\n")
    assert text.endswith(")\n")
    assert " (:objects toy1 - ball cup2 mug - cup thing - object hall kitchen - room)\n" in text
    lines = text.splitlines()
    init = lines[lines.index(" (:init") + 1:lines.index(" )")]
    facts = [line for line in init if not line.startswith("  (=")]
    assert facts == sorted(facts) and "  (at hall)" in facts and "  (in mug kitchen)" in facts
    assert "  (= (distance hall kitchen) 3)" in init
    assert "  (= (distance kitchen hall) 4.25)" in init
    assert "  (= (distance kitchen sink) 0.001)" in init
    assert " (:metric minimize (total-cost))" in lines


def test_equal_problems_give_equal_text(domain) -> None:
    shuffled = PROBLEM.replace("(at hall) (handempty)", "(handempty) (at hall)").replace("Kitchen hall - room", "hall Kitchen - room")
    assert writer.problem(parse_problem(shuffled, domain)) == writer.problem(parse_problem(PROBLEM, domain))


def test_round_trip_gives_an_equal_problem(domain, problem: Problem) -> None:
    again = parse_problem(writer.problem(problem), domain, "<written>")
    assert again == problem
    assert writer.problem(again) == writer.problem(problem)


def test_round_trip_without_a_metric_or_numbers(domain) -> None:
    p = parse_problem("(define (problem q) (:domain toy) (:objects h - room) (:init (at h)) (:goal (at sink)))", domain)
    text = writer.problem(p)
    assert ":metric" not in text and "(=" not in text
    assert parse_problem(text, domain) == p


def test_round_trip_of_an_empty_goal(domain) -> None:
    p = parse_problem("(define (problem q) (:domain toy))", domain)
    assert " (:goal (and))" in writer.problem(p).splitlines()
    assert parse_problem(writer.problem(p), domain) == p


def test_total_cost_is_initialised_once() -> None:
    p = Problem("q", "toy", {"h": "room"}, frozenset(), {Atom("total-cost", ()): 0.0}, TRUE, "total-cost")
    assert writer.problem(p).count("(= (total-cost) 0)") == 1


def test_round_trip_of_a_metric_without_an_initial_total_cost(domain) -> None:
    p = parse_problem("(define (problem q) (:domain toy) (:objects h - room) (:init (at h))"
                      " (:metric minimize (total-cost)))", domain)
    assert parse_problem(writer.problem(p), domain) == p
