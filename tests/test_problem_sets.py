"""Generated subgoal problems (danli_plan.problem_sets): deterministic, covering, valid and solvable."""

from __future__ import annotations

import json
import re

import pytest

from danli_plan.planning import plan_subgoals
from danli_plan.problem_sets import (
    SPECIAL_PATIENTS,
    SubgoalProblem,
    generate_subgoal_problems,
    subgoal_predicates,
)
from danli_plan.subgoal import check_subgoal, parse_subgoal
from danli_plan.world_io import world_from_dict

N = 200
SAMPLE = range(0, N, 17)  # 12 problems, a fixed sample


@pytest.fixture(scope="module")
def problems() -> list[SubgoalProblem]:
    return generate_subgoal_problems(N, 0)


def test_deterministic(problems: list[SubgoalProblem]) -> None:
    assert generate_subgoal_problems(12, 0) == problems[:12]  # the first problems do not depend on n
    assert generate_subgoal_problems(8, 3) == generate_subgoal_problems(8, 3)
    assert [p.subgoals for p in generate_subgoal_problems(8, 1)] != [p.subgoals for p in problems[:8]]


def test_names_unique(problems: list[SubgoalProblem]) -> None:
    names = [p.name for p in problems]
    assert len(set(names)) == N
    assert all(re.fullmatch(r"gen-s0-\d{4}", name) for name in names)
    assert generate_subgoal_problems(1, 7)[0].name == "gen-s7-0000"


def test_every_predicate_appears(teach, problems: list[SubgoalProblem]) -> None:
    predicates = [check_subgoal(s, teach).predicate for p in problems for t in p.subgoals for s in parse_subgoal(t)]
    expected = set(subgoal_predicates(teach))
    assert expected == {"isCooked", "isClean", "isPickedUp", "isFilledWithLiquid", "isEmptied", "isSliced",
                        "simbotIsBoiled", "simbotIsFilledWithCoffee", "parentReceptacles"}
    assert set(predicates) == expected
    assert min(predicates.count(p) for p in expected) >= 10
    patients = {t.split()[0] for p in problems for t in p.subgoals}
    assert set(SPECIAL_PATIENTS) <= patients


def test_worlds_validate_and_are_copies(teach, problems: list[SubgoalProblem]) -> None:
    for problem in problems:
        assert problem.world["schema_version"] == 1 and problem.world["domain"] == "teach"
        world_from_dict(problem.world, teach.ontology, problem.name)
        assert 60 <= len(problem.world["instances"]) <= 130
    assert problems[0].world == problems[1].world and problems[0].world is not problems[1].world
    assert len({json.dumps(p.world) for p in problems}) == N // 4


def test_subgoals_fit_their_scene(teach, problems: list[SubgoalProblem]) -> None:
    ontology = teach.ontology
    for problem in problems:
        classes = {i["class"] for i in problem.world["instances"]}
        for text in problem.subgoals:
            for subgoal in parse_subgoal(text):
                subgoal = check_subgoal(subgoal, teach)
                patient = subgoal.patient
                if patient in SPECIAL_PATIENTS:
                    patient = teach.special_patients[patient][0].class_name
                else:
                    whole = teach.whole_of(patient)
                    assert patient in classes or (whole is not None and whole.whole in classes), (problem.name, text)
                if subgoal.destination is not None:
                    assert subgoal.destination in classes, (problem.name, text)
                    if subgoal.patient not in SPECIAL_PATIENTS or subgoal.patient == "Toast":
                        assert subgoal.destination in ontology.classes[patient].receptacles, (problem.name, text)
                if subgoal.predicate == "isSliced":
                    assert ontology.affords(patient, "sliceable")
                if subgoal.predicate == "simbotIsFilledWithCoffee":
                    assert patient == "Mug"


@pytest.mark.parametrize("index", list(SAMPLE))
def test_sample_is_solved_by_the_default_planner(teach, problems: list[SubgoalProblem], index: int) -> None:
    problem = problems[index]
    world = world_from_dict(problem.world, teach.ontology, problem.name)
    result, _ = plan_subgoals(teach, world, [s for t in problem.subgoals for s in parse_subgoal(t)], timeout_s=20)
    assert result.solved, (problem.name, problem.subgoals, result.status, result.message)
