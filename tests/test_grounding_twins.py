"""Box overlap: the pairwise intersection over union, and the all-pairs test that never misses a pair it reaches."""

from __future__ import annotations

import numpy as np

from grounding.twins import box_overlap, overlaps


def test_box_overlap_is_the_intersection_over_the_union() -> None:
    a = (np.array([0.0, 0.0, 0.0]), np.array([1.0, 1.0, 1.0]))
    b = (np.array([0.5, 0.0, 0.0]), np.array([1.5, 1.0, 1.0]))
    assert abs(box_overlap(*a, *b) - 0.5 / 1.5) < 1e-12 and box_overlap(*a, *a) == 1.0


def test_every_pair_at_or_over_the_threshold_is_reported_and_no_pair_outside_the_asked_ones() -> None:
    rng = np.random.default_rng(8)
    for _ in range(200):
        alo, blo = rng.uniform(0, 1, (3, 3)).round(1), rng.uniform(0, 1, (4, 3)).round(1)
        ahi, bhi = alo + rng.uniform(0.1, 1, (3, 3)).round(1), blo + rng.uniform(0.1, 1, (4, 3)).round(1)
        pairs = rng.random((3, 4)) < 0.5
        iou = np.array([[box_overlap(alo[i], ahi[i], blo[j], bhi[j]) for j in range(4)] for i in range(3)])
        for threshold in (0.3, 0.5):
            if (pairs & (iou >= threshold)).any():
                assert overlaps(alo, ahi, blo, bhi, pairs, threshold)
            if not (pairs & (iou >= threshold - 1e-6)).any():
                assert not overlaps(alo, ahi, blo, bhi, pairs, threshold)
