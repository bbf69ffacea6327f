"""Plan validation: costs, the failing step and literal, goals, names; cross-checked with unified-planning."""

from __future__ import annotations

import warnings

import pytest

from danli_plan.errors import PlanFileError
from danli_plan.pddl.parser import parse_domain, parse_problem
from danli_plan.pddl.syntax import Atom
from danli_plan.plan import merge_moves, parse_plan
from danli_plan.validate import Validation, validate_plan
from tests.helpers.pddl_toy import TOY_DOMAIN

DOMAIN = TOY_DOMAIN

PROBLEM = """(define (problem p1) (:domain toy)
  (:objects kitchen hall garden - room mug - cup toy1 - ball)
  (:init (at hall) (handempty) (in mug kitchen) (in toy1 hall) (dirty mug)
         (connected hall kitchen) (connected garden hall)
         (= (distance hall kitchen) 3) (= (distance kitchen hall) 4)
         (= (distance hall garden) 2) (= (distance garden hall) 2) (= (total-cost) 0))
  (:goal (and (in mug hall) (not (dirty mug)) (wet mug) (not (lit kitchen))))
  (:metric minimize (total-cost)))
"""

VALID = """(goto hall kitchen)
(toggle kitchen)
(wash kitchen)
(toggle kitchen)
(pickup mug kitchen)
(goto kitchen hall)
(drop mug hall)
"""
VALID_COST = 3 + 2.5 + 1 + 4 + 1

INVALID = {
    "precondition": "(goto hall kitchen)\n(goto kitchen garden)\n",
    "goal": "(goto hall kitchen)\n(pickup mug kitchen)\n(goto kitchen hall)\n(drop mug hall)\n",
    "light left on": "(goto hall kitchen)\n(toggle kitchen)\n(wash kitchen)\n(pickup mug kitchen)\n"
                     "(goto kitchen hall)\n(drop mug hall)\n",
}


@pytest.fixture(scope="module")
def domain():
    return parse_domain(DOMAIN, "toy.pddl")


@pytest.fixture(scope="module")
def problem(domain):
    return parse_problem(PROBLEM, domain, "p1.pddl")


def check(domain, problem, text: str) -> Validation:
    return validate_plan(domain, problem, parse_plan(text))


def test_valid_plan_and_its_cost(domain, problem) -> None:
    verdict = check(domain, problem, VALID)
    assert verdict.valid
    assert verdict.cost == VALID_COST
    assert verdict.failed_step is None and verdict.reason == ""
    assert Atom("in", ("mug", "hall")) in verdict.final_state
    assert Atom("wet", ("mug",)) in verdict.final_state and Atom("dirty", ("mug",)) not in verdict.final_state


def test_names_are_case_insensitive(domain, problem) -> None:
    verdict = check(domain, problem, VALID.upper())
    assert verdict.valid and verdict.cost == VALID_COST
    assert check(domain, problem, VALID.replace("(goto hall kitchen)", "(GoTo Hall KITCHEN)")).valid


def test_failing_precondition_names_the_step_and_the_grounded_literal(domain, problem) -> None:
    verdict = check(domain, problem, INVALID["precondition"])
    assert not verdict.valid
    assert verdict.failed_step == 1  # 0-based index of the second step
    assert verdict.cost == 3.0  # the cost of the steps before it
    assert verdict.reason == "step 2 (goto kitchen garden): precondition " \
        "(or (connected kitchen garden) (connected garden kitchen)) does not hold"


def test_failing_negative_precondition_and_equality(domain, problem) -> None:
    verdict = check(domain, problem, "(goto hall hall)")
    assert verdict.failed_step == 0
    assert verdict.reason == "step 1 (goto hall hall): precondition (not (= hall hall)) does not hold"
    verdict = check(domain, problem, "(pickup toy1 hall)\n(pickup mug hall)\n")
    assert verdict.failed_step == 1 and verdict.cost == 1.0
    assert verdict.reason == "step 2 (pickup mug hall): precondition (in mug hall) does not hold"


def test_failing_step_keeps_the_spelling_of_the_plan(domain, problem) -> None:
    verdict = check(domain, problem, "(PICKUP Mug Kitchen)")
    assert verdict.reason == "step 1 (PICKUP Mug Kitchen): precondition (at kitchen) does not hold"


def test_failing_existential_precondition(domain, problem) -> None:
    verdict = check(domain, problem, "(wash hall)")
    assert verdict.reason == "step 1 (wash hall): precondition (exists (?c - cup) (in ?c hall)) does not hold"


def test_goal_not_reached(domain, problem) -> None:
    verdict = check(domain, problem, INVALID["goal"])
    assert not verdict.valid
    assert verdict.failed_step is None
    assert verdict.cost == 3 + 1 + 4 + 1
    assert verdict.reason == "the goal is not reached: (not (dirty mug)) does not hold"
    assert Atom("in", ("mug", "hall")) in verdict.final_state


def test_goal_not_reached_because_of_a_conditional_effect(domain, problem) -> None:
    verdict = check(domain, problem, INVALID["light left on"])
    assert verdict.reason == "the goal is not reached: (not (lit kitchen)) does not hold"


def test_empty_plan(domain, problem) -> None:
    verdict = validate_plan(domain, problem, ())
    assert not verdict.valid and verdict.cost == 0.0
    assert verdict.reason == "the goal is not reached: (in mug hall) does not hold"
    assert verdict.final_state == problem.init


def test_object_of_the_wrong_type_is_an_invalid_plan(domain, problem) -> None:
    verdict = check(domain, problem, "(goto hall mug)")
    assert not verdict.valid and verdict.failed_step == 0
    assert verdict.reason == "step 1 (goto hall mug): `mug` is a cup, expected a room for ?to"


def test_unknown_action_is_a_plan_file_error(domain, problem) -> None:
    with pytest.raises(PlanFileError) as info:
        check(domain, problem, "(goto hall kitchen)\n(pick-up mug kitchen)\n")
    assert str(info.value) == "step 2: unknown action `pick-up` (did you mean `pickup`?)"


def test_unknown_object_is_a_plan_file_error(domain, problem) -> None:
    with pytest.raises(PlanFileError) as info:
        check(domain, problem, "(goto hall kitchn)")
    assert str(info.value) == "step 1: unknown object `kitchn` (did you mean `kitchen`?)"


def test_wrong_number_of_arguments_is_a_plan_file_error(domain, problem) -> None:
    with pytest.raises(PlanFileError) as info:
        check(domain, problem, "(goto hall)")
    assert str(info.value) == "step 1: `goto` takes 2 argument(s), found 1"


def test_merged_moves_validate_with_a_different_cost(domain, problem) -> None:
    detour = parse_plan("(goto hall garden)\n(goto garden hall)\n(goto hall kitchen)\n(wash kitchen)\n"
                        "(pickup mug kitchen)\n(goto kitchen hall)\n(drop mug hall)\n")
    before = validate_plan(domain, problem, detour)
    assert before.valid and before.cost == 2 + 2 + 3 + 2.5 + 1 + 4 + 1
    merged = merge_moves(detour, "goto")
    assert [str(s) for s in merged[:2]] == ["(goto hall kitchen)", "(wash kitchen)"]
    after = validate_plan(domain, problem, merged)
    assert after.valid and after.cost == before.cost - 4


# --- cross-check with unified-planning -------------------------------------------------------------


@pytest.fixture(scope="module")
def up_problem():
    pytest.importorskip("unified_planning")
    from unified_planning.io import PDDLReader
    from unified_planning.shortcuts import get_environment

    get_environment().credits_stream = None
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        reader = PDDLReader()
        return reader, reader.parse_problem_string(DOMAIN, PROBLEM)


def _up_validate(up_problem, text: str):
    reader, problem = up_problem
    from unified_planning.shortcuts import PlanValidator

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        plan = reader.parse_plan_string(problem, text)
        with PlanValidator(name="sequential_plan_validator") as validator:
            return validator.validate(problem, plan)


@pytest.mark.filterwarnings("ignore")
def test_valid_plan_is_valid_for_unified_planning_too(domain, problem, up_problem) -> None:
    from unified_planning.engines import ValidationResultStatus

    ours = check(domain, problem, VALID)
    theirs = _up_validate(up_problem, VALID)
    assert ours.valid
    assert theirs.status == ValidationResultStatus.VALID
    (their_cost,) = theirs.metric_evaluations.values()
    assert float(their_cost) == ours.cost == VALID_COST


@pytest.mark.filterwarnings("ignore")
@pytest.mark.parametrize("case", sorted(INVALID))
def test_invalid_plan_is_invalid_for_unified_planning_too(domain, problem, up_problem, case: str) -> None:
    from unified_planning.engines import FailedValidationReason, ValidationResultStatus

    ours = check(domain, problem, INVALID[case])
    theirs = _up_validate(up_problem, INVALID[case])
    assert not ours.valid
    assert theirs.status == ValidationResultStatus.INVALID
    if ours.failed_step is None:
        assert theirs.reason == FailedValidationReason.UNSATISFIED_GOALS
    else:
        assert theirs.reason == FailedValidationReason.INAPPLICABLE_ACTION
        step = parse_plan(INVALID[case])[ours.failed_step]  # both stop at the same step
        assert str(theirs.inapplicable_action) == f"{step.action}({', '.join(step.args)})"
