"""Images of an episode stored once each: a PNG is kept under the digest of its bytes, so that frames and
maps that repeat from step to step (a failed action, a map nothing changed on) cost nothing more."""

from __future__ import annotations

import hashlib

import numpy as np

from danli_plan.sim.png import png_bytes


def downsample(image: np.ndarray, max_side: int) -> np.ndarray:
    """Every k-th pixel, with the smallest k that makes neither side longer than `max_side`."""
    stride = max(1, -(-max(image.shape[:2]) // max_side))
    return image[::stride, ::stride]


class ImageStore:
    """PNG images by id; `add` returns the id of an equal image when there is one."""

    def __init__(self) -> None:
        self.images: dict[str, bytes] = {}

    def add(self, rgb: np.ndarray) -> str:
        data = png_bytes(rgb)
        ident = hashlib.sha1(data).hexdigest()[:12]
        self.images.setdefault(ident, data)
        return ident
