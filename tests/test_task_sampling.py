"""Sampled tasks fit their scene: the objects exist and the goal is not met yet; same seed, same task."""

from __future__ import annotations

import random

import pytest

from danli_plan.domain import load_domain
from danli_plan.sim.kitchens import generate_kitchen
from danli_plan.sim.task_sampling import sample_task
from danli_plan.tasks.families import FAMILIES, TaskError, check_goal
from danli_plan.world_io import world_from_dict


def kitchen(seed: int):
    return world_from_dict(generate_kitchen(seed, objects=(60, 130)), load_domain("teach").ontology)


def test_every_family_can_be_sampled_and_is_not_done_at_the_start():
    for family in FAMILIES:
        task = next(t for t in (_try(seed, family) for seed in range(6)) if t is not None)
        world = kitchen(task[1])
        status = check_goal(task[0], world)
        assert task[0].name == family and not status.success and status.satisfied < status.total


def _try(seed: int, family: str):
    try:
        return sample_task(kitchen(seed), random.Random(seed), [family]), seed
    except TaskError:
        return None


def test_same_seed_same_task():
    world = kitchen(1)
    assert sample_task(world, random.Random(5)) == sample_task(world, random.Random(5))


def test_unknown_family_has_a_hint():
    with pytest.raises(TaskError, match="did you mean `Salad`"):
        sample_task(kitchen(0), random.Random(0), ["Salat"])
