"""Instance matching for one class in one frame, DANLI's appendix algorithm: detections of the class are
compared with the stored instances of the class that should be in view.

- as many detections as instances in view: match by minimum total centroid distance;
- more detections: match as many, and register the rest as new instances;
- fewer detections: match them, and remove the instances in view left unmatched.

The classes of a look-alike group (Cup and Mug) are matched together: a detection of one may be matched with
an instance of another whose box holds its centroid, at a cost (the detector's class is evidence, not a fact).

Two guards keep it from merging what cannot be one object: a pair whose boxes are further apart than the
gate is no match (the detection is then new, the instance is kept), and a detection left over may still
match a stored instance that was not expected in view (occluded, or at the border of the view) within the
gate before it counts as new.

A class with one detection, or with no stored instance, takes a fast path without a cost matrix solver: the
same match as the general one (a property test holds them equal), at a fraction of its cost.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.optimize import linear_sum_assignment

GATE = 0.3
"""Metres between a detection's box and an instance's box beyond which they are not one object."""
CENTRE_WEIGHT = 0.1
SIZE_GATE = 0.5
"""The gate widens by this share of an instance's largest extent (up to 1 m): an opened cabinet shows its
back wall, half a metre behind the front that was seen before."""
NO_BOX = 1e6
"""The distance to an instance without a box (never matched: its gap is infinite)."""
CLASS_COST = 0.1
"""Metres added to the distance of a detection to an instance of a look-alike class (a Cup detection and a Mug):
where both are near, the instance of the class detected wins."""


@dataclass(frozen=True)
class ClassMatch:
    """The outcome for one class: (detection, instance) index pairs, detections to register, and instances
    (in view, unmatched) to remove."""

    pairs: tuple[tuple[int, int], ...]
    new: tuple[int, ...]
    removed: tuple[int, ...]


def match_costs(seen_lo: np.ndarray, seen_hi: np.ndarray, box_lo: np.ndarray, box_hi: np.ndarray,
                largest: float | np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """(D, V) costs of detections' boxes (D, 3) against stored instances' boxes (V, 3; NaN rows: no box, never
    matched): pair_costs of every pair."""
    rows, columns = np.repeat(np.arange(len(seen_lo)), len(box_lo)), np.tile(np.arange(len(box_lo)), len(seen_lo))
    limit = None if largest is None else np.broadcast_to(np.asarray(largest, dtype=float), (len(box_lo),))[columns]
    distance, gap = pair_costs(seen_lo[rows], seen_hi[rows], box_lo[columns], box_hi[columns], limit)
    return distance.reshape(len(seen_lo), len(box_lo)), gap.reshape(len(seen_lo), len(box_lo))


def pair_costs(seen_lo: np.ndarray, seen_hi: np.ndarray, box_lo: np.ndarray, box_hi: np.ndarray,
               largest: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """(P,) costs of P pairs of a detection's box and a stored instance's box (each (P, 3); NaN rows of the
    instances': no box, never matched); a pair whose boxes together would span more than its `largest` metres
    on the floor (x or z) never matches.

    The distance runs from a detection's centroid to the instance's box (a part of an object seen at the
    border of the view has its centroid inside the object's box, not at its centre), plus a tenth of the
    distance between the centroids, so that ties go to the nearer centre. The gap is the distance between
    the boxes (0 when they touch or overlap), less SIZE_GATE of the instance's largest extent (up to 1 m).
    Only the pairs of one class are asked for: a frame's pairs are a few dozen, its full matrix a thousand.
    """
    distance = np.full(len(seen_lo), NO_BOX)
    gap = np.full(len(seen_lo), np.inf)
    having = np.flatnonzero(~np.isnan(box_lo[:, 0])) if len(box_lo) else np.zeros(0, dtype=np.int64)
    if not len(having):
        return distance, gap
    blo, bhi, slo, shi = box_lo[having], box_hi[having], seen_lo[having], seen_hi[having]
    centroid = (slo + shi) / 2
    inside = _norm(np.maximum(np.maximum(blo - centroid, centroid - bhi), 0.0))
    distance[having] = inside + CENTRE_WEIGHT * _norm(centroid - (blo + bhi) / 2)
    apart = _norm(np.maximum(np.maximum(blo - shi, slo - bhi), 0.0))
    cost = apart - SIZE_GATE * np.minimum((bhi - blo).max(axis=-1), 1.0)
    if largest is not None:
        span = (np.maximum(shi, bhi) - np.minimum(slo, blo))[:, [0, 2]].max(axis=-1)
        cost = np.where(span > largest[having], np.inf, cost)
    gap[having] = cost
    return distance, gap


def _norm(vectors: np.ndarray) -> np.ndarray:
    """np.linalg.norm of (n, 3) vectors along their last axis, to the bit (the same sum of squares), without its
    generic dispatch."""
    return np.sqrt(np.add.reduce(vectors * vectors, axis=-1))


def look_alike_costs(distance: np.ndarray, gap: np.ndarray, other: np.ndarray, seen_lo: np.ndarray, seen_hi: np.ndarray,
                     box_lo: np.ndarray, box_hi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """pair_costs' (P,) distances and gaps with the pairs whose classes differ (`other`: a detection of a
    look-alike class) costing CLASS_COST more, and no match unless the detection's centroid lies in the
    instance's box (a look-alike beside an instance is another object)."""
    centroid = (seen_lo + seen_hi) / 2
    inside = ((box_lo <= centroid) & (centroid <= box_hi)).all(axis=-1)
    return distance + np.where(other, CLASS_COST, 0.0), np.where(other & ~inside, np.inf, gap)


def match_class(distance: np.ndarray, gap: np.ndarray, in_view: np.ndarray | Sequence[bool], gate: float = GATE) -> ClassMatch:
    """Match D detections with V stored instances of one class.

    `distance` (D, V): centroid distances; `gap` (D, V): distances between their boxes (0 when they
    overlap); `in_view` (V,): which instances should be seen in this frame.
    """
    detections, stored = distance.shape
    if not stored:
        return ClassMatch((), tuple(range(detections)), ())
    if detections == 1:
        return _match_one(distance[0].tolist(), gap[0].tolist(), [bool(v) for v in in_view], gate)
    return _match_many(distance, gap, in_view, gate)


def _match_one(distance: list[float], gap: list[float], in_view: list[bool], gate: float) -> ClassMatch:
    """match_class for one detection: the nearest instance in view (the first of equals, as the solver picks),
    else the nearest hidden one, within the gate."""
    view = [v for v, shown in enumerate(in_view) if shown]
    pairs: tuple[tuple[int, int], ...] = ()
    removed: tuple[int, ...] = ()
    if view:
        best = min(view, key=distance.__getitem__)
        removed = tuple(v for v in view if v != best)
        if gap[best] <= gate:
            pairs = ((0, best),)
    if not pairs:
        hidden = [v for v, shown in enumerate(in_view) if not shown]
        if hidden:
            best = min(hidden, key=distance.__getitem__)
            if gap[best] <= gate:
                pairs = ((0, best),)
    return ClassMatch(pairs, () if pairs else (0,), removed)


def _match_many(distance: np.ndarray, gap: np.ndarray, in_view: np.ndarray | Sequence[bool], gate: float) -> ClassMatch:
    """match_class by the assignment solver (any number of detections)."""
    detections = distance.shape[0]
    shown = [bool(v) for v in in_view]
    view = [v for v, s in enumerate(shown) if s]
    assigned = _assign(distance, list(range(detections)), view)
    pairs = [(d, v) for d, v in assigned if gap[d, v] <= gate]
    # with fewer detections than instances in view, those the assignment leaves out are gone
    taken = {v for _, v in assigned}
    removed = tuple(v for v in view if v not in taken)
    matched = {d for d, _ in pairs}
    left = [d for d in range(detections) if d not in matched]
    hidden = [v for v, s in enumerate(shown) if not s]
    pairs += [(d, v) for d, v in _assign(distance, left, hidden) if gap[d, v] <= gate]
    matched = {d for d, _ in pairs}
    new = tuple(d for d in range(detections) if d not in matched)
    return ClassMatch(tuple(sorted(pairs)), new, removed)


def _assign(distance: np.ndarray, rows: list[int], columns: list[int]) -> list[tuple[int, int]]:
    """Minimum-total-distance assignment of `rows` (detections) to `columns` (instances)."""
    if not rows or not columns:
        return []
    block = distance[rows][:, columns]
    if len(rows) == 1 or len(columns) == 1:  # the first least distance, as the solver picks it (tested)
        i, j = divmod(int(np.argmin(block)), block.shape[1])
        return [(rows[i], columns[j])]
    r, c = linear_sum_assignment(block)
    return [(rows[i], columns[j]) for i, j in zip(r.tolist(), c.tolist(), strict=True)]
