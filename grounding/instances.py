"""The instance table: every object the grounding believes in, with a stable id (`Mug_0`, per-class counters
that never reuse a number), its centroid and 3D box, its voxel mask, the frames and steps that saw it, its
fused states and its parent receptacle."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

from grounding.states import StateBelief

TRIM = 0.02
"""Share of a detection's points left out at each end of each axis when bounding its box (depth noise and
stray border pixels stay out)."""
ROBUST_POINTS = 40


@dataclass(frozen=True, eq=False)
class Sighting:
    """The 3D extent of one detection in one frame."""

    lo: np.ndarray
    hi: np.ndarray
    voxels: np.ndarray
    points: int

    @property
    def centroid(self) -> np.ndarray:
        return (self.lo + self.hi) / 2


def boxes(columns: np.ndarray, pixels: Sequence[np.ndarray]) -> list[tuple[np.ndarray, np.ndarray] | None]:
    """Per detection, the box (lo, hi) of its points, or None without points: `pixels` index the frame's points
    given as (3, n) columns. With ROBUST_POINTS points or more, the TRIM share at each end of each axis is left
    out (the k-th smallest and largest values, k = int(n * TRIM)); the detections where that leaves nothing
    out, most of a frame's, are bounded in one reduction over all of them. The points of all detections are
    gathered at once, and each trimmed one sorted in place there."""
    result: list[tuple[np.ndarray, np.ndarray] | None] = [None] * len(pixels)
    shown = [k for k, p in enumerate(pixels) if len(p)]
    if not shown:
        return result
    counts = [len(pixels[k]) for k in shown]
    values = np.take(columns, np.concatenate([pixels[k] for k in shown]), axis=1)  # three times cheaper than columns[:, p]
    starts = np.cumsum([0, *counts[:-1]])
    low = np.minimum.reduceat(values, starts, axis=1)
    high = np.maximum.reduceat(values, starts, axis=1)
    trimmed, first, last = [], [], []
    for row, (start, n) in enumerate(zip(starts.tolist(), counts, strict=True)):
        trim = int(n * TRIM) if n >= ROBUST_POINTS else 0
        if trim:
            values[:, start:start + n].sort(axis=1)  # cheaper than a partition at two places
            trimmed.append(row)
            first.append(start + trim)
            last.append(start + n - 1 - trim)
    if trimmed:
        low[:, trimmed], high[:, trimmed] = values[:, first], values[:, last]
    low, high = low.T.copy(), high.T.copy()
    for row, k in enumerate(shown):
        result[k] = low[row], high[row]
    return result


NO_VOXELS = np.zeros(0, dtype=np.int64)
PARTS = 32
"""Voxel masks of sightings kept apart before they are joined (their union is taken when asked for, or at this
many: a frame adds one to each instance it shows, and joining them costs more than keeping them)."""


@dataclass
class TrackedInstance:
    """One grounded instance. Its box is the union of its sightings' boxes since it last moved; `anchor` is
    the box of the receptacle the agent put it in, until a frame shows it again."""

    id: str
    class_name: str
    lo: np.ndarray | None = None
    hi: np.ndarray | None = None
    parts: list[np.ndarray] = field(default_factory=list)
    """The voxel masks (sorted flat indices) of its sightings since it last moved, not yet joined: `voxels`."""
    frames: list[int] = field(default_factory=list)
    steps: list[int] = field(default_factory=list)
    belief: StateBelief = field(default_factory=StateBelief)
    parent: str | None = None
    anchor: tuple[np.ndarray, np.ndarray] | None = None
    carried: bool = False
    gone: bool = False
    """Replaced by its pieces (a sliced whole): kept in the table, never expected in view again."""
    misses: int = 0
    """Frames in a row that should have shown it and did not detect it."""
    votes: dict[str, int] = field(default_factory=dict)
    """Class -> the frames whose detection matched with it reported that class (its look-alikes included)."""

    @property
    def box(self) -> tuple[np.ndarray, np.ndarray] | None:
        if self.lo is not None and self.hi is not None:
            return self.lo, self.hi
        return self.anchor

    @property
    def voxels(self) -> np.ndarray:
        """Its voxel mask: the sorted flat indices of the voxels its sightings covered since it last moved."""
        self._join()
        return self.parts[0] if self.parts else NO_VOXELS

    def _join(self) -> None:
        if len(self.parts) > 1:
            self.parts = [np.unique(np.concatenate(self.parts))]

    @property
    def centroid(self) -> np.ndarray | None:
        box = self.box
        return None if box is None else (box[0] + box[1]) / 2

    def merge(self, seen: Sighting, frame: int, step: int, class_name: str | None = None) -> None:
        """Add a sighting (its detection of `class_name`, a vote for that class once per frame): OR the voxel
        masks, grow the box."""
        if self.lo is None or self.hi is None:
            self.lo, self.hi = seen.lo.copy(), seen.hi.copy()
        else:
            self.lo, self.hi = np.minimum(self.lo, seen.lo), np.maximum(self.hi, seen.hi)
        self.parts.append(seen.voxels)
        if len(self.parts) >= PARTS:
            self._join()
        self.anchor = None
        self.misses = 0
        if not self.frames or self.frames[-1] != frame:
            self.frames.append(frame)
            self.steps.append(step)
            if class_name is not None:
                self.votes[class_name] = self.votes.get(class_name, 0) + 1

    def absorb(self, twin: TrackedInstance) -> None:
        """Take over what a twin (this instance registered twice) was seen as: its box, voxels, frames and
        state evidence where this one has none."""
        if twin.lo is not None and twin.hi is not None:
            self.lo = twin.lo.copy() if self.lo is None else np.minimum(self.lo, twin.lo)
            self.hi = twin.hi.copy() if self.hi is None else np.maximum(self.hi, twin.hi)
            self.parts += twin.parts
        for class_name, count in twin.votes.items():
            self.votes[class_name] = self.votes.get(class_name, 0) + count
        self.frames = sorted(set(self.frames) | set(twin.frames))
        self.steps = sorted(set(self.steps) | set(twin.steps))
        for state, value in twin.belief.evidence.items():
            self.belief.evidence.setdefault(state, value)

    def moved(self, anchor: tuple[np.ndarray, np.ndarray] | None) -> None:
        """The agent took it (anchor None) or put it somewhere: forget where it was seen."""
        self.lo = self.hi = None
        self.parts = []
        self.anchor = anchor
        self.carried = anchor is None


class InstanceTable:
    """Instances by id, with per-class id counters."""

    def __init__(self) -> None:
        self.instances: dict[str, TrackedInstance] = {}
        self._counters: dict[str, int] = {}

    def register(self, class_name: str) -> TrackedInstance:
        n = self._counters.get(class_name, 0)
        self._counters[class_name] = n + 1
        instance = TrackedInstance(f"{class_name}_{n}", class_name)
        self.instances[instance.id] = instance
        return instance

    def remove(self, ident: str) -> None:
        self.instances.pop(ident, None)
        for other in self.instances.values():
            if other.parent == ident:
                other.parent = None

    def by_class(self, keep: Callable[[TrackedInstance], bool]) -> dict[str, list[TrackedInstance]]:
        """Class -> the instances `keep` accepts, in the table's order: one pass for all classes."""
        result: dict[str, list[TrackedInstance]] = {}
        for instance in self.instances.values():
            if keep(instance):
                result.setdefault(instance.class_name, []).append(instance)
        return result

    def __contains__(self, ident: object) -> bool:
        return ident in self.instances

    def __getitem__(self, ident: str) -> TrackedInstance:
        return self.instances[ident]
