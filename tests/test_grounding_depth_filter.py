"""Edge-preserving depth smoothing (grounding.depth_filter): noise shrinks, edges and missing readings stay."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from danli_plan.environment import Action
from danli_plan.sim.detector import SimDetector
from danli_plan.sim.detector_noise import DetectorNoise
from grounding.camera import frame_camera
from grounding.depth_filter import NOISE_FLOOR, depth_error, labels_at, median, smooth_depth, smoothing_radius
from grounding.grounder import Grounder, GroundingSettings
from tests.helpers.sim_worlds import kitchen_sim


def _two_surfaces() -> tuple[np.ndarray, np.ndarray]:
    """A wall 3 m away with an object 2 m away in front of it (label 0), and a row without readings."""
    depth = np.full((40, 40), 3.0, dtype=np.float32)
    depth[10:30, 10:30] = 2.0
    depth[0] = 0.0
    labels = np.full(depth.shape, -1, dtype=np.int32)
    labels[10:30, 10:30] = 0
    return depth, labels


def test_smoothing_divides_an_independent_error_by_about_the_window_s_root() -> None:
    depth, labels = _two_surfaces()
    noisy = depth * (1 + np.random.default_rng(0).normal(0, 0.02, depth.shape)).astype(np.float32)
    smoothed = smooth_depth(noisy, labels, 2)
    inner = (slice(14, 26), slice(14, 26))
    assert np.std(noisy[inner] / 2 - 1) > 0.015
    assert np.std(smoothed[inner] / 2 - 1) < 0.006


def test_readings_of_another_mask_or_surface_are_never_mixed_in() -> None:
    depth, labels = _two_surfaces()
    smoothed = smooth_depth(depth, labels, 2)
    np.testing.assert_array_equal(smoothed, depth)
    same_label = labels.copy()
    same_label[:] = 0  # one label: the depth step alone keeps the surfaces apart
    np.testing.assert_array_equal(smooth_depth(depth, same_label, 2), depth)


def test_missing_readings_stay_missing_and_no_reading_goes_missing() -> None:
    depth, labels = _two_surfaces()
    noisy = depth * (1 + np.random.default_rng(1).normal(0, 0.02, depth.shape)).astype(np.float32)
    smoothed = smooth_depth(noisy, labels, 2)
    assert (smoothed[0] == 0).all()
    assert (smoothed[1:] > 0).all()


def test_the_error_is_read_from_the_frame_and_sizes_the_window() -> None:
    depth, labels = _two_surfaces()
    ramp = depth * np.linspace(1.0, 1.3, depth.shape[1], dtype=np.float32)[None, :]  # an evenly sloped surface
    assert depth_error(ramp, labels) < 1e-4
    for error in (0.005, 0.02, 0.04):
        noisy = ramp * (1 + np.random.default_rng(2).normal(0, error, depth.shape)).astype(np.float32)
        assert abs(depth_error(noisy, labels) - error) < 0.25 * error
    assert smoothing_radius(0.0) == 0 and smoothing_radius(NOISE_FLOOR) == 0
    assert smoothing_radius(0.02) == 2 and smoothing_radius(0.04) == 4 and smoothing_radius(1.0) == 4
    assert depth_error(np.zeros((8, 8), dtype=np.float32), np.full((8, 8), -1)) == 0.0


def test_radius_zero_gives_the_depth_as_it_comes() -> None:
    depth, labels = _two_surfaces()
    assert smooth_depth(depth, labels, radius=0) is depth


def test_labels_are_the_last_mask_covering_each_pixel() -> None:
    a = np.zeros((3, 3), dtype=bool)
    a[0] = True
    b = np.zeros((3, 3), dtype=bool)
    b[:, 0] = True
    labels = labels_at([np.flatnonzero(a), np.flatnonzero(b)], (3, 3))
    np.testing.assert_array_equal(labels, [[1, 0, 0], [1, -1, -1], [1, -1, -1]])


@settings(max_examples=60, deadline=None)
@given(st.lists(arrays(np.bool_, (5, 7)), max_size=6))
def test_labels_at_the_masks_pixels_are_the_masks_labels(masks) -> None:
    expected = np.full((5, 7), -1, dtype=np.int32)
    for k, mask in enumerate(masks):
        expected[mask] = k
    np.testing.assert_array_equal(labels_at([np.flatnonzero(m) for m in masks], (5, 7)), expected)


@settings(max_examples=60, deadline=None)
@given(arrays(np.float32, (9, 11), elements=st.sampled_from([0.0, 0.5, 1.0, 1.03125, 2.0, 4.5])),
       arrays(np.int32, (9, 11), elements=st.integers(-1, 2)), st.integers(0, 4))
def test_a_smoothed_reading_lies_within_the_readings_of_its_label(depth, labels, radius) -> None:
    smoothed = smooth_depth(depth, labels, radius)
    assert smoothed.shape == depth.shape
    assert ((smoothed == 0) == (depth == 0)).all()
    for label in np.unique(labels).tolist():
        there = (labels == label) & (depth > 0)
        if there.any():
            assert smoothed[there].min() >= depth[there].min() - 1e-5
            assert smoothed[there].max() <= depth[there].max() + 1e-5


def _grounded_boxes(teach, smoothing: int) -> dict[str, float]:
    """Per true instance grounded from a look and a pan with 2% depth error, the volume of its box."""
    sim = kitchen_sim(1.625, pitch=30, frame_size=(96, 96))
    grounder = Grounder(teach.ontology, GroundingSettings(depth_smoothing=smoothing))
    detector = SimDetector(DetectorNoise(depth=0.02, seed=4))
    volumes: dict[str, float] = {}
    for step, action in enumerate((None, "Pan Right")):
        if action is not None:
            sim.step(Action(action))
        observation = sim.observation()
        depth = detector.depth(observation)
        result = grounder.observe(observation.pose, frame_camera(observation, depth.shape), depth,
                                  detector.detect(observation), step)
        for true_id, grounded in zip(detector.truth, result.assigned, strict=True):
            box = grounder.table[grounded].box if grounded in grounder.table else None
            if box is not None:
                volumes[true_id] = float(np.prod(box[1] - box[0]))
    return volumes


def test_smoothed_depth_grounds_tighter_boxes_than_noisy_depth(teach) -> None:
    smoothed, raw = _grounded_boxes(teach, 2), _grounded_boxes(teach, 0)
    common = sorted(set(smoothed) & set(raw))
    assert len(common) >= 5
    assert sum(smoothed[t] for t in common) < 0.8 * sum(raw[t] for t in common)


@settings(max_examples=200, deadline=None)
@given(st.lists(st.floats(0.0, 10.0), min_size=1, max_size=40))
def test_median_is_numpys_to_the_bit(values) -> None:
    assert median(np.array(values)) == float(np.median(np.array(values)))
