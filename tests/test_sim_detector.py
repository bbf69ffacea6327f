"""The built-in detector: the simulator's segmentation as detections without ids, and its noise model."""

from __future__ import annotations

import numpy as np
import pytest

from danli_plan.detection import Detector, LabelledDetector
from danli_plan.environment import Observation, Pose
from danli_plan.sim.detector import SimDetector, _interior
from danli_plan.sim.detector_noise import (
    PRESETS,
    DetectorNoise,
    NoiseError,
    parse_noise,
)
from tests.helpers.sim_worlds import kitchen_sim


@pytest.fixture(scope="module")
def observation():
    return kitchen_sim(1.625, pitch=30, frame_size=(96, 96)).observation()


def test_without_noise_each_segment_is_one_detection_with_its_class_and_true_states(observation) -> None:
    detector = SimDetector()
    assert isinstance(detector, Detector) and isinstance(detector, LabelledDetector)
    detections = detector.detect(observation)
    labels = set(np.unique(observation.segmentation[observation.segmentation >= 0]).tolist())
    assert len(detections) == len(labels) == len(detector.truth)
    visible = {i.id: i for i in observation.visible}
    for detection, true_id in zip(detections, detector.truth, strict=True):
        assert np.array_equal(detection.mask, observation.segmentation == observation.segment_ids.index(true_id))
        if true_id in visible:
            assert detection.class_name == visible[true_id].class_name
            assert detection.states == {s: float(v) for s, v in visible[true_id].states.items() if s != "isPickedUp"}
    assert not any(hasattr(d, "id") for d in detections)


def test_small_masks_are_missed(observation) -> None:
    detections = SimDetector(DetectorNoise(min_pixels=100)).detect(observation)
    assert detections and all(d.area >= 100 for d in detections)
    assert len(detections) < len(SimDetector().detect(observation))


def test_erosion_shrinks_masks_inside_themselves(observation) -> None:
    exact = SimDetector()
    detections = exact.detect(observation)
    full = dict(zip(exact.truth, detections, strict=True))
    eroded = SimDetector(DetectorNoise(erode=1.0))
    for detection, true_id in zip(eroded.detect(observation), eroded.truth, strict=True):
        whole = full[true_id].mask
        assert not (detection.mask & ~whole).any() and detection.area <= whole.sum()
        if whole.sum() > 30:
            assert detection.area < whole.sum()


def test_confusions_report_a_look_alike(teach, observation) -> None:
    noise = parse_noise("none,confusion=1", teach.folder)
    detector = SimDetector(noise)
    detections = detector.detect(observation)
    classes = dict(zip(detector.truth, (d.class_name for d in detections), strict=True))
    assert classes["Mug_0"] == "Cup" and classes["Cup_0"] == "Mug"
    assert classes["CounterTop_0"] == "CounterTop"  # no look-alike


def test_state_scores_follow_the_accuracy(observation) -> None:
    detector = SimDetector(DetectorNoise(state_accuracy=0.0, seed=1))
    visible = {i.id: i for i in observation.visible}
    for detection, true_id in zip(detector.detect(observation), detector.truth, strict=True):
        for state, score in detection.states.items():
            assert (score >= 0.5) != visible[true_id].states[state]


def test_depth_noise_is_seeded_and_keeps_missing_readings(observation) -> None:
    one = SimDetector(DetectorNoise(depth=0.05, seed=3)).depth(observation)
    two = SimDetector(DetectorNoise(depth=0.05, seed=3)).depth(observation)
    assert one is not None and two is not None and np.array_equal(one, two)
    assert not np.array_equal(one, observation.depth) and (one > 0).all()


def test_depth_noise_is_a_normal_relative_error_per_reading() -> None:
    depth = np.array([[0.0, 1e-4, 1.0], [2.5, 4.0, 9.0]], dtype=np.float32)
    noisy = SimDetector(DetectorNoise(depth=0.3, seed=8)).depth(Observation(Pose(0.0, 0.0), None, depth=depth))
    error = np.random.default_rng(8).normal(0.0, 0.3, depth.shape)
    assert noisy is not None and noisy.dtype == np.float32
    assert np.array_equal(noisy, np.where(depth > 0, np.maximum(depth * (1.0 + error), 1e-3), 0.0).astype(np.float32))


def test_uniform_scores_are_those_of_the_generators_uniform() -> None:
    detector = SimDetector(DetectorNoise(seed=4))
    drawn = [detector._uniform(0.6, 0.99) for _ in range(50)]
    rng = np.random.default_rng(4)
    assert drawn == [float(rng.uniform(0.6, 0.99)) for _ in range(50)]


def test_parse_noise_presets_and_settings(teach) -> None:
    assert parse_noise("none") == PRESETS["none"]
    noise = parse_noise("danli,confusion=0.2,seed=4", teach.folder, seed=9)
    assert noise.confusion == 0.2 and noise.seed == 4 and noise.per_state and noise.accuracies["isDirty"] < 1
    assert parse_noise("default", seed=9).seed == 9
    assert "Cup" in parse_noise("default", teach.folder).look_alikes("Mug")


@pytest.mark.parametrize(("text", "words"), [
    ("nosie", "unknown preset `nosie`; known: none, default, danli \\(did you mean `none`\\?\\)"),
    ("default,depht=0.1", "found `depht=0.1` \\(did you mean `depth`\\?\\)"),
    ("default,depth=lots", "depth: expected a float, found `lots`"),
    ("default,miss=2", "miss: expected a value in \\[0, 1\\], found 2"),
])
def test_bad_noise_settings_are_named(text: str, words: str) -> None:
    with pytest.raises(NoiseError, match=words):
        parse_noise(text)


def test_erosion_keeps_the_pixels_whose_four_neighbours_share_their_label() -> None:
    rng = np.random.default_rng(5)
    segmentation = rng.integers(-1, 3, (9, 11)).repeat(2, axis=0).repeat(2, axis=1)  # blobs of 2 x 2 and more
    inner = _interior(segmentation)
    for label in range(-1, 3):
        mask = segmentation == label
        padded = np.pad(mask, 1)
        expected = (mask & padded[:-2, 1:-1] & padded[2:, 1:-1] & padded[1:-1, :-2] & padded[1:-1, 2:])
        expected[0, :] = expected[-1, :] = expected[:, 0] = expected[:, -1] = False
        assert np.array_equal(mask & inner, expected)
