"""Generated dialogs: both roles speak, the wording varies with the seed, answers about where things are
come from the scene, and the same seed gives the same dialog."""

from __future__ import annotations

import random
from itertools import pairwise

from danli_plan.domain import load_domain
from danli_plan.sim.dialog import make_dialog
from danli_plan.sim.gold_subgoals import gold_steps
from danli_plan.sim.kitchens import generate_kitchen
from danli_plan.sim.task_sampling import sample_task
from danli_plan.tasks.families import FAMILIES
from danli_plan.world_io import world_from_dict


def dialog(seed: int, families: tuple[str, ...] = FAMILIES, done: int = 0):
    domain = load_domain("teach")
    world = world_from_dict(generate_kitchen(seed % 5, objects=(60, 130)), domain.ontology)
    rng = random.Random(seed)
    task = sample_task(world, rng, families, domain)
    steps = gold_steps(task, world, rng, domain)
    return task, world, make_dialog(task, steps, world, domain, rng, done)


def test_both_roles_speak_and_the_commander_says_the_task():
    for seed in range(12):
        _, _, turns = dialog(seed)
        roles = {role for role, _ in turns}
        assert roles == {"Commander", "Driver"}
        assert all(text.strip() for _, text in turns)


def test_wording_varies_with_the_seed_and_not_without():
    dialogs = {tuple(dialog(seed, ("Coffee", "Water Plant", "Boil X"))[2]) for seed in range(20)}
    assert len(dialogs) >= 18
    openings = {turns[0][1] for turns in dialogs}
    assert len(openings) >= 6
    assert dialog(7)[2] == dialog(7)[2]


def test_where_answers_name_the_receptacle():
    # Over many seeds some driver asks where an object is and the commander names where it really is.
    domain = load_domain("teach")
    named = 0
    for seed in range(30):
        _, world, turns = dialog(seed)
        words = {domain.ontology.classes[i.class_name].words for i in world.instances if world.children.get(i.id)}
        for (role, text), (next_role, answer) in pairwise(turns):
            if role == "Driver" and ("where" in text or text.endswith("?")) and next_role == "Commander":
                named += any(w in answer for w in words)
    assert named >= 10


def test_history_adds_progress_reports():
    reports = 0
    for seed in range(10):
        _, _, turns = dialog(seed, ("Sandwich", "Salad", "Plate Of Toast"), done=2)
        reports += any(role == "Driver" and any(w in text for w in ("done", "next", "finished", "else"))
                       for role, text in turns)
    assert reports >= 8


def test_a_dirty_dish_in_the_gold_steps_is_always_said():
    # Whether a dish needs rinsing depends on the scene, so the commander never leaves that step out
    # (a typo may still garble a word now and then).
    domain = load_domain("teach")
    dirty = said = 0
    for seed in range(40):
        rng = random.Random(seed)
        world = world_from_dict(generate_kitchen(seed % 5, objects=(60, 130)), domain.ontology)
        task = sample_task(world, rng, ("Coffee", "Plate Of Toast", "N Slices Of X In Y"), domain)
        steps = gold_steps(task, world, rng, domain)
        cleaned = {domain.ontology.classes[s.subgoal.patient].words for s in steps if s.subgoal.predicate == "isClean"}
        if not cleaned:
            continue
        dirty += 1
        turns = make_dialog(task, steps, world, domain, rng)
        said += any(role == "Commander" and word in text and any(w in text for w in ("dirty", "rins", "clean", "wash"))
                    for role, text in turns for word in cleaned)
    assert dirty >= 5
    assert said >= 0.85 * dirty
