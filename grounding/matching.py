"""Instance matching for one class in one frame, DANLI's appendix algorithm: detections of the class are
compared with the stored instances of the class that should be in view.

- as many detections as instances in view: match by minimum total centroid distance;
- more detections: match as many, and register the rest as new instances;
- fewer detections: match them, and remove the instances in view left unmatched.

Two guards keep it from merging what cannot be one object: a pair whose boxes are further apart than the
gate is no match (the detection is then new, the instance is kept), and a detection left over may still
match a stored instance that was not expected in view (occluded, or at the border of the view) within the
gate before it counts as new.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import linear_sum_assignment

GATE = 0.3
"""Metres between a detection's box and an instance's box beyond which they are not one object."""


@dataclass(frozen=True)
class ClassMatch:
    """The outcome for one class: (detection, instance) index pairs, detections to register, and instances
    (in view, unmatched) to remove."""

    pairs: tuple[tuple[int, int], ...]
    new: tuple[int, ...]
    removed: tuple[int, ...]


def match_class(distance: np.ndarray, gap: np.ndarray, in_view: np.ndarray, gate: float = GATE) -> ClassMatch:
    """Match D detections with V stored instances of one class.

    `distance` (D, V): centroid distances; `gap` (D, V): distances between their boxes (0 when they
    overlap); `in_view` (V,): which instances should be seen in this frame.
    """
    detections = distance.shape[0]
    view = np.flatnonzero(np.asarray(in_view, dtype=bool))
    assigned = _assign(distance, np.arange(detections), view)
    pairs = [(d, v) for d, v in assigned if gap[d, v] <= gate]
    # with fewer detections than instances in view, those the assignment leaves out are gone
    removed = tuple(int(v) for v in view if v not in {v for _, v in assigned})
    matched = {d for d, _ in pairs}
    left = np.array([d for d in range(detections) if d not in matched], dtype=np.int64)
    hidden = np.flatnonzero(~np.asarray(in_view, dtype=bool))
    pairs += [(d, v) for d, v in _assign(distance, left, hidden) if gap[d, v] <= gate]
    matched = {d for d, _ in pairs}
    new = tuple(d for d in range(detections) if d not in matched)
    return ClassMatch(tuple(sorted(pairs)), new, removed)


def _assign(distance: np.ndarray, rows: np.ndarray, columns: np.ndarray) -> list[tuple[int, int]]:
    """Minimum-total-distance assignment of `rows` (detections) to `columns` (instances)."""
    if not len(rows) or not len(columns):
        return []
    r, c = linear_sum_assignment(distance[np.ix_(rows, columns)])
    return [(int(rows[i]), int(columns[j])) for i, j in zip(r, c, strict=True)]
