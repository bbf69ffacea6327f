"""How much axis-aligned boxes overlap (intersection over union): two boxes of one fixture class that mostly
overlap are one instance registered twice (a cabinet whose door swung open). `overlaps` tests every pair of
a frame at once, so that the exact pairwise test runs only where some pair comes near the threshold."""

from __future__ import annotations

import numpy as np

SLACK = 1e-9
"""How far below the threshold `overlaps` still reports a pair: its vectorised arithmetic may round
differently from box_overlap's."""


def box_overlap(alo: np.ndarray, ahi: np.ndarray, blo: np.ndarray, bhi: np.ndarray) -> float:
    """Intersection over union of two axis-aligned boxes (extents of at least 1 cm)."""
    inter = float(np.prod(np.maximum(np.minimum(ahi, bhi) - np.maximum(alo, blo), 0.0)))
    union = float(np.prod(np.maximum(ahi - alo, 0.01)) + np.prod(np.maximum(bhi - blo, 0.01))) - inter
    return inter / union if union > 0 else 0.0


def overlaps(alo: np.ndarray, ahi: np.ndarray, blo: np.ndarray, bhi: np.ndarray, pairs: np.ndarray, threshold: float) -> bool:
    """Whether any of the (n, m) `pairs` of boxes a (n, 3) and b (m, 3) may overlap by `threshold` or more."""
    if not pairs.any():
        return False
    inter = np.prod(np.maximum(np.minimum(ahi[:, None], bhi[None]) - np.maximum(alo[:, None], blo[None]), 0.0), axis=-1)
    union = np.prod(np.maximum(ahi - alo, 0.01), axis=-1)[:, None] + np.prod(np.maximum(bhi - blo, 0.01), axis=-1)[None] - inter
    iou = np.divide(inter, union, out=np.zeros_like(inter), where=union > 0)
    return bool((pairs & (iou >= threshold - SLACK)).any())
