"""An Observation whose frames (segmentation and depth) are rendered the first time something reads them:
most frames are never read (a grounded walk's frames between keyframes, grounding.keyframes; the oracle's
frames between clicks), and rendering a frame is the larger part of the simulator's cost of a step. The
render call is bound to the scene's boxes and the pose at the time of the step, so a frame read later shows
what it would have shown then. Its `visible` instances (the oracle perception's input, the built-in
detector's labels) are likewise found when first read: a perception from frames reads them only with the
frames it grounds; the simulator settles them before its world's geometry changes (`settle`)."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from danli_plan.environment import Observation
from danli_plan.world import Instance

Frames = Callable[[], tuple[np.ndarray, np.ndarray]]
"""Renders (segmentation, depth) of one step's view."""
Sights = Callable[[], tuple[Instance, ...]]
"""Finds the instances in one step's view."""


class RenderedObservation(Observation):
    """An Observation whose `segmentation` and `depth` come from `frames`, and whose `visible` comes from
    `sights`, when first read (then kept)."""

    _segmentation: np.ndarray | None
    _depth: np.ndarray | None
    _visible: tuple[Instance, ...]

    def __init__(self, *args: Any, frames: Frames | None = None, sights: Sights | None = None, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self._frames, self._sights = frames, sights

    @property
    def visible(self) -> tuple[Instance, ...]:
        self.settle()
        return self._visible

    @visible.setter
    def visible(self, value: tuple[Instance, ...]) -> None:
        self._sights, self._visible = None, value

    @property
    def settled(self) -> bool:
        """Whether its visible instances are found."""
        return getattr(self, "_sights", None) is None

    def settle(self) -> None:
        """Find the visible instances now if they were not read yet (the world they depend on is about to change)."""
        sights = getattr(self, "_sights", None)
        if sights is not None:
            self._sights = None
            self._visible = sights()

    def _render(self) -> None:
        if self._frames is not None:
            frames, self._frames = self._frames, None
            self._segmentation, self._depth = frames()

    @property
    def segmentation(self) -> np.ndarray | None:
        self._render()
        return self._segmentation

    @segmentation.setter
    def segmentation(self, value: np.ndarray | None) -> None:
        self._segmentation = value

    @property
    def depth(self) -> np.ndarray | None:
        self._render()
        return self._depth

    @depth.setter
    def depth(self, value: np.ndarray | None) -> None:
        self._depth = value
