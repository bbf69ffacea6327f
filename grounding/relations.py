"""Spatial relations from 3D boxes: an object is in or on the smallest receptacle whose box holds its
bottom and its centre on the floor plane, among the receptacle classes the ontology lets it be placed in
(for a class the ontology gives none, such as an appliance, among the receptacles that are not pickupable,
when its whole footprint lies on theirs)."""

from __future__ import annotations

from collections.abc import Iterable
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

    @property
    def volume(self) -> float:
        return float(np.prod(np.maximum(self.hi - self.lo, 0.01)))


def supports(receptacle: Box, item: Box, whole: bool = False) -> bool:
    """Whether the item stands in or on the receptacle: its floor-plane centre (its whole footprint when
    `whole`) over the receptacle's footprint, its bottom between the receptacle's bottom and a little above
    its top."""
    centre = (item.lo + item.hi) / 2
    lo, hi = (item.lo, item.hi) if whole else (centre, centre)
    over = all(receptacle.lo[a] - SIDE_MARGIN <= lo[a] and hi[a] <= receptacle.hi[a] + SIDE_MARGIN for a in (0, 2))
    bottom = item.lo[1]
    return over and receptacle.lo[1] - SIDE_MARGIN <= bottom <= receptacle.hi[1] + ON_MARGIN and centre[1] > receptacle.lo[1]


def parent_of(item: Box, boxes: Iterable[Box], ontology: Ontology) -> str | None:
    """The id of the receptacle the item is in or on (the smallest that supports it), or None."""
    cls = ontology.classes.get(item.class_name)
    if cls is None or cls.structural:
        return None
    if cls.receptacles:
        holders = [b for b in boxes if b.id != item.id and b.class_name in cls.receptacles and supports(b, item)]
    else:
        holders = [b for b in boxes if b.id != item.id and _furniture(b.class_name, ontology) and supports(b, item, whole=True)]
    return min(holders, key=lambda b: (b.volume, b.id)).id if holders else None


def _furniture(class_name: str, ontology: Ontology) -> bool:
    cls = ontology.classes.get(class_name)
    return cls is not None and "receptacle" in cls.affordances and "pickupable" not in cls.affordances
