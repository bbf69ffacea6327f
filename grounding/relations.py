"""Spatial relations from 3D boxes: an object is in or on the smallest receptacle whose box holds its
bottom and its centre on the floor plane, among the receptacle classes the ontology lets it be placed in
(for a class the ontology gives none, a fixture such as an appliance, among the classes the ontology's
`placement.mounts` stands it on, when its whole footprint lies on theirs: a faucet stands on nothing, so it
does not fill the basin's one slot). What a closed container holds lies below its top."""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np

from danli_plan.ontology import Ontology

SIDE_MARGIN = 0.05
"""Metres the object's centre may lie outside the receptacle's footprint (boxes are estimates)."""
ON_MARGIN = 0.1
"""Metres the object's bottom may lie above the receptacle's top and still stand on it."""


@dataclass(frozen=True, eq=False)
class Box:
    """An instance's axis-aligned box, for the relation tests."""

    id: str
    class_name: str
    lo: np.ndarray
    hi: np.ndarray


class Boxes:
    """Many boxes at once, so that an item's parent is one vectorised test against all of them."""

    def __init__(self, boxes: Sequence[Box], ontology: Ontology) -> None:
        self.boxes, self.ontology = list(boxes), ontology
        self.ids = np.array([b.id for b in self.boxes], dtype=object)
        self.lo = np.array([b.lo for b in self.boxes], dtype=float).reshape(-1, 3)
        self.hi = np.array([b.hi for b in self.boxes], dtype=float).reshape(-1, 3)
        self.volume = np.prod(np.maximum(self.hi - self.lo, 0.01), axis=1)
        placement = ontology.placement
        self.top = self.hi[:, 1] + np.array([0.0 if b.class_name in placement.holds_inside and ontology.affords(b.class_name, "openable")
                                             else ON_MARGIN for b in self.boxes])
        """How high an item's bottom may be: a little above the top, except in what closes on its contents (a
        knife on the counter is not in the drawer below it)."""
        self._eligible: dict[str, np.ndarray] = {}

    def parent_of(self, item: Box) -> str | None:
        """The id of the receptacle the item is in or on (the smallest that supports it), or None."""
        cls = self.ontology.classes.get(item.class_name)
        if cls is None or cls.structural or not self.boxes:
            return None
        holders = self._holders(item.class_name) & (self.ids != item.id) & self._supports(item, whole=not cls.receptacles)
        if not holders.any():
            return None
        candidates = np.flatnonzero(holders)
        best = min(candidates.tolist(), key=lambda k: (self.volume[k], self.ids[k]))
        return str(self.ids[best])

    def _holders(self, class_name: str) -> np.ndarray:
        """Which boxes may hold the class: its compatible receptacles, else those the ontology mounts it on."""
        eligible = self._eligible.get(class_name)
        if eligible is None:
            holders = self.ontology.classes[class_name].receptacles or frozenset(
                r for c, r in self.ontology.placement.mounts if c == class_name)
            eligible = np.array([b.class_name in holders for b in self.boxes], dtype=bool)
            self._eligible[class_name] = eligible
        return eligible

    def _supports(self, item: Box, whole: bool) -> np.ndarray:
        """Per box, whether the item stands in or on it: its floor-plane centre (its whole footprint when
        `whole`) over the box's footprint, its bottom between the box's bottom and a little above its top."""
        centre = (item.lo + item.hi) / 2
        lo, hi = (item.lo, item.hi) if whole else (centre, centre)
        over = np.ones(len(self.boxes), dtype=bool)
        for a in (0, 2):
            over &= (self.lo[:, a] - SIDE_MARGIN <= lo[a]) & (hi[a] <= self.hi[:, a] + SIDE_MARGIN)
        bottom = item.lo[1]
        return (over & (self.lo[:, 1] - SIDE_MARGIN <= bottom) & (bottom <= self.top)
                & (centre[1] > self.lo[:, 1]))


def parent_of(item: Box, boxes: Iterable[Box], ontology: Ontology) -> str | None:
    """The id of the receptacle the item is in or on (the smallest that supports it), or None."""
    return Boxes(list(boxes), ontology).parent_of(item)
