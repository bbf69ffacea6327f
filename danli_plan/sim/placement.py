"""Boxes and free spots: the one box type (`Body`) of the scene builders and the simulator, and the placement
engine that finds where an object fits in or on a receptacle.

The engine has two searches over the same boxes. Scene builders (`SceneBuilder.place`) draw seeded spots, so
a seed gives a varied but fixed scene; the simulator's Place (`resting_spot`) takes the lowest lattice point
nearest the receptacle's centre, stacking on what is already there, so an action always lands in the same
spot. How a receptacle holds its contents (inside, on top, hanging) comes from the ontology's `placement`.
"""

from __future__ import annotations

import random
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from danli_plan.errors import DanliError
from danli_plan.ontology import Ontology
from danli_plan.world import ancestors

Vec = tuple[float, float, float]

# Approximate object sizes (x, y, z) in metres.
SIZES: dict[str, Vec] = {
    "Apple": (0.09, 0.09, 0.09), "Bottle": (0.07, 0.28, 0.07), "Bowl": (0.18, 0.08, 0.18),
    "Bread": (0.28, 0.12, 0.14), "ButterKnife": (0.02, 0.02, 0.2), "Candle": (0.07, 0.1, 0.07),
    "CellPhone": (0.07, 0.01, 0.14), "Cloth": (0.22, 0.02, 0.22), "CreditCard": (0.05, 0.005, 0.085),
    "Cup": (0.08, 0.11, 0.08), "DishSponge": (0.1, 0.04, 0.07), "Egg": (0.045, 0.06, 0.045),
    "Fork": (0.025, 0.02, 0.19), "Kettle": (0.2, 0.25, 0.18), "KeyChain": (0.05, 0.02, 0.08),
    "Knife": (0.03, 0.02, 0.3), "Ladle": (0.08, 0.06, 0.3), "Lettuce": (0.18, 0.16, 0.18),
    "Mug": (0.12, 0.1, 0.09), "Newspaper": (0.3, 0.01, 0.4), "Pan": (0.28, 0.07, 0.45),
    "PaperTowelRoll": (0.12, 0.27, 0.12), "Pen": (0.015, 0.015, 0.14), "Pencil": (0.01, 0.01, 0.18),
    "PepperShaker": (0.05, 0.1, 0.05), "Plate": (0.25, 0.03, 0.25), "Pot": (0.3, 0.18, 0.3),
    "Potato": (0.1, 0.07, 0.07), "SaltShaker": (0.05, 0.1, 0.05), "SoapBottle": (0.08, 0.2, 0.08),
    "Spatula": (0.08, 0.04, 0.32), "Spoon": (0.04, 0.02, 0.18), "SprayBottle": (0.1, 0.26, 0.08),
    "Statue": (0.1, 0.22, 0.1), "TissueBox": (0.24, 0.1, 0.12), "Tomato": (0.08, 0.07, 0.08),
    "Vase": (0.12, 0.26, 0.12), "Watch": (0.04, 0.01, 0.04), "WateringCan": (0.3, 0.24, 0.14),
    "WineBottle": (0.08, 0.32, 0.08), "Book": (0.16, 0.03, 0.23),
}
SPOT_STEP = 0.05  # resting spots are searched on a 5 cm lattice over the receptacle, centre first
STACK_HEIGHT = 0.35  # how far above a receptacle's surface things may pile up


class SceneError(DanliError):
    """The scene breaks a rule (compatibility, geometry, counts) or cannot be built; the message says which."""


class NoRoom(SceneError):
    """A receptacle has no free spot left for an object."""


def vec(values: Iterable[float]) -> Vec:
    x, y, z = (float(v) for v in values)
    return (x, y, z)


@dataclass
class Body:
    """One instance with its box: `lo` and `hi` are the box corners (None without a position)."""

    id: str
    cls: str
    states: dict[str, bool] = field(default_factory=dict)
    parents: list[str] = field(default_factory=list)
    lo: Vec | None = None
    hi: Vec | None = None
    observed: bool = True

    @classmethod
    def at(cls, ident: str, class_name: str, centroid: Vec, size: Vec, states: dict[str, bool] | None = None,
           parents: Sequence[str] = (), observed: bool = True) -> Body:
        """A body whose box has the given centre and size."""
        (x, y, z), (sx, sy, sz) = centroid, size
        return cls(ident, class_name, dict(states or {}), list(parents), (x - sx / 2, y - sy / 2, z - sz / 2),
                   (x + sx / 2, y + sy / 2, z + sz / 2), observed)

    @property
    def box(self) -> tuple[Vec, Vec]:
        assert self.lo is not None and self.hi is not None, f"{self.id} has no position"
        return self.lo, self.hi

    @property
    def size(self) -> Vec:
        lo, hi = self.box
        return (hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2])

    @property
    def centroid(self) -> Vec:
        lo, hi = self.box
        return ((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2)

    def state(self, name: str) -> bool:
        return bool(self.states.get(name, False))

    def to_json(self) -> dict[str, Any]:
        """The world-state entry (docs/world-state.md), positions to the millimetre."""
        entry: dict[str, Any] = {"id": self.id, "class": self.cls}
        if not self.observed:
            entry["observed"] = False
        if self.states:
            entry["states"] = dict(sorted(self.states.items()))
        if self.parents:
            entry["parents"] = list(self.parents)
        entry["centroid"] = [round(v, 3) for v in self.centroid]
        entry["size"] = [round(v, 3) for v in self.size]
        return entry


def overlap(alo: Vec, ahi: Vec, blo: Vec, bhi: Vec, eps: float = 1e-6) -> bool:
    """Whether two boxes intersect by more than `eps` along every axis."""
    return (alo[0] < bhi[0] - eps and blo[0] < ahi[0] - eps and alo[1] < bhi[1] - eps and blo[1] < ahi[1] - eps
            and alo[2] < bhi[2] - eps and blo[2] < ahi[2] - eps)


class SceneBuilder:
    """Bodies being laid out for a generated scene: per-class ids, compatibility checks, seeded free spots."""

    def __init__(self, ontology: Ontology, rng: random.Random) -> None:
        self.ontology = ontology
        self.rng = rng
        self.bodies: dict[str, Body] = {}
        self.counters: dict[str, int] = {}

    # -- building -------------------------------------------------------------------------
    def affords(self, cls: str, affordance: str) -> bool:
        return affordance in self.ontology.classes[cls].affordances

    def receptacles(self, cls: str) -> frozenset[str]:
        return self.ontology.classes[cls].receptacles

    def default_states(self, cls: str, states: dict[str, bool] | None) -> dict[str, bool]:
        return {**self.ontology.default_states(cls), **(states or {})}

    def new_id(self, cls: str) -> str:
        if cls not in self.ontology.classes:
            raise SceneError(f"class `{cls}` is not in the ontology")
        n = self.counters.get(cls, 0)
        self.counters[cls] = n + 1
        return f"{cls}_{n}"

    def add(self, cls: str, centroid: Sequence[float], size: Sequence[float],
            states: dict[str, bool] | None = None, parent: str | None = None) -> str:
        """Add an instance at a given box; with `parent`, the placement is checked for compatibility."""
        if parent is not None:
            self.check_compatible(cls, self.bodies[parent].cls)
        ident = self.new_id(cls)
        self.bodies[ident] = Body.at(ident, cls, vec(centroid), vec(size), self.default_states(cls, states),
                                     [parent] if parent else [])
        return ident

    def check_compatible(self, cls: str, receptacle_cls: str) -> None:
        """Fail unless the ontology allows it (its `placement.mounts`, for objects that cannot be picked up)."""
        if not self.affords(receptacle_cls, "receptacle"):
            raise SceneError(f"cannot place {cls} in {receptacle_cls}: {receptacle_cls} is not a receptacle in the ontology")
        if self.affords(cls, "pickupable"):
            allowed = self.receptacles(cls)
            if receptacle_cls not in allowed:
                raise SceneError(f"cannot place {cls} in {receptacle_cls}: the ontology allows only "
                                 f"{', '.join(sorted(allowed)) or 'no receptacle at all'}")
        elif (cls, receptacle_cls) not in self.ontology.placement.mounts:
            raise SceneError(f"cannot place {cls} in {receptacle_cls}: {cls} cannot be picked up and the pair is not "
                             "in the ontology's placement.mounts")

    def place(self, cls: str, parent: str, states: dict[str, bool] | None = None,
              size: Sequence[float] | None = None, center: bool = False) -> str:
        """Put a new `cls` in/on `parent` at a free, seeded spot (or its centre); fails if none fits."""
        receptacle = self.bodies[parent]
        self.check_compatible(cls, receptacle.cls)
        dims = vec(size) if size is not None else SIZES[cls]
        spot = self.seeded_spot(receptacle, dims, center)
        if spot is None:
            raise NoRoom(f"no free spot for a {cls} {dims} in {parent}")
        centroid, dims = spot
        ident = self.new_id(cls)
        self.bodies[ident] = Body.at(ident, cls, centroid, dims, self.default_states(cls, states), [parent])
        return ident

    # -- seeded free spots ----------------------------------------------------------------
    def on_top(self, cls: str) -> bool:
        """Whether things stand on top of the class; the builder lays out inner levels in all others."""
        return cls in self.ontology.placement.holds_on_top

    def levels(self, receptacle: Body, height: float) -> list[tuple[float, float]]:
        """(bottom, top) of the slabs where an object of `height` may rest in/on the receptacle."""
        (_, lo, _), (_, hi, _) = receptacle.box
        if self.on_top(receptacle.cls):
            return [(hi, hi + height)]
        inner_lo, inner_hi = lo + 0.02, hi - 0.02
        n = max(1, int((inner_hi - inner_lo) // 0.3))
        step = (inner_hi - inner_lo) / n
        return [(inner_lo + k * step, inner_lo + (k + 1) * step) for k in range(n) if step >= height]

    def _neighbours(self, receptacle: Body, dims: Vec, levels: list[tuple[float, float]]) -> list[tuple[Vec, Vec]]:
        """Boxes of the instances that any candidate spot in the receptacle could touch (a superset),
        leaving out the receptacle and its ancestors, which a candidate may intersect."""
        allowed = {receptacle.id, *self.ancestors(receptacle.id)}
        reach = max(dims[0], dims[2]) / 2 + 0.05
        bottoms = [b for b, _ in levels]
        (x0, _, z0), (x1, _, z1) = receptacle.box
        rlo = (x0 - reach, min(bottoms) - 0.05, z0 - reach)
        rhi = (x1 + reach, max(bottoms) + dims[1] + 0.05, z1 + reach)
        return [o.box for o in self.bodies.values() if o.id not in allowed and overlap(rlo, rhi, *o.box, 0.0)]

    def seeded_spot(self, receptacle: Body, dims: Vec, center: bool) -> tuple[Vec, Vec] | None:
        """(centroid, size) of a seeded free spot in/on the receptacle (the size may be turned by 90 degrees),
        or its centre with `center`; None when 400 draws find nothing."""
        (x0, _, z0), (x1, _, z1) = receptacle.box
        cx, cz = (x0 + x1) / 2, (z0 + z1) / 2
        levels = self.levels(receptacle, dims[1])
        if not levels:
            return None
        near = self._neighbours(receptacle, dims, levels)
        for attempt in range(400):
            sx, sy, sz = dims if attempt % 2 == 0 else (dims[2], dims[1], dims[0])
            bottom, _ = levels[0] if center else self.rng.choice(levels)
            y = bottom + sy / 2
            if center or sx + 0.04 > x1 - x0 or sz + 0.04 > z1 - z0:
                if not center and (sx > x1 - x0 or sz > z1 - z0):
                    continue
                x, z = cx, cz
            else:
                x = self.rng.uniform(x0 + sx / 2 + 0.02, x1 - sx / 2 - 0.02)
                z = self.rng.uniform(z0 + sz / 2 + 0.02, z1 - sz / 2 - 0.02)
            # The probe is 2 cm taller than the object, so that nothing rests right on top of it.
            probe = Body.at("?", "?", (x, y, z), (sx, sy + 0.02, sz))
            if not any(overlap(*probe.box, olo, ohi) for olo, ohi in near):
                return (round(x, 3), round(y, 3), round(z, 3)), (sx, sy, sz)
            if center and attempt > 2:
                return None
        return None

    # -- queries --------------------------------------------------------------------------
    def ancestors(self, ident: str) -> list[str]:
        return ancestors(ident, lambda i: self.bodies[i].parents)

    def children(self, ident: str) -> list[str]:
        return [i.id for i in self.bodies.values() if ident in i.parents]

    def of_class(self, cls: str) -> list[Body]:
        return [i for i in self.bodies.values() if i.cls == cls]


def first_with_room(scene: SceneBuilder, cls: str, candidates: Iterable[str], **kwargs: Any) -> str:
    """Place `cls` in the first candidate receptacle (in seeded order) that has a free spot."""
    order = list(candidates)
    scene.rng.shuffle(order)
    for parent in order:
        try:
            return scene.place(cls, parent, **kwargs)
        except NoRoom:
            continue
    raise NoRoom(f"no room for a {cls} in any of {', '.join(sorted(order))}")


# -- resting spots (the simulator's Place) ---------------------------------------------------------
def resting_levels(receptacle: Body, inside: bool, openable: bool) -> list[float]:
    """The heights things rest at in/on a receptacle: its bottom (and a shelf half-way up a tall cupboard
    with a door) when it holds things inside, else its top."""
    (_, y0, _), (_, y1, _) = receptacle.box
    if not inside:
        return [y1]
    levels = [y0 + min(0.02, (y1 - y0) / 10)]
    if openable and y1 - y0 >= 0.6:
        levels.append((y0 + y1) / 2)
    return levels


def resting_spot(receptacle: Body, size: Vec, levels: list[float], ceiling: float, near: Sequence[Body],
                 supports: Sequence[bool]) -> Vec | None:
    """The centroid at which a box of `size` rests on one of the levels without passing through the `near`
    boxes, stacked on the `supports` among them (up to STACK_HEIGHT higher), its top not above `ceiling`.
    Lattice points over the receptacle, lowest then nearest its centre first; None when full."""
    sx, sy, sz = size
    (x0, _, z0), (x1, _, z1) = receptacle.box
    olo = np.array([b.lo for b in near]).reshape(-1, 3)
    ohi = np.array([b.hi for b in near]).reshape(-1, 3)
    resting_on = np.array(supports, dtype=bool)
    xs, zs = _lattice(x0, x1, sx), _lattice(z0, z1, sz)
    cx, cz = (x0 + x1) / 2, (z0 + z1) / 2
    grid = np.array([(x, z) for x in xs for z in zs])
    eps = 1e-6
    plo = np.column_stack([grid[:, 0] - sx / 2, grid[:, 1] - sz / 2])
    phi = np.column_stack([grid[:, 0] + sx / 2, grid[:, 1] + sz / 2])
    under = ((plo[:, None, 0] < ohi[None, :, 0] - eps) & (olo[None, :, 0] < phi[:, None, 0] - eps)
             & (plo[:, None, 1] < ohi[None, :, 2] - eps) & (olo[None, :, 2] < phi[:, None, 1] - eps))  # (spots, near)
    centre_distance = np.hypot(grid[:, 0] - cx, grid[:, 1] - cz).round(6)
    for base in levels:
        resting = under & resting_on[None, :] & (ohi[None, :, 1] > base + eps) & (olo[None, :, 1] < base + STACK_HEIGHT)
        bottom = np.maximum(base, np.where(resting, ohi[None, :, 1], base).max(axis=1, initial=base))
        top = bottom + sy
        hit = (under & (olo[None, :, 1] < top[:, None] - eps) & (ohi[None, :, 1] > bottom[:, None] + eps)).any(axis=1)
        free = np.flatnonzero(~hit & (top <= ceiling + eps))
        if len(free):
            k = free[np.lexsort((grid[free, 1], grid[free, 0], centre_distance[free], bottom[free].round(4)))[0]]
            return (round(float(grid[k, 0]), 4), round(float(bottom[k] + sy / 2), 4), round(float(grid[k, 1]), 4))
    return None


def _lattice(lo: float, hi: float, size: float) -> list[float]:
    """Positions along one axis at which an object of `size` fits between lo and hi (the centre if it does
    not fit at all)."""
    start, stop = lo + size / 2 + 0.01, hi - size / 2 - 0.01
    if stop < start:
        return [(lo + hi) / 2]
    n = int((stop - start) / SPOT_STEP + 1e-9)
    return [start + k * SPOT_STEP for k in range(n + 1)] + ([stop] if (stop - start) % SPOT_STEP > 1e-6 else [])
