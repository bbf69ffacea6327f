"""The grounded perception as the agent uses it: the memory holds the grounding's ids, actions it is told
about keep what the agent holds, clicks land in masks, an unusable frame is seeing nothing (logged)."""

from __future__ import annotations

import logging
from dataclasses import replace

import numpy as np
import pytest

from danli_plan.agent.memory import WorldMemory
from danli_plan.agent.perception import FramePerception, FrameSettings, make_perception
from danli_plan.detection import Detection, DetectionError
from danli_plan.environment import Action
from tests.helpers.sim_worlds import kitchen_sim


@pytest.fixture()
def setup(teach):
    sim = kitchen_sim(1.625, pitch=30, frame_size=(96, 96))
    # every frame: these tests call update() themselves, never refresh()
    perception = make_perception("grounded", 0, FrameSettings(noise="none", keyframe_distance=0), teach)
    memory = WorldMemory()
    return sim, perception, memory


def test_the_memory_holds_what_the_grounding_matched(setup) -> None:
    sim, perception, memory = setup
    assert isinstance(perception, FramePerception)
    seen = perception.update(memory, sim.observation(), 0)
    assert seen and set(seen) <= set(memory.instances)
    truth = sim.world().by_id
    detector = perception.detector
    for grounded, true_id in zip(perception.last.assigned, detector.truth, strict=True):
        if grounded is not None:
            assert memory.instances[grounded].class_name == truth[true_id].class_name
    mug = dict(zip(detector.truth, perception.last.assigned, strict=True))["Mug_0"]
    assert perception.sees(mug)
    y, x = perception.point_on(mug)
    assert sim.instance_at((y, x)) == "Mug_0"


def test_a_pickup_it_is_told_about_keeps_the_instance(setup) -> None:
    sim, perception, memory = setup
    perception.update(memory, sim.observation(), 0)
    mug = dict(zip(perception.detector.truth, perception.last.assigned, strict=True))["Mug_0"]
    action = Action("Pickup", point=perception.point_on(mug))
    result = sim.step(action)
    assert result.success
    perception.acted(action, result, mug)
    perception.update(memory, result.observation, 1)
    memory.picked_up(mug)
    assert mug in memory.instances and memory.world_state().agent.holding == mug
    assert not perception.sees(mug)


def test_it_keeps_the_poses_that_showed_an_instance_until_the_agent_moves_it(setup) -> None:
    sim, perception, memory = setup
    perception.update(memory, sim.observation(), 0)
    mug = dict(zip(perception.detector.truth, perception.last.assigned, strict=True))["Mug_0"]
    assert perception.seen_from(mug) == (sim.pose,)
    turned = sim.step(Action("Turn Left")).observation
    perception.update(memory, turned, 1)
    back = sim.step(Action("Turn Right")).observation
    perception.update(memory, back, 2)
    assert perception.seen_from(mug) == (sim.pose,), "a pose is kept once, the latest last; one that did not show it is not"
    action = Action("Pickup", point=perception.point_on(mug))
    result = sim.step(action)
    perception.acted(action, result, mug)
    assert result.success and perception.seen_from(mug) == ()


@pytest.mark.parametrize(("change", "words"), [
    (lambda o: replace(o, depth=np.full_like(o.depth, np.nan)), "NaN"),
    (lambda o: replace(o, depth=-o.depth), "negative depth"),
    (lambda o: replace(o, depth=None), "found none"),
    (lambda o: replace(o, segmentation=o.segmentation[:10]), "expected the depth frame's shape"),
    (lambda o: replace(o, depth=o.depth[:, :50], segmentation=o.segmentation[:, :50]), "expected the camera's image size (96, 96)"),
])
def test_an_unusable_frame_is_seeing_nothing_and_is_logged(setup, caplog, change, words) -> None:
    sim, perception, memory = setup
    with caplog.at_level(logging.WARNING, logger="grounding.perception"):
        assert perception.update(memory, change(sim.observation()), 0) == []
    assert words in caplog.text and "frame unusable, seeing nothing" in caplog.text
    assert memory.instances == {} and perception.unusable == 1
    assert perception.update(memory, sim.observation(), 1)  # and it goes on


def test_a_detection_of_an_unknown_class_is_named(setup, caplog) -> None:
    sim, perception, memory = setup

    class Wrong:
        def detect(self, observation):
            return [Detection("Mugg", np.ones(observation.depth.shape, dtype=bool))]

    perception.detector = Wrong()
    perception.tracker = None
    with caplog.at_level(logging.WARNING, logger="grounding.perception"):
        assert perception.update(memory, sim.observation(), 0) == []
    assert "unknown class `Mugg` (did you mean `Mug`?)" in caplog.text


def test_figures_against_the_truth(setup) -> None:
    sim, perception, memory = setup
    for step, name in enumerate(["Pan Right", "Pan Left", "Pan Left"], start=1):
        perception.update(memory, sim.observation(), step)
        sim.step(Action(name))
    figures = perception.figures(sim.world(), None)
    assert figures.precision == 1.0 and figures.recall == 1.0 and figures.frames == 3
    assert figures.state_accuracy == 1.0 and figures.true_seen >= 8


def test_a_detector_of_ones_own_by_class_path(teach) -> None:
    sim = kitchen_sim(1.625, pitch=30, frame_size=(64, 64))
    perception = make_perception("grounded", 4, FrameSettings(detector="tests.helpers.detectors:BlindDetector", noise="x"), teach)
    assert perception.detector.seed == 4 and perception.detector.noise == "x"
    memory = WorldMemory()
    assert perception.update(memory, sim.observation(), 0) == [] and memory.instances == {}
    assert perception.occupancy() is not None and perception.figures(sim.world(), None) is None
    with pytest.raises(DetectionError, match=r"detector `tests\.helpers\.detectors:NotADetector`: expected a class with `detect"):
        make_perception("grounded", 0, FrameSettings(detector="tests.helpers.detectors:NotADetector"), teach)


def test_switching_on_a_machine_unsettles_its_own_state_and_not_the_mug_beside_it(setup) -> None:
    sim, perception, memory = setup
    perception.update(memory, sim.observation(), 0)
    ids = dict(zip(perception.detector.truth, perception.last.assigned, strict=True))
    mug, machine = perception.grounder.table[ids["Mug_0"]], perception.grounder.table[ids["CoffeeMachine_0"]]
    for _ in range(5):
        mug.belief.add({"isDirty": 0.9})
    before = dict(mug.belief.evidence), dict(machine.belief.evidence)
    action = Action("ToggleOn", point=perception.point_on(machine.id))
    result = sim.step(action)
    assert result.success
    perception.acted(action, result, machine.id)
    assert mug.belief.evidence == before[0], "the mug is beside the machine, not in it"
    assert abs(machine.belief.evidence["isToggled"]) < abs(before[1]["isToggled"])
