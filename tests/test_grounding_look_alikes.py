"""Look-alike classes (Cup/Mug) in the grounding: a confused detection is matched with the instance it shows,
and an instance takes the class most of its frames detected."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from danli_plan.detection import look_alikes
from danli_plan.environment import Observation
from danli_plan.sim.detector import SimDetector
from grounding.camera import frame_camera
from grounding.grounder import Grounder, GroundingSettings
from grounding.matching import CLASS_COST, look_alike_costs, pair_costs
from tests.helpers.sim_worlds import kitchen_sim


def _ground(grounder: Grounder, observation: Observation, step: int, confused: str | None = None, into: str = "Cup"):
    """Ground the frame with the detection of true instance `confused` reported as class `into`; the result and
    the grounded id of each true instance."""
    detector = SimDetector()
    detections = detector.detect(observation)
    detections = [replace(d, class_name=into) if t == confused else d for d, t in zip(detections, detector.truth, strict=True)]
    result = grounder.observe(observation.pose, frame_camera(observation, observation.depth.shape), observation.depth,
                              detections, step)
    return result, dict(zip(detector.truth, result.assigned, strict=True))


def _grounder(teach) -> Grounder:
    return Grounder(teach.ontology, GroundingSettings(look_alikes=look_alikes(teach.folder)))


def test_a_confused_frame_of_an_instance_matches_it_and_neither_registers_nor_removes(teach) -> None:
    observation = kitchen_sim(1.625, pitch=30, frame_size=(96, 96)).observation()
    grounder = _grounder(teach)
    _, ids = _ground(grounder, observation, 0)
    mug, known = ids["Mug_0"], set(grounder.table.instances)
    result, again = _ground(grounder, observation, 1, confused="Mug_0")
    assert again["Mug_0"] == mug and not result.new and not result.removed and set(grounder.table.instances) == known
    assert grounder.table[mug].class_name == "Mug" and grounder.table[mug].votes == {"Mug": 1, "Cup": 1}


def test_an_instance_first_seen_as_a_look_alike_takes_the_class_most_frames_detected(teach) -> None:
    observation = kitchen_sim(1.625, pitch=30, frame_size=(96, 96)).observation()
    grounder = _grounder(teach)
    _, ids = _ground(grounder, observation, 0, confused="Mug_0")
    cup = ids["Mug_0"]
    assert grounder.table[cup].class_name == "Cup"
    result, ids = _ground(grounder, observation, 1)
    assert ids["Mug_0"] == cup and not result.removed  # one frame each: the class stays
    result, ids = _ground(grounder, observation, 2)
    mug = ids["Mug_0"]
    assert grounder.table[mug].class_name == "Mug" and cup in result.removed and mug in result.new
    assert cup not in grounder.table and grounder.table[mug].votes == {"Cup": 1, "Mug": 2}
    assert grounder.table[mug].parent == ids["CounterTop_0"]


def test_without_look_alike_groups_a_confused_frame_registers_another_instance(teach) -> None:
    observation = kitchen_sim(1.625, pitch=30, frame_size=(96, 96)).observation()
    grounder = Grounder(teach.ontology)
    _ground(grounder, observation, 0)
    result, ids = _ground(grounder, observation, 1, confused="Mug_0")
    assert grounder.table[ids["Mug_0"]].class_name == "Cup" and ids["Mug_0"] in result.new


def test_a_look_alike_pair_costs_more_and_matches_only_inside_the_instance_s_box() -> None:
    lo, hi = np.array([[0.0, 0.0, 0.0], [0.0, 0.0, 0.0]]), np.array([[0.2, 0.2, 0.2], [0.2, 0.2, 0.2]])
    seen_lo = np.array([[0.05, 0.05, 0.05], [0.25, 0.05, 0.05]])  # centroid inside the box, beside it
    seen_hi = seen_lo + 0.1
    distance, gap = pair_costs(seen_lo, seen_hi, lo, hi)
    same = np.array([False, False])
    np.testing.assert_array_equal(look_alike_costs(distance, gap, same, seen_lo, seen_hi, lo, hi)[0], distance)
    other = np.array([True, True])
    costly, gated = look_alike_costs(distance, gap, other, seen_lo, seen_hi, lo, hi)
    np.testing.assert_allclose(costly, distance + CLASS_COST)
    assert gated[0] == gap[0] and gap[1] < np.inf and gated[1] == np.inf
