"""Whether the agent's own instance table leaves a line of sight from its camera to an instance: nothing solid
in between (a fixture's box, not a container seen into, not the instance's own containers or contents), to its
centroid or to its point nearest the camera. The navigator prefers viewpoints with one: a knife in an open
drawer under the countertop is hidden by the countertop's edge from close above, a bowl on the table by the
chair before it."""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from danli_plan.camera import Camera
from danli_plan.environment import Pose
from danli_plan.ontology import Ontology
from danli_plan.world import Instance, ancestors

SLACK = 0.03
"""Blockers shrink by this much on each side, so that grazing an edge does not hide a thing."""


class Sightlines:
    """The lines of sight to one instance from any pose, against the solid boxes of the table."""

    def __init__(self, instances: Mapping[str, Instance], ontology: Ontology, camera: Camera, target: Instance,
                 held: str | None = None, open_blocks: bool = False) -> None:
        """`open_blocks`: open containers hide what is behind them too (frames show their far walls: an open
        microwave beside a potato hides it), not only closed ones (the simulator's visibility test)."""
        self.camera = camera
        related = _related(instances, target.id)
        blockers = [i for i in instances.values() if i.id not in related and i.id != held and i.centroid is not None
                    and _solid(i, instances, ontology, open_blocks)]
        boxes = [_box(i) for i in blockers]
        lo = np.array([b[0] for b in boxes if b is not None], dtype=float).reshape(-1, 3)
        hi = np.array([b[1] for b in boxes if b is not None], dtype=float).reshape(-1, 3)
        shrink = np.minimum(SLACK, (hi - lo) * 0.4)
        self.lo, self.hi = lo + shrink, hi - shrink
        self.hole_lo, self.hole_hi = np.full((len(lo), 2), np.inf), np.full((len(lo), 2), -np.inf)
        for k, blocker in enumerate(blockers):
            for ancestor in (instances[a] for a in related if a in instances and a != target.id):
                hole = _box(ancestor)
                if hole is not None and (ancestor.class_name, blocker.class_name) in ontology.placement.set_into:
                    self.hole_lo[k], self.hole_hi[k] = hole[0][[0, 2]], hole[1][[0, 2]]
        self.target = _box(target)
        self._clear: dict[Pose, bool] = {}
        """Pose -> `clear`'s answer: a route asks again of the viewpoints it tried within a shorter reach."""

    def clear(self, pose: Pose) -> bool:
        """Whether some point of the target (its centroid, its point nearest the camera) is in the line of sight."""
        known = self._clear.get(pose)
        if known is None:
            known = self._clear[pose] = self._sees(pose)
        return known

    def _sees(self, pose: Pose) -> bool:
        if self.target is None or not len(self.lo):
            return True
        origin = self.camera.origin(pose)
        lo, hi = self.target
        centre = (lo + hi) / 2
        inset = np.minimum(0.02, (hi - lo) / 4)
        nearest = np.clip(origin, lo + inset, hi - inset)
        return any(not self._crossed(origin, point) for point in (centre, nearest))

    def _crossed(self, origin: np.ndarray, point: np.ndarray) -> bool:
        """Whether the segment from the camera to the point passes through a blocker (the slab test), but for one
        entered above a container of the target set into it (the sink's hole in the countertop)."""
        d = point - origin
        d = np.where(np.abs(d) < 1e-12, 1e-12, d)
        a = (self.lo - origin) / d
        b = (self.hi - origin) / d
        near = np.minimum(a, b).max(axis=1)
        far = np.maximum(a, b).min(axis=1)
        entry = (origin + np.clip(near, 0.0, 1.0)[:, None] * d)[:, [0, 2]]
        through_hole = ((entry >= self.hole_lo) & (entry <= self.hole_hi)).all(axis=1)
        return bool(((far >= near) & (near < 1.0 - 1e-6) & (far > 1e-6) & ~through_hole).any())


def _box(instance: Instance) -> tuple[np.ndarray, np.ndarray] | None:
    if instance.centroid is None or instance.size is None:
        return None
    centre, half = np.array(instance.centroid, dtype=float), np.array(instance.size, dtype=float) / 2
    return centre - half, centre + half


def _solid(instance: Instance, instances: Mapping[str, Instance], ontology: Ontology, open_blocks: bool = False) -> bool:
    """A fixture seen at, not into: not pickupable, not structural, and not an open container unless
    `open_blocks` (nor one without a door that holds something)."""
    cls = ontology.classes.get(instance.class_name)
    if cls is None or cls.structural or "pickupable" in cls.affordances or instance.size is None:
        return False
    if instance.class_name not in ontology.placement.holds_inside:
        return True
    if "openable" in cls.affordances:
        return open_blocks or not instance.states.get("isOpen", False)
    return not any(instance.id in other.parents for other in instances.values())


def _related(instances: Mapping[str, Instance], ident: str) -> set[str]:
    """The instance, its containers (all the way up) and its contents (all the way down)."""
    return {ident, *_ancestors(instances, ident), *(i for i in instances if ident in _ancestors(instances, i))}


def _ancestors(instances: Mapping[str, Instance], ident: str) -> list[str]:
    """The instance's containers, nearest first (its first parent, that one's first parent, ...)."""
    return [a for a in ancestors(ident, lambda i: instances[i].parents[:1] if i in instances else ()) if a != ident]
