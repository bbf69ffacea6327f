"""Gold subgoals: DANLI's class-level form checks against the domain; the oracle's form fixes one target."""

from __future__ import annotations

import random

from danli_plan.domain import load_domain
from danli_plan.sim.gold_subgoals import gold_steps
from danli_plan.sim.kitchens import generate_kitchen
from danli_plan.subgoal import check_subgoal, instance_class
from danli_plan.tasks.families import Task
from danli_plan.world_io import world_from_dict


def kitchen(seed: int):
    return world_from_dict(generate_kitchen(seed, objects=(60, 130)), load_domain("teach").ontology)


def test_plate_of_toast_steps_in_order(teach):
    world = kitchen(0)
    steps = gold_steps(Task("Plate Of Toast"), world, random.Random(1), teach)
    names = [str(s.subgoal) for s in steps]
    assert names[:2] == ["Bread isSliced", "BreadSliced isCooked"]
    assert names[-1] == "BreadSliced parentReceptacles Plate"
    plate = steps[-1].oracle.destination
    assert steps[-1].oracle.patient == "Toast" and instance_class(plate) == "Plate" and plate in world.by_id
    for step in steps:
        check_subgoal(step.subgoal, teach)
        check_subgoal(step.oracle, teach)


def test_put_all_in_one_uses_a_single_receptacle(teach):
    world = kitchen(3)
    task = Task("Put All X In One Y", {"X": "Fork", "preposition": "in", "Y": "Drawer"})
    steps = gold_steps(task, world, random.Random(0), teach)
    assert steps and len({s.oracle.destination for s in steps}) == 1
    assert all(s.subgoal.destination == "Drawer" and instance_class(s.oracle.patient) == "Fork" for s in steps)


def test_clean_all_has_one_step_per_dirty_member(teach):
    world = kitchen(0)
    dirty = [i for i in world.instances if i.class_name in teach.ontology.members("Dishware") and i.state("isDirty")]
    steps = gold_steps(Task("Clean All X", {"X": "Dishware"}), world, random.Random(0), teach)
    assert sorted(s.oracle.patient for s in steps) == sorted(i.id for i in dirty)
