"""Spatial relations from 3D boxes: an object is in or on the smallest receptacle whose box holds its
bottom and its centre on the floor plane, among the receptacle classes the ontology lets it be placed in
(for a class the ontology gives none, a fixture such as an appliance, among the classes the ontology's
`placement.mounts` stands it on, when its whole footprint lies on theirs: a faucet stands on nothing, so it
does not fill the basin's one slot). What a closed container holds lies below its top. What none holds so rests on
the highest open top a little under its seen bottom (its lower part hidden)."""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np

from danli_plan.ontology import Ontology

SIDE_MARGIN = 0.05
"""Metres the object's centre may lie outside the receptacle's footprint (boxes are estimates)."""
ON_MARGIN = 0.1
"""Metres the object's bottom may lie above the receptacle's top and still stand on it."""
HIDDEN_BOTTOM = 0.25
"""Metres the object's seen bottom may lie above the top of what is under it when nothing holds it nearer: its lower
part was hidden (a bottle behind a shelf's lip, a spray bottle's foot eroded from its mask), and a thing rests on what
is under it, the highest such top (not in what closes on its contents: its top is a lid)."""
FLOOR_REACH = 0.15
"""A receptacle whose seen bottom is this low (metres above the floor) reaches the floor: an egg on a fridge's
bottom shelf lies below the lowest part of the fridge the frames showed."""


@dataclass(frozen=True, eq=False)
class Box:
    """An instance's axis-aligned box, for the relation tests."""

    id: str
    class_name: str
    lo: np.ndarray
    hi: np.ndarray


class Holders:
    """What the ontology says of class pairs, as arrays over its classes (one code per class, and one more for
    a class it does not know): which may hold which (rows built when first asked), and how far above its top
    an item's bottom may be."""

    def __init__(self, ontology: Ontology) -> None:
        self.ontology = ontology
        self.code = {name: k for k, name in enumerate(ontology.classes)}
        placement = ontology.placement
        self.closes = np.array([name in placement.holds_inside and ontology.affords(name, "openable")
                                for name in ontology.classes] + [False])
        """Whether a class closes on its contents (a drawer, the fridge): nothing rests on its top."""
        self.margin = np.where(self.closes, 0.0, ON_MARGIN)
        """How high an item's bottom may be above a holder's top: a little, except in what closes on its
        contents (a knife on the counter is not in the drawer below it)."""
        self._rows: dict[str, np.ndarray] = {}

    def codes(self, class_names: Iterable[str]) -> np.ndarray:
        unknown = len(self.code)
        return np.array([self.code.get(c, unknown) for c in class_names], dtype=np.int64)

    def row(self, class_name: str) -> np.ndarray:
        """Per class code, whether it may hold the class: its compatible receptacles, else those the ontology
        mounts it on."""
        row = self._rows.get(class_name)
        if row is None:
            holders = self.ontology.classes[class_name].receptacles or frozenset(
                r for c, r in self.ontology.placement.mounts if c == class_name)
            row = np.array([name in holders for name in self.ontology.classes] + [False], dtype=bool)
            self._rows[class_name] = row
        return row


class Boxes:
    """Many boxes at once, so that the parents of many items are one vectorised test against all of them."""

    def __init__(self, ids: Sequence[str], class_names: Sequence[str], lo: np.ndarray, hi: np.ndarray, ontology: Ontology,
                 holders: Holders | None = None) -> None:
        """The boxes with these ids and classes, corners `lo` and `hi` (n, 3)."""
        self.ontology = ontology
        self.holders = holders if holders is not None and holders.ontology is ontology else Holders(ontology)
        self.ids, self.class_names = list(ids), list(class_names)
        self.index = {ident: k for k, ident in enumerate(self.ids)}
        self.codes = self.holders.codes(self.class_names)
        self.lo = np.asarray(lo, dtype=float).reshape(-1, 3)
        self.hi = np.asarray(hi, dtype=float).reshape(-1, 3)
        self.volume = np.prod(np.maximum(self.hi - self.lo, 0.01), axis=1)
        self.top = self.hi[:, 1] + self.holders.margin[self.codes]
        self.bottom = np.where(self.lo[:, 1] <= FLOOR_REACH, 0.0, self.lo[:, 1])
        self.open_top = ~self.holders.closes[self.codes]

    @staticmethod
    def of(boxes: Sequence[Box], ontology: Ontology, holders: Holders | None = None) -> Boxes:
        """The boxes of a list of Box."""
        return Boxes([b.id for b in boxes], [b.class_name for b in boxes], np.array([b.lo for b in boxes], dtype=float),
                     np.array([b.hi for b in boxes], dtype=float), ontology, holders)

    def parent_of(self, item: Box) -> str | None:
        """The id of the receptacle the item is in or on (the smallest that supports it), or None."""
        return self.parents_of([item])[0]

    def parents_of(self, items: Sequence[Box]) -> list[str | None]:
        """Per item, the id of the receptacle it is in or on (the smallest that supports it), or None."""
        return self._parents([i.id for i in items], [i.class_name for i in items],
                             np.array([i.lo for i in items], dtype=float).reshape(-1, 3),
                             np.array([i.hi for i in items], dtype=float).reshape(-1, 3))

    def parents_at(self, rows: Sequence[int]) -> list[str | None]:
        """parents_of the boxes at these rows (items among the boxes: no Box is built for them)."""
        return self._parents([self.ids[k] for k in rows], [self.class_names[k] for k in rows], self.lo[rows], self.hi[rows])

    def _parents(self, ids: Sequence[str], class_names: Sequence[str], lo: np.ndarray, hi: np.ndarray) -> list[str | None]:
        """parents_of items given by their ids, classes and corners (n, 3)."""
        result: list[str | None] = [None] * len(ids)
        classes = self.ontology.classes
        keep = [k for k, name in enumerate(class_names) if (cls := classes.get(name)) is not None and not cls.structural]
        if not keep or not self.ids:
            return result
        names = [class_names[k] for k in keep]
        holders = np.array([self.holders.row(name) for name in names])[:, self.codes]
        for row, k in enumerate(keep):
            own = self.index.get(ids[k])
            if own is not None:
                holders[row, own] = False
        whole = np.array([not classes[name].receptacles for name in names])
        lo, hi = lo[keep], hi[keep]
        over = self._over(lo, hi, whole)
        supported = holders & self._supports(lo, hi, over)
        unsupported = ~supported.any(axis=1)
        if unsupported.any():
            under = holders[unsupported] & self._under(lo[unsupported], hi[unsupported], over[unsupported])
            highest = np.where(under, self.hi[None, :, 1], -np.inf).max(axis=1, keepdims=True)
            supported[unsupported] = under & (self.hi[None, :, 1] == highest)
        holders = supported
        volume = np.where(holders, self.volume, np.inf)
        best = volume.argmin(axis=1)
        least = volume[np.arange(len(keep)), best]
        ties = (volume == least[:, None]).sum(axis=1) > 1
        for row in np.flatnonzero(np.isfinite(least)).tolist():
            k = int(best[row])
            if ties[row]:
                k = min(np.flatnonzero(holders[row]).tolist(), key=lambda c: (self.volume[c], self.ids[c]))
            result[keep[row]] = self.ids[k]
        return result

    def _over(self, lo: np.ndarray, hi: np.ndarray, whole: np.ndarray) -> np.ndarray:
        """(items, boxes): whether each item's floor-plane centre (its whole footprint when `whole`) lies over each
        box's footprint (items' boxes lo, hi: (n, 3))."""
        centre = (lo + hi) / 2
        low = np.where(whole[:, None], lo, centre)
        high = np.where(whole[:, None], hi, centre)
        over = np.ones((len(lo), len(self.ids)), dtype=bool)
        for a in (0, 2):
            over &= (self.lo[None, :, a] - SIDE_MARGIN <= low[:, None, a]) & (high[:, None, a] <= self.hi[None, :, a] + SIDE_MARGIN)
        return over

    def _supports(self, lo: np.ndarray, hi: np.ndarray, over: np.ndarray) -> np.ndarray:
        """(items, boxes): whether each item stands in or on each box it lies `over`: its bottom between the box's
        bottom (the floor for a box that reaches down to it) and a little above its top."""
        bottom = lo[:, None, 1]
        return (over & (self.bottom[None, :] - SIDE_MARGIN <= bottom) & (bottom <= self.top[None, :])
                & ((lo[:, None, 1] + hi[:, None, 1]) / 2 > self.bottom[None, :]))

    def _under(self, lo: np.ndarray, hi: np.ndarray, over: np.ndarray) -> np.ndarray:
        """(items, boxes): whether each box it lies `over` has an open top under the item's bottom, within
        HIDDEN_BOTTOM."""
        bottom = lo[:, None, 1]
        return over & self.open_top[None, :] & (self.top[None, :] < bottom) & (bottom <= self.hi[None, :, 1] + HIDDEN_BOTTOM)


def parent_of(item: Box, boxes: Iterable[Box], ontology: Ontology) -> str | None:
    """The id of the receptacle the item is in or on (the smallest that supports it), or None."""
    return Boxes.of(list(boxes), ontology).parent_of(item)
