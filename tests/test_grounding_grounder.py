"""The grounder on frames of a small kitchen: what the table holds against the truth, the effects of the
agent's own actions, and a property test: random detections never crash it and ids stay unique."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from danli_plan.detection import Detection, DetectionError, largest_extents, look_alikes
from danli_plan.environment import Action, Observation, Pose
from danli_plan.sim.detector import SimDetector
from grounding.camera import frame_camera
from grounding.grounder import Grounder, GroundingSettings, box_geometry
from grounding.matching import match_costs
from tests.helpers.sim_worlds import kitchen_sim


def ground(grounder: Grounder, observation: Observation, detector: SimDetector, step: int = 0):
    detections = detector.detect(observation)
    camera = frame_camera(observation, observation.depth.shape)
    return grounder.observe(observation.pose, camera, observation.depth, detections, step)


def test_a_look_at_the_counter_grounds_what_it_shows(teach) -> None:
    sim = kitchen_sim(1.625, pitch=30, frame_size=(96, 96))
    grounder, detector = Grounder(teach.ontology), SimDetector()
    result = ground(grounder, sim.observation(), detector)
    truth = sim.world().by_id
    assert len(result.new) == len(set(result.assigned) - {None})
    for grounded, true_id in zip(result.assigned, detector.truth, strict=True):
        if grounded is None:
            continue
        instance = grounder.instance(grounded)
        assert instance.class_name == truth[true_id].class_name
        assert math.dist(instance.centroid, truth[true_id].centroid) < 0.3
    mug = next(i for i, t in zip(result.assigned, detector.truth, strict=True) if t == "Mug_0")
    assert grounder.instance(mug).parents == (next(i for i, t in zip(result.assigned, detector.truth, strict=True) if t == "CounterTop_0"),)
    assert grounder.instance(mug).states == {"isDirty": True, "isFilledWithLiquid": False}


def test_the_same_objects_keep_their_ids_over_frames(teach) -> None:
    sim = kitchen_sim(1.625, pitch=30, frame_size=(96, 96))
    grounder, detector = Grounder(teach.ontology), SimDetector()
    result = ground(grounder, sim.observation(), detector)
    first = dict(zip(detector.truth, result.assigned, strict=True))
    sim.step(Action("Pan Right"))
    result = ground(grounder, sim.observation(), detector, 1)
    again = dict(zip(detector.truth, result.assigned, strict=True))
    common = [t for t in again if t in first and first[t] is not None and again[t] is not None]
    assert len(common) >= 5 and all(first[t] == again[t] for t in common)


def test_what_the_agent_picks_up_is_not_removed_and_found_again_where_it_put_it(teach) -> None:
    sim = kitchen_sim(1.625, pitch=30, frame_size=(96, 96))
    grounder, detector = Grounder(teach.ontology), SimDetector()
    before = sim.observation()
    result = ground(grounder, before, detector)
    ids = dict(zip(detector.truth, result.assigned, strict=True))
    mug, counter = ids["Mug_0"], ids["CounterTop_0"]
    assert sim.step(Action("Pickup", instance="Mug_0")).success
    grounder.picked_up(mug)
    result = ground(grounder, sim.observation(), detector, 1)
    assert mug in grounder.table and mug not in result.removed and grounder.table[mug].carried
    grounder.put(mug, counter)
    assert grounder.instance(mug).parents == (counter,)
    result = ground(grounder, before, detector, 2)  # as if it had been put back where it stood
    assert dict(zip(detector.truth, result.assigned, strict=True))["Mug_0"] == mug
    assert not grounder.table[mug].carried and grounder.table[mug].anchor is None


def _without(observation: Observation, true_id: str) -> Observation:
    """The same frame with one object gone from it: its pixels show the wall 0.3 m behind it."""
    hidden = observation.segmentation == observation.segment_ids.index(true_id)
    segmentation = np.where(hidden, -1, observation.segmentation)
    depth = np.where(hidden, observation.depth + 0.3, observation.depth).astype(np.float32)
    visible = tuple(i for i in observation.visible if i.id != true_id)
    return Observation(observation.pose, None, visible, observation.segment_ids, segmentation, depth)


def test_an_instance_in_view_that_two_frames_in_a_row_do_not_detect_is_removed(teach) -> None:
    sim = kitchen_sim(1.625, pitch=30, frame_size=(96, 96))
    grounder, detector = Grounder(teach.ontology), SimDetector()
    result = ground(grounder, sim.observation(), detector)
    machine = dict(zip(detector.truth, result.assigned, strict=True))["CoffeeMachine_0"]
    changed = _without(sim.observation(), "CoffeeMachine_0")
    assert machine not in ground(grounder, changed, detector, 1).removed and machine in grounder.table
    assert machine in ground(grounder, sim.observation(), detector, 2).assigned  # seen again: the count restarts
    assert machine not in ground(grounder, changed, detector, 3).removed
    result = ground(grounder, changed, detector, 4)
    assert machine in result.removed and machine not in grounder.table


def test_danli_s_matching_removes_an_instance_at_the_first_frame_that_misses_it(teach) -> None:
    sim = kitchen_sim(1.625, pitch=30, frame_size=(96, 96))
    grounder, detector = Grounder(teach.ontology, GroundingSettings(misses_to_remove=1)), SimDetector()
    result = ground(grounder, sim.observation(), detector)
    machine = dict(zip(detector.truth, result.assigned, strict=True))["CoffeeMachine_0"]
    result = ground(grounder, _without(sim.observation(), "CoffeeMachine_0"), detector, 1)
    assert machine in result.removed and machine not in grounder.table


def test_a_fixture_registered_twice_is_merged_into_the_one_the_agent_acted_on(teach) -> None:
    sim = kitchen_sim(1.625, pitch=30, frame_size=(96, 96))
    grounder, detector = Grounder(teach.ontology), SimDetector()
    observation = sim.observation()
    result = ground(grounder, observation, detector)
    machine = dict(zip(detector.truth, result.assigned, strict=True))["CoffeeMachine_0"]
    seen = grounder.table[machine]
    shut = grounder.table.register("Cabinet")  # a closed cabinet the frame cannot see into hides the twin from view
    shut.belief.add({"isOpen": 0.0})

    def twin() -> str:
        """The machine as if an earlier frame had registered it again, a little off."""
        other = grounder.table.register("CoffeeMachine")
        other.lo, other.hi, other.frames, other.steps, other.parent = seen.lo + 0.02, seen.hi + 0.02, [0], [0], shut.id
        return other.id

    first = twin()
    result = ground(grounder, observation, detector, 1)
    assert first in result.removed and first not in grounder.table and machine in result.assigned
    assert bool(np.all(grounder.table[machine].hi >= seen.hi))
    second = twin()
    camera = frame_camera(observation, observation.depth.shape)
    result = grounder.observe(observation.pose, camera, observation.depth, detector.detect(observation), 2, {second: {"isToggled": False}})
    assert machine in result.removed and second in result.assigned and second in grounder.table


def test_things_that_can_be_picked_up_side_by_side_are_not_merged(teach) -> None:
    sim = kitchen_sim(1.625, pitch=30, frame_size=(96, 96))
    grounder, detector = Grounder(teach.ontology), SimDetector()
    observation = sim.observation()
    result = ground(grounder, observation, detector)
    mug = grounder.table[dict(zip(detector.truth, result.assigned, strict=True))["Mug_0"]]
    shut = grounder.table.register("Cabinet")
    shut.belief.add({"isOpen": 0.0})
    other = grounder.table.register("Mug")
    other.lo, other.hi, other.frames, other.steps, other.parent = mug.lo + 0.01, mug.hi + 0.01, [0], [0], shut.id
    result = ground(grounder, observation, detector, 1)
    assert other.id in grounder.table and mug.id in result.assigned


def test_a_sliced_whole_stays_in_the_table(teach) -> None:
    sim = kitchen_sim(1.625, pitch=30, frame_size=(96, 96))
    grounder, detector = Grounder(teach.ontology), SimDetector()
    result = ground(grounder, sim.observation(), detector)
    egg = dict(zip(detector.truth, result.assigned, strict=True))["Egg_0"]
    grounder.sliced(egg)
    observation = sim.observation()
    segmentation = np.where(observation.segmentation == observation.segment_ids.index("Egg_0"), -1, observation.segmentation)
    ground(grounder, Observation(observation.pose, None, observation.visible, observation.segment_ids, segmentation,
                                 observation.depth), detector, 1)
    assert egg in grounder.table


CLASSES = ("Mug", "Cup", "Apple", "CounterTop", "Cabinet")


@settings(max_examples=60, deadline=None)
@given(st.lists(st.lists(st.tuples(st.sampled_from(CLASSES), st.integers(0, 11), st.integers(0, 11), st.integers(1, 6),
                                   st.integers(1, 6), st.floats(0.0, 1.0)), max_size=6), min_size=1, max_size=6),
       st.lists(st.floats(0.0, 6.0, allow_nan=False), min_size=144, max_size=144),
       st.sampled_from((0, 90, 180, 270)), st.sampled_from((-30, 0, 30, 60)), st.booleans())
def test_random_detections_never_crash_and_ids_stay_unique(teach, frames, depth_values, heading, pitch, alike) -> None:
    grounder = Grounder(teach.ontology, GroundingSettings(look_alikes=look_alikes(teach.folder) if alike else ()))
    depth = np.array(depth_values, dtype=np.float32).reshape(12, 12)
    seen: set[str] = set()
    for step, boxes in enumerate(frames):
        detections = []
        for cls, r, c, h, w, p in boxes:
            mask = np.zeros((12, 12), dtype=bool)
            mask[r:r + h, c:c + w] = True
            detections.append(Detection(cls, mask, 1.0, {"isDirty": p}))
        pose = Pose(1.0 + 0.25 * step, 1.0, heading, pitch)
        result = grounder.observe(pose, frame_camera(Observation(pose, None), depth.shape), depth, detections, step)
        assigned = [a for a in result.assigned if a is not None]
        assert len(assigned) == len(set(assigned))
        assert set(result.new).isdisjoint(seen)
        seen |= set(result.new)
        assert set(grounder.table.instances) <= seen
        for ident in grounder.table.instances:
            assert re.fullmatch(r"[A-Za-z]+_\d+", ident) and grounder.table[ident].class_name == ident.split("_")[0]
        assert grounder.floor is not None and grounder.floor.grid().free.shape == grounder.floor.visited.shape


def test_acting_unsettles_only_the_states_named_on_the_instances_named(teach) -> None:
    sim = kitchen_sim(1.625, pitch=30, frame_size=(96, 96))
    grounder, detector = Grounder(teach.ontology), SimDetector()
    result = ground(grounder, sim.observation(), detector)
    ids = dict(zip(detector.truth, result.assigned, strict=True))
    mug, machine = grounder.table[ids["Mug_0"]], grounder.table[ids["CoffeeMachine_0"]]
    mug.belief.add({"isDirty": 0.9, "isFilledWithLiquid": 0.1})
    before = dict(mug.belief.evidence), dict(machine.belief.evidence)
    grounder.unsettle({(mug.id, "isFilledWithLiquid"), ("Nothing_7", "isDirty")})
    assert mug.belief.evidence["isDirty"] == before[0]["isDirty"] and machine.belief.evidence == before[1]
    assert abs(mug.belief.evidence["isFilledWithLiquid"]) < abs(before[0]["isFilledWithLiquid"])


def test_a_detection_that_would_grow_a_fixture_past_its_largest_extent_is_another_instance() -> None:
    cabinet_lo, cabinet_hi = np.array([[0.0, 1.5, 0.0]]), np.array([[0.6, 2.2, 0.6]])
    beside = np.array([[0.62, 1.6, 0.1], [1.2, 2.1, 0.5]])  # lo, hi
    inside = np.array([[0.1, 1.6, 0.1], [0.5, 2.1, 0.5]])
    seen_lo, seen_hi = np.array([beside[0], inside[0]]), np.array([beside[1], inside[1]])
    _, gap = match_costs(seen_lo, seen_hi, cabinet_lo, cabinet_hi)
    assert gap[0, 0] <= 0.0 and gap[1, 0] <= 0.0  # without a largest extent the cabinet beside touches it: a match
    _, gap = match_costs(seen_lo, seen_hi, cabinet_lo, cabinet_hi, largest=1.0)
    assert gap[0, 0] == math.inf and gap[1, 0] <= 0.0
    _, gap = match_costs(seen_lo, seen_hi, cabinet_lo, cabinet_hi, largest=np.array([1.0]))  # one per instance
    assert gap[0, 0] == math.inf and gap[1, 0] <= 0.0


def test_the_largest_extents_are_read_from_the_domain(teach, tmp_path) -> None:
    assert largest_extents(teach.folder)["Cabinet"] > 0.6 and largest_extents(tmp_path) == {}
    (tmp_path / "perception.json").write_text('{"largest_extent": {"Cabinet": -1}}')
    with pytest.raises(DetectionError, match="largest_extent: expected an object of class names to positive metres"):
        largest_extents(tmp_path)


def test_box_geometry_is_the_rounded_centroid_and_size() -> None:
    centroid, size = box_geometry((0.1, 0.0, -1.0), (0.30004, 1.0, 1.5))
    assert centroid == (0.2, 0.5, 0.25) and size == (0.2, 1.0, 2.5)
