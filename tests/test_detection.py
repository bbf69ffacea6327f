"""The detector boundary: bad frames and bad detections are DetectionErrors that say what was wrong."""

from __future__ import annotations

import numpy as np
import pytest

from danli_plan.detection import (
    Detection,
    DetectionError,
    check_detections,
    check_frame,
)


def test_a_good_depth_frame_comes_back_as_float32() -> None:
    depth = check_frame(np.ones((4, 5), dtype=np.float64))
    assert depth.dtype == np.float32 and depth.shape == (4, 5)


@pytest.mark.parametrize(("depth", "words"), [
    (None, "found none"),
    (np.ones((2, 2, 3)), "2-D array"),
    (np.array([[1.0, np.nan]]), "NaN"),
    (np.array([[1.0, -0.5]]), "negative depth -0.5 m at row 0, column 1"),
])
def test_bad_depth_frames_are_named(depth: object, words: str) -> None:
    with pytest.raises(DetectionError, match=words):
        check_frame(depth)


def mask(shape: tuple[int, int] = (4, 4)) -> np.ndarray:
    m = np.zeros(shape, dtype=bool)
    m[1:3, 1:3] = True
    return m


def test_good_detections_pass(teach) -> None:
    check_detections([Detection("Mug", mask(), 0.9, {"isDirty": 0.2})], (4, 4), teach.ontology)


@pytest.mark.parametrize(("detection", "words"), [
    (Detection("Mugg", mask()), "unknown class `Mugg` \\(did you mean `Mug`\\?\\)"),
    (Detection("Mug", mask((3, 4))), "mask: expected a boolean array of the frame's shape \\(4, 4\\), found bool \\(3, 4\\)"),
    (Detection("Mug", mask().astype(np.uint8)), "mask: .* found uint8 \\(4, 4\\)"),
    (Detection("Mug", mask(), 1.5), "score: expected a probability"),
    (Detection("Mug", mask(), 1.0, {"isDirtyy": 0.5}), "states: unknown state `isDirtyy` \\(did you mean `isDirty`\\?\\)"),
    (Detection("Mug", mask(), 1.0, {"isDirty": 2.0}), "states.isDirty: expected a probability"),
])
def test_bad_detections_are_named(teach, detection: Detection, words: str) -> None:
    with pytest.raises(DetectionError, match=f"detection 0 \\(Mugg?\\): {words}"):
        check_detections([detection], (4, 4), teach.ontology)
