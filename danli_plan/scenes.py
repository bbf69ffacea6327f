"""Generated TEACh-size kitchens: the example kitchen of ``examples/`` and seeded variations of it.

`generate_kitchen(seed)` builds the scene of ``examples/kitchen.json`` and returns its world-state JSON dict
(docs/world-state.md). The scene imitates an AI2-THOR kitchen: three countertops (one an island), a row of
lower cabinets with drawers, upper cabinets, a fridge, a sink with its basin and faucet, a four-burner stove
with one knob per burner, small appliances, a dining table with chairs, wall shelves, and 110-130 instances
in all (fixtures, the objects TEACh tasks need, and seeded clutter).

Receptacle compatibility comes from the domain's ontology (`ObjectClass.receptacles`); a scene that would
place an object in a receptacle the ontology does not allow is a `SceneError`. That table only covers
objects the agent can pick up; the few fixed or heavy objects that stand in or on something in a real
AI2-THOR kitchen (the basin in the sink, appliances on a countertop, the house plant on the table) are
allowed by name in `MOUNTS`, and any other placement of an object that cannot be picked up is an error.

Variants:

* ``full`` (default): every object present and observed.
* ``unobserved``: the same scene without the coffee machine, the knives and the mugs (planners must search
  for them), and with ten objects in closed cabinets and drawers marked ``"observed": false``.

With ``objects=(lo, hi)`` the kitchen is a seeded variation instead: an instance count drawn in
[lo, hi], reached by varying the number of cabinets, drawers, burners, chairs, stools and shelves, the
number of dishes, utensils and food items, and the amount of clutter; and varied initial states (dirty
dishes, what the sink basin holds, a filled cup or bottle, a mug of coffee, open cabinets, objects in
closed cabinets and the fridge, some of them ``"observed": false``, where the agent stands). Every
scene keeps at least one instance of each class TEACh tasks need (a pot, a pan, a kettle, plates,
bowls, a mug, a cup, a knife, bread, lettuce, a tomato, an egg, a potato, an apple, a bottle), so the
subgoals of `danli_plan.problem_sets` can be planned.

Output is deterministic for given arguments. The module reads no file at import; the ontology comes from
``load_domain("teach")`` when a kitchen is generated.
"""

from __future__ import annotations

import json
import random
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

from danli_plan.errors import DanliError
from danli_plan.ontology import Ontology

__all__ = ["VARIANTS", "NoRoom", "SceneError", "generate_kitchen", "kitchen_json_text"]

SCHEMA_VERSION = 1
AGENT_POSITION = (3.0, 0.9, 2.5)
FLOOR_X = (0.0, 6.0)
FLOOR_Z = (0.0, 5.0)
TOTAL_INSTANCES = 120  # fixtures + required objects + clutter
MIN_INSTANCES, MAX_INSTANCES = 110, 130
UNOBSERVED_COUNT = 10
VARIANTS = ("full", "unobserved")

Vec = tuple[float, float, float]

# Non-pickupable objects the ontology table says nothing about, placed where AI2-THOR puts them.
MOUNTS: frozenset[tuple[str, str]] = frozenset({
    ("SinkBasin", "Sink"),
    ("Microwave", "CounterTop"),
    ("Toaster", "CounterTop"),
    ("CoffeeMachine", "CounterTop"),
    ("HousePlant", "DiningTable"),
})

# Receptacles whose contents stand on top; all other receptacles hold their contents inside.
ON_TOP = frozenset({"CounterTop", "DiningTable", "Shelf", "StoveBurner", "Chair", "Stool", "Plate"})

# Pairs of classes whose boxes may intersect without one holding the other.
OVERLAP_OK = frozenset({("Sink", "CounterTop")})

# States a class may list, by the affordance that makes them meaningful.
STATE_AFFORDANCE: dict[str, str] = {
    "isOpen": "openable",
    "isToggled": "toggleable",
    "isDirty": "dirtyable",
    "isFilledWithLiquid": "fillable",
    "simbotIsFilledWithWater": "fillable",
    "simbotIsFilledWithCoffee": "fillable",
    "isSliced": "sliceable",
    "isCooked": "cookable",
    "isUsedUp": "usedup",
    "isBroken": "breakable",
    "isPickedUp": "pickupable",
}

# The false states every instance lists, by affordance (other states appear only when set).
DEFAULT_STATES: dict[str, str] = {
    "openable": "isOpen",
    "toggleable": "isToggled",
    "dirtyable": "isDirty",
    "fillable": "isFilledWithLiquid",
    "sliceable": "isSliced",
    "cookable": "isCooked",
    "usedup": "isUsedUp",
}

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

# Clutter classes (kitchen-plausible, pickupable) with the most instances of each the clutter may add.
CLUTTER: tuple[tuple[str, int], ...] = (
    ("Fork", 3), ("Spoon", 3), ("SprayBottle", 2), ("Cloth", 2), ("Vase", 2), ("Statue", 2),
    ("Bottle", 2), ("WineBottle", 1), ("Candle", 2), ("Book", 2), ("Newspaper", 1), ("CellPhone", 1),
    ("CreditCard", 1), ("KeyChain", 1), ("Pen", 1), ("Pencil", 2), ("Watch", 1), ("TissueBox", 1),
    ("WateringCan", 1),
)
# Receptacle classes clutter may go to (not single-slot places, not the dishes or the microwave).
CLUTTER_RECEPTACLES = frozenset({"CounterTop", "DiningTable", "Shelf", "Cabinet", "Drawer", "Fridge", "GarbageCan"})
# Generated scenes draw clutter from a bag with this many times the CLUTTER limits.
GENERATED_CLUTTER_FACTOR = 2


class SceneError(DanliError):
    """The scene breaks a rule (compatibility, geometry, counts) or cannot be built; the message says which."""


class NoRoom(SceneError):
    """A receptacle has no free spot left for an object."""


def vec(values: Iterable[float]) -> Vec:
    x, y, z = (float(v) for v in values)
    return (x, y, z)


@dataclass
class Item:
    """One instance being built; ``to_json`` gives its world-state entry. Its box never moves."""

    id: str
    cls: str
    centroid: Vec
    size: Vec
    states: dict[str, bool] = field(default_factory=dict)
    parents: list[str] = field(default_factory=list)
    observed: bool = True
    lo: Vec = field(init=False, repr=False, compare=False)
    hi: Vec = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        (cx, cy, cz), (sx, sy, sz) = self.centroid, self.size
        self.lo = (cx - sx / 2, cy - sy / 2, cz - sz / 2)
        self.hi = (cx + sx / 2, cy + sy / 2, cz + sz / 2)

    def low(self) -> Vec:
        return self.lo

    def high(self) -> Vec:
        return self.hi

    def to_json(self) -> dict[str, Any]:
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


def _overlap(alo: Vec, ahi: Vec, blo: Vec, bhi: Vec, eps: float = 1e-6) -> bool:
    return (alo[0] < bhi[0] - eps and blo[0] < ahi[0] - eps and alo[1] < bhi[1] - eps and blo[1] < ahi[1] - eps
            and alo[2] < bhi[2] - eps and blo[2] < ahi[2] - eps)


def boxes_overlap(a: Item, b: Item, eps: float = 1e-6) -> bool:
    return _overlap(a.lo, a.hi, b.lo, b.hi, eps)


class Scene:
    """Instances with per-class id counters, compatibility checks and seeded free-spot placement."""

    def __init__(self, ontology: Ontology, rng: random.Random) -> None:
        self.ontology = ontology
        self.rng = rng
        self.items: dict[str, Item] = {}
        self.counters: dict[str, int] = {}

    # -- building -------------------------------------------------------------------------
    def affords(self, cls: str, affordance: str) -> bool:
        return affordance in self.ontology.classes[cls].affordances

    def receptacles(self, cls: str) -> frozenset[str]:
        return self.ontology.classes[cls].receptacles

    def default_states(self, cls: str, states: dict[str, bool] | None) -> dict[str, bool]:
        result = {state: False for aff, state in DEFAULT_STATES.items() if self.affords(cls, aff)}
        result.update(states or {})
        return result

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
            self.check_compatible(cls, self.items[parent].cls)
        ident = self.new_id(cls)
        item = Item(ident, cls, vec(centroid), vec(size), self.default_states(cls, states), [parent] if parent else [])
        self.items[ident] = item
        return ident

    def check_compatible(self, cls: str, receptacle_cls: str) -> None:
        """Fail unless the ontology (or MOUNTS, for objects that cannot be picked up) allows it."""
        if not self.affords(receptacle_cls, "receptacle"):
            raise SceneError(f"cannot place {cls} in {receptacle_cls}: {receptacle_cls} is not a receptacle in the ontology")
        if self.affords(cls, "pickupable"):
            allowed = self.receptacles(cls)
            if receptacle_cls not in allowed:
                raise SceneError(f"cannot place {cls} in {receptacle_cls}: the ontology allows only "
                                 f"{', '.join(sorted(allowed)) or 'no receptacle at all'}")
        elif (cls, receptacle_cls) not in MOUNTS:
            raise SceneError(f"cannot place {cls} in {receptacle_cls}: {cls} cannot be picked up and the pair is not in MOUNTS")

    def place(self, cls: str, parent: str, states: dict[str, bool] | None = None,
              size: Sequence[float] | None = None, center: bool = False) -> str:
        """Put a new `cls` in/on `parent` at a free, seeded spot (or its centre); fails if none fits."""
        receptacle = self.items[parent]
        self.check_compatible(cls, receptacle.cls)
        dims = vec(size) if size is not None else SIZES[cls]
        spot = self.find_spot(receptacle, dims, center)
        if spot is None:
            raise NoRoom(f"no free spot for a {cls} {dims} in {parent}")
        centroid, dims = spot
        ident = self.new_id(cls)
        self.items[ident] = Item(ident, cls, centroid, dims, self.default_states(cls, states), [parent])
        return ident

    # -- free spots -----------------------------------------------------------------------
    def levels(self, receptacle: Item, height: float) -> list[tuple[float, float]]:
        """(bottom, top) of the slabs where an object of `height` may rest in/on the receptacle."""
        lo, hi = receptacle.lo[1], receptacle.hi[1]
        if receptacle.cls in ON_TOP:
            return [(hi, hi + height)]
        inner_lo, inner_hi = lo + 0.02, hi - 0.02
        n = max(1, int((inner_hi - inner_lo) // 0.3))
        step = (inner_hi - inner_lo) / n
        return [(inner_lo + k * step, inner_lo + (k + 1) * step) for k in range(n) if step >= height]

    def _neighbours(self, receptacle: Item, dims: Vec, levels: list[tuple[float, float]]) -> list[tuple[Vec, Vec]]:
        """Boxes of the instances that any candidate spot in the receptacle could touch (a superset),
        leaving out the receptacle and its ancestors, which a candidate may intersect."""
        allowed = {receptacle.id, *self.ancestors(receptacle.id)}
        reach = max(dims[0], dims[2]) / 2 + 0.05
        bottoms = [b for b, _ in levels]
        rlo = (receptacle.lo[0] - reach, min(bottoms) - 0.05, receptacle.lo[2] - reach)
        rhi = (receptacle.hi[0] + reach, max(bottoms) + dims[1] + 0.05, receptacle.hi[2] + reach)
        return [(o.lo, o.hi) for o in self.items.values() if o.id not in allowed and _overlap(rlo, rhi, o.lo, o.hi, 0.0)]

    def find_spot(self, receptacle: Item, dims: Vec, center: bool) -> tuple[Vec, Vec] | None:
        (x0, _, z0), (x1, _, z1) = receptacle.lo, receptacle.hi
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
            probe = Item("?", "?", (x, y, z), (sx, sy + 0.02, sz))
            if not any(_overlap(probe.lo, probe.hi, olo, ohi) for olo, ohi in near):
                return (round(x, 3), round(y, 3), round(z, 3)), (sx, sy, sz)
            if center and attempt > 2:
                return None
        return None

    # -- queries --------------------------------------------------------------------------
    def ancestors(self, ident: str) -> list[str]:
        result, frontier = [], list(self.items[ident].parents)
        while frontier:
            current = frontier.pop()
            if current not in result:
                result.append(current)
                frontier.extend(self.items[current].parents)
        return result

    def children(self, ident: str) -> list[str]:
        return [i.id for i in self.items.values() if ident in i.parents]

    def of_class(self, cls: str) -> list[Item]:
        return [i for i in self.items.values() if i.cls == cls]


# -- the example scene ----------------------------------------------------------------------------
LOWER_COLUMNS = ((0.9, 1.3), (1.3, 1.7), (2.5, 2.9), (2.9, 3.3), (4.5, 5.0), (5.0, 5.5), (5.5, 6.0))
UPPER_COLUMNS = ((0.9, 1.6), (2.6, 3.3), (4.5, 5.25), (5.25, 6.0))
BURNER_XS = (3.45, 3.75, 4.05, 4.35)
CHAIR_SPOTS = ((0.9, 3.1), (1.5, 3.1), (1.2, 4.55), (2.15, 3.8))
STOOL_XS = (2.5, 3.5)
SHELF_YS = (1.2, 1.6)


@dataclass(frozen=True)
class Layout:
    """Which optional fixtures a kitchen has (indexes into the column, burner, chair... tables above)."""

    lower: tuple[int, ...] = tuple(range(len(LOWER_COLUMNS)))
    upper: tuple[int, ...] = tuple(range(len(UPPER_COLUMNS)))
    drawers: tuple[int, ...] = tuple(range(len(LOWER_COLUMNS)))
    burners: tuple[int, ...] = tuple(range(len(BURNER_XS)))
    stools: tuple[int, ...] = tuple(range(len(STOOL_XS)))
    chairs: tuple[int, ...] = (0, 1, 2)
    shelves: tuple[int, ...] = tuple(range(len(SHELF_YS)))
    states: dict[str, dict[str, bool]] = field(default_factory=dict)
    """Fixture states by id that differ from the example's (an open cabinet, blinds shut)."""

    def fixture_count(self) -> int:
        # counters, sink cabinet, fridge, sink, basin, faucet, microwave, toaster, coffee machine, garbage
        # can, table, window, blinds, light switch, house plant; knobs go with burners
        return (17 + len(self.lower) + len(self.upper) + len(self.drawers) + 2 * len(self.burners)
                + len(self.stools) + len(self.chairs) + len(self.shelves))


def build_fixtures(scene: Scene, layout: Layout = Layout()) -> None:
    """Countertops, cabinets, drawers, appliances, furniture and wall fixtures (ids in creation order)."""
    def add(cls: str, centroid: Sequence[float], size: Sequence[float], states: dict[str, bool] | None = None,
            parent: str | None = None) -> str:
        ident = f"{cls}_{scene.counters.get(cls, 0)}"
        return scene.add(cls, centroid, size, {**(states or {}), **layout.states.get(ident, {})}, parent)

    # Countertops: back-left run with the sink, back-right run, and the island.
    add("CounterTop", (2.1, 0.9, 0.325), (2.4, 0.05, 0.65))
    add("CounterTop", (5.25, 0.9, 0.325), (1.5, 0.05, 0.65))
    add("CounterTop", (3.0, 0.4625, 1.6), (1.8, 0.925, 0.9))  # island, a solid block
    # Lower cabinets (one under the sink) with a drawer above each of the others.
    for x0, x1 in (LOWER_COLUMNS[k] for k in layout.lower):
        add("Cabinet", ((x0 + x1) / 2, 0.35, 0.31), (x1 - x0 - 0.02, 0.6, 0.58))
    add("Cabinet", (2.1, 0.25, 0.31), (0.78, 0.4, 0.58))  # under the sink
    for x0, x1 in (UPPER_COLUMNS[k] for k in layout.upper):  # upper cabinets
        add("Cabinet", ((x0 + x1) / 2, 1.85, 0.175), (x1 - x0 - 0.02, 0.7, 0.35))
    for x0, x1 in (LOWER_COLUMNS[k] for k in layout.drawers):
        add("Drawer", ((x0 + x1) / 2, 0.775, 0.31), (x1 - x0 - 0.02, 0.15, 0.58))
    add("Fridge", (0.45, 0.9, 0.4), (0.85, 1.8, 0.78))
    # Sink set into CounterTop_0; the basin is in the sink, the faucet behind it (closer to the basin).
    add("Sink", (2.1, 0.7, 0.33), (0.8, 0.45, 0.6))
    add("SinkBasin", (2.1, 0.785, 0.35), (0.66, 0.17, 0.44), parent="Sink_0")
    add("Faucet", (2.1, 1.075, 0.06), (0.08, 0.3, 0.08), {"isToggled": False})
    # Stove between the two back runs: burners in a row, each knob right in front of its burner.
    for x in (BURNER_XS[k] for k in layout.burners):
        add("StoveBurner", (x, 0.93, 0.3), (0.25, 0.02, 0.25), {"isToggled": False})
    for x in (BURNER_XS[k] for k in layout.burners):
        add("StoveKnob", (x, 0.85, 0.66), (0.05, 0.05, 0.03), {"isToggled": False})
    add("Microwave", (5.6, 1.075, 0.3), (0.5, 0.3, 0.4), {"isOpen": False, "isToggled": False}, parent="CounterTop_1")
    add("Toaster", (1.1, 1.025, 0.3), (0.28, 0.2, 0.18), {"isToggled": False}, parent="CounterTop_0")
    add("CoffeeMachine", (4.85, 1.1, 0.25), (0.25, 0.35, 0.3), {"isToggled": False}, parent="CounterTop_1")
    add("GarbageCan", (0.25, 0.3, 1.2), (0.35, 0.6, 0.35))
    for x in (STOOL_XS[k] for k in layout.stools):
        add("Stool", (x, 0.35, 2.35), (0.35, 0.7, 0.35))
    add("DiningTable", (1.2, 0.3875, 3.8), (1.4, 0.775, 0.9))
    for x, z in (CHAIR_SPOTS[k] for k in layout.chairs):
        add("Chair", (x, 0.45, z), (0.45, 0.9, 0.45))
    add("Window", (2.1, 1.7, 0.02), (0.9, 0.8, 0.04))
    add("Blinds", (2.1, 1.95, 0.055), (0.9, 0.3, 0.03), {"isOpen": True})
    add("LightSwitch", (5.98, 1.3, 4.2), (0.02, 0.12, 0.08), {"isToggled": True})
    for y in (SHELF_YS[k] for k in layout.shelves):
        add("Shelf", (0.15, y, 2.4), (0.3, 0.03, 1.0))
    add("HousePlant", (1.2, 0.95, 3.8), (0.25, 0.35, 0.25), {"isFilledWithLiquid": False}, parent="DiningTable_0")


def first_with_room(scene: Scene, cls: str, candidates: Iterable[str], **kwargs: Any) -> str:
    """Place `cls` in the first candidate receptacle (in seeded order) that has a free spot."""
    order = list(candidates)
    scene.rng.shuffle(order)
    for parent in order:
        try:
            return scene.place(cls, parent, **kwargs)
        except NoRoom:
            continue
    raise NoRoom(f"no room for a {cls} in any of {', '.join(sorted(order))}")


def build_objects(scene: Scene) -> None:
    """The objects TEACh tasks need, where the example kitchen has them."""
    place = scene.place
    lower = [f"Cabinet_{n}" for n in range(7)]
    upper = [f"Cabinet_{n}" for n in range(8, 12)]
    drawers = [f"Drawer_{n}" for n in range(7)]
    counters = ["CounterTop_0", "CounterTop_1", "CounterTop_2"]
    water = {"isFilledWithLiquid": True, "simbotIsFilledWithWater": True}
    add_paper_towel_roll(scene)  # first: it has a fixed spot that later placements must avoid
    # Cookware.
    place("Pot", "StoveBurner_0", center=True)
    place("Kettle", "StoveBurner_3", center=True)
    place("Pan", "Cabinet_7")  # under the sink, the widest cabinet
    first_with_room(scene, "Pot", lower)
    # Dishes.
    place("Plate", "SinkBasin_0", {"isDirty": True}, center=True)
    first_with_room(scene, "Plate", upper)
    place("Plate", "DiningTable_0")
    first_with_room(scene, "Bowl", upper)
    first_with_room(scene, "Bowl", upper)
    first_with_room(scene, "Mug", upper, states={"isDirty": True})
    place("Mug", "CounterTop_0")
    place("Cup", "CounterTop_2")
    # Utensils: knives, cutlery and the sponge in drawers.
    place("Knife", "CounterTop_1")
    for cls in ("Knife", "ButterKnife", "Fork", "Fork", "Spoon", "Spoon", "DishSponge", "Ladle"):
        first_with_room(scene, cls, drawers)
    place("Spatula", "CounterTop_1")
    # Food: one of each in the fridge, the others on countertops.
    place("Bread", "CounterTop_0")
    for cls in ("Lettuce", "Tomato", "Egg", "Egg", "Potato", "Apple"):
        place(cls, "Fridge_0")
    place("Bottle", "Fridge_0", water)
    for cls in ("Apple", "Tomato", "Potato", "Lettuce", "Egg"):
        first_with_room(scene, cls, counters)
    # Condiments, cleaning things and decoration.
    place("SaltShaker", "CounterTop_2")
    place("PepperShaker", "CounterTop_2")
    place("SoapBottle", "CounterTop_0")
    place("WineBottle", "CounterTop_2")
    place("Statue", "Shelf_1")
    place("Vase", "Shelf_0")


def add_paper_towel_roll(scene: Scene) -> None:
    """The ontology lists no receptacle for PaperTowelRoll, so it stands on CounterTop_0 without a parent."""
    if scene.receptacles("PaperTowelRoll"):
        scene.place("PaperTowelRoll", "CounterTop_0")
        return
    counter = scene.items["CounterTop_0"]
    size = SIZES["PaperTowelRoll"]
    scene.add("PaperTowelRoll", (3.15, counter.hi[1] + size[1] / 2, 0.12), size)


def _clutter_parents(scene: Scene, cls: str) -> list[str]:
    allowed = scene.receptacles(cls) & CLUTTER_RECEPTACLES
    return sorted(i.id for i in scene.items.values() if i.cls in allowed and not _clutter_full(scene, i))


def add_clutter(scene: Scene, total: int) -> None:
    """Seeded clutter on compatible, roomy receptacles until the scene has `total` instances.

    Classes are drawn without replacement from a bag holding each CLUTTER class up to its limit."""
    bag = [cls for cls, limit in CLUTTER for _ in range(limit)]
    scene.rng.shuffle(bag)
    while len(scene.items) < total:
        if not bag:
            raise SceneError(f"clutter ran out at {len(scene.items)} instances; raise the limits in CLUTTER")
        cls = bag.pop()
        parents = _clutter_parents(scene, cls)
        if not parents:
            raise SceneError(f"no receptacle left for clutter {cls}")
        first_with_room(scene, cls, parents)


def _clutter_full(scene: Scene, receptacle: Item) -> bool:
    """Keep the garbage can and the fridge from filling up with clutter."""
    limit = {"GarbageCan": 1, "Fridge": 8}.get(receptacle.cls)
    return limit is not None and len(scene.children(receptacle.id)) >= limit


# -- checks ---------------------------------------------------------------------------------------
def check_scene(scene: Scene, count: tuple[int, int] | None, example_sink: bool = True) -> None:
    """Raise a SceneError on any broken rule; `count` is the allowed range of instances, if any."""
    check_ids(scene)
    check_states(scene)
    for item in scene.items.values():
        for parent in item.parents:
            scene.check_compatible(item.cls, scene.items[parent].cls)
    check_geometry(scene)
    check_knobs(scene)
    check_sink(scene, example_sink)
    n = len(scene.items)
    if count is not None and not count[0] <= n <= count[1]:
        raise SceneError(f"{n} instances; expected {count[0]} to {count[1]}")


def check_ids(scene: Scene) -> None:
    for ident, item in scene.items.items():
        if ident != item.id or not ident.startswith(item.cls + "_") or not ident.rsplit("_", 1)[1].isdigit():
            raise SceneError(f"bad id `{ident}` for class {item.cls}")


def check_states(scene: Scene) -> None:
    for item in scene.items.values():
        for state, value in item.states.items():
            affordance = STATE_AFFORDANCE.get(state)
            if affordance is None or not scene.affords(item.cls, affordance):
                raise SceneError(f"{item.id}: state {state} needs affordance {affordance or '?'}")
            if not isinstance(value, bool):
                raise SceneError(f"{item.id}: state {state} must be true or false")
        filled = item.states.get("isFilledWithLiquid", False)
        liquids = [s for s in ("simbotIsFilledWithWater", "simbotIsFilledWithCoffee") if item.states.get(s)]
        if filled != bool(liquids) or len(liquids) > 1:
            raise SceneError(f"{item.id}: isFilledWithLiquid must go with exactly one simbotIsFilledWith* state")


def check_geometry(scene: Scene) -> None:
    """Everything on the floor plan; contents inside/on their parent's box; no stray intersections."""
    items = list(scene.items.values())
    for item in items:
        (x0, y0, z0), (x1, _, z1) = item.lo, item.hi
        if x0 < FLOOR_X[0] - 1e-6 or x1 > FLOOR_X[1] + 1e-6 or z0 < FLOOR_Z[0] - 1e-6 or z1 > FLOOR_Z[1] + 1e-6 or y0 < -1e-6:
            raise SceneError(f"{item.id} is outside the kitchen")
        for parent_id in item.parents:
            parent = scene.items[parent_id]
            (px0, py0, pz0), (px1, py1, pz1) = parent.lo, parent.hi
            x, y, z = item.centroid
            top = py1 + (item.size[1] if parent.cls in ON_TOP else 0.0)
            if not (px0 <= x <= px1 and pz0 <= z <= pz1 and py0 <= y <= top):
                raise SceneError(f"{item.id} at {item.centroid} is not in/on {parent_id}")
    ancestors = {item.id: set(scene.ancestors(item.id)) for item in items}
    by_x = sorted(items, key=lambda i: i.lo[0])  # sweep along x: only boxes whose x ranges meet can intersect
    for n, a in enumerate(by_x):
        for b in by_x[n + 1:]:
            if b.lo[0] >= a.hi[0]:
                break
            if not _overlap(a.lo, a.hi, b.lo, b.hi):
                continue
            related = b.id in ancestors[a.id] or a.id in ancestors[b.id]
            if not related and (a.cls, b.cls) not in OVERLAP_OK and (b.cls, a.cls) not in OVERLAP_OK:
                raise SceneError(f"{a.id} and {b.id} intersect")


def _distance(a: Item, b: Item) -> float:
    return sum((p - q) ** 2 for p, q in zip(a.centroid, b.centroid)) ** 0.5


def check_knobs(scene: Scene) -> None:
    """Each knob's nearest burner is a different burner, and that burner's nearest knob is the knob."""
    knobs, burners = scene.of_class("StoveKnob"), scene.of_class("StoveBurner")
    if len(knobs) != len(burners):
        raise SceneError(f"{len(knobs)} knobs for {len(burners)} burners")
    for knob in knobs:
        burner = min(burners, key=lambda b: _distance(knob, b))
        if min(knobs, key=lambda k: _distance(k, burner)) is not knob:
            raise SceneError(f"{knob.id} and {burner.id} are not a nearest pair")


def check_sink(scene: Scene, example: bool = True) -> None:
    """The basin holds exactly one dirty plate (the example) or at most one dirty dish (generated
    scenes), and every faucet is nearest the basin."""
    for basin in scene.of_class("SinkBasin"):
        contents = [scene.items[c] for c in scene.children(basin.id)]
        if example:
            if len(contents) != 1 or contents[0].cls != "Plate" or not contents[0].states.get("isDirty"):
                raise SceneError(f"{basin.id} must hold exactly one dirty Plate, holds {[c.id for c in contents]}")
        elif len(contents) > 1 or any(not c.states.get("isDirty") for c in contents):
            raise SceneError(f"{basin.id} must hold at most one dirty dish, holds {[c.id for c in contents]}")
    sinks = scene.of_class("Sink") + scene.of_class("SinkBasin")
    for faucet in scene.of_class("Faucet"):
        if min(sinks, key=lambda s: _distance(faucet, s)).cls != "SinkBasin":
            raise SceneError(f"{faucet.id} is nearer the Sink than the SinkBasin")


# -- variants -------------------------------------------------------------------------------------
REMOVED_WHEN_UNOBSERVED = frozenset({"CoffeeMachine", "Knife", "ButterKnife", "Mug"})


def _remove_unobserved_classes(scene: Scene) -> None:
    removed = {i.id for i in scene.items.values() if i.cls in REMOVED_WHEN_UNOBSERVED}
    for ident in list(scene.items):
        if ident in removed or set(scene.ancestors(ident)) & removed:
            del scene.items[ident]


def _closed_away(scene: Scene, containers: frozenset[str] = frozenset({"Cabinet", "Drawer"})) -> list[str]:
    """Ids of the instances directly inside a closed container of the given classes, sorted."""
    return sorted(i.id for i in scene.items.values()
                  if any(scene.items[p].cls in containers and scene.items[p].states.get("isOpen") is False
                         for p in i.parents))


def make_unobserved(scene: Scene, rng: random.Random) -> None:
    """Remove the coffee machine, knives and mugs; hide ten objects in closed cabinets and drawers."""
    _remove_unobserved_classes(scene)
    hidden = _closed_away(scene)
    if len(hidden) < UNOBSERVED_COUNT:
        raise SceneError(f"only {len(hidden)} objects in closed cabinets and drawers; need {UNOBSERVED_COUNT}")
    for ident in rng.sample(hidden, UNOBSERVED_COUNT):
        scene.items[ident].observed = False


def build_example_scene(seed: int, variant: str, ontology: Ontology) -> Scene:
    """The scene of examples/kitchen.json (seed 0) and its unobserved variant."""
    rng = random.Random(seed)
    scene = Scene(ontology, rng)
    build_fixtures(scene)
    build_objects(scene)
    add_clutter(scene, TOTAL_INSTANCES)
    check_scene(scene, (MIN_INSTANCES, MAX_INSTANCES))
    if variant == "unobserved":
        make_unobserved(scene, random.Random(f"{seed}-unobserved"))
        check_scene(scene, None)
    return scene


# -- generated scenes -----------------------------------------------------------------------------
def _subset(rng: random.Random, size: int, k: int) -> tuple[int, ...]:
    return tuple(sorted(rng.sample(range(size), max(0, min(size, k)))))


def _scaled(rng: random.Random, low: int, high: int, scale: float) -> int:
    """An integer in [low, high] near low + scale * (high - low), give or take one."""
    value = round(low + scale * (high - low) + rng.uniform(-1.0, 1.0))
    return max(low, min(high, value))


@dataclass
class _Plan:
    """What a generated kitchen will hold, drawn before anything is placed (so the count is known)."""

    layout: Layout
    extras: dict[str, int]
    basin: str | None
    optional: tuple[str, ...]

    def object_count(self) -> int:
        return len(CORE_OBJECTS) + sum(self.extras.values()) + (1 if self.basin else 0) + len(self.optional)

    def count(self) -> int:
        return self.layout.fixture_count() + self.object_count()


# One of each class TEACh tasks need (the PaperTowelRoll included); extras add up to EXTRAS[cls] more.
CORE_OBJECTS = ("PaperTowelRoll", "Pot", "Kettle", "Pan", "Plate", "Bowl", "Mug", "Cup", "Knife", "Fork", "Spoon",
                "Bread", "Lettuce", "Tomato", "Egg", "Potato", "Apple", "Bottle")
EXTRAS: dict[str, int] = {
    "Pot": 1, "Plate": 2, "Bowl": 2, "Mug": 2, "Cup": 1, "Knife": 1, "ButterKnife": 1, "Fork": 2, "Spoon": 2,
    "DishSponge": 1, "Ladle": 1, "Spatula": 1, "Bread": 1, "Lettuce": 1, "Tomato": 2, "Egg": 3, "Potato": 2,
    "Apple": 2,
}
OPTIONAL_OBJECTS = ("SaltShaker", "PepperShaker", "SoapBottle", "WineBottle", "Statue", "Vase")
BASIN_DISHES = ("Plate", "Bowl", "Mug", "Cup")
DISHES = ("Plate", "Bowl", "Mug", "Cup", "Pot", "Pan")
# Where generated objects may go, by class, as receptacle classes (the ontology must allow each).
HOMES: dict[str, tuple[str, ...]] = {
    "Pot": ("Cabinet", "CounterTop"), "Pan": ("Cabinet",), "Kettle": ("CounterTop",),
    "Plate": ("Cabinet", "DiningTable", "CounterTop"), "Bowl": ("Cabinet", "CounterTop", "DiningTable", "Shelf"),
    "Mug": ("Cabinet", "CounterTop", "DiningTable", "Shelf"), "Cup": ("Cabinet", "CounterTop", "DiningTable", "Fridge"),
    "Knife": ("CounterTop", "Drawer"), "ButterKnife": ("Drawer", "CounterTop"), "Fork": ("Drawer", "DiningTable"),
    "Spoon": ("Drawer", "CounterTop"), "DishSponge": ("Drawer", "CounterTop"), "Ladle": ("Drawer",),
    "Spatula": ("CounterTop", "Drawer"),
    "Bread": ("CounterTop", "DiningTable", "Fridge"), "Lettuce": ("Fridge", "CounterTop"),
    "Tomato": ("Fridge", "CounterTop", "DiningTable"), "Egg": ("Fridge", "CounterTop"),
    "Potato": ("Fridge", "CounterTop", "Bowl"), "Apple": ("Fridge", "CounterTop", "DiningTable"),
    "Bottle": ("Fridge", "CounterTop"), "SaltShaker": ("CounterTop", "Cabinet"), "PepperShaker": ("CounterTop", "Cabinet"),
    "SoapBottle": ("CounterTop",), "WineBottle": ("CounterTop", "Fridge"), "Statue": ("Shelf",), "Vase": ("Shelf", "DiningTable"),
}
WATER = {"isFilledWithLiquid": True, "simbotIsFilledWithWater": True}
COFFEE = {"isFilledWithLiquid": True, "simbotIsFilledWithCoffee": True}
MAX_UNOBSERVED_GENERATED = 5


def _draw_plan(rng: random.Random, target: int, scale: float) -> _Plan:
    n_lower = _scaled(rng, 3, len(LOWER_COLUMNS), scale)
    lower = _subset(rng, len(LOWER_COLUMNS), n_lower)
    drawers = tuple(sorted(rng.sample(lower, _scaled(rng, 2, len(lower), scale))))
    upper = _subset(rng, len(UPPER_COLUMNS), _scaled(rng, 1, len(UPPER_COLUMNS), scale))
    burners = _subset(rng, len(BURNER_XS), _scaled(rng, 2, len(BURNER_XS), scale))
    stools = _subset(rng, len(STOOL_XS), _scaled(rng, 0, len(STOOL_XS), scale))
    chairs = _subset(rng, len(CHAIR_SPOTS), _scaled(rng, 1, len(CHAIR_SPOTS), scale))
    shelves = _subset(rng, len(SHELF_YS), _scaled(rng, 1, len(SHELF_YS), scale))
    # Fixture states: some cabinets and drawers left open, the blinds and the light.
    states: dict[str, dict[str, bool]] = {}
    for n in range(len(lower) + 1 + len(upper)):
        if rng.random() < 0.15:
            states[f"Cabinet_{n}"] = {"isOpen": True}
    for n in range(len(drawers)):
        if rng.random() < 0.1:
            states[f"Drawer_{n}"] = {"isOpen": True}
    states["Blinds_0"] = {"isOpen": rng.random() < 0.7}
    states["LightSwitch_0"] = {"isToggled": rng.random() < 0.8}
    layout = Layout(lower, upper, drawers, burners, stools, chairs, shelves, states)
    extras = {cls: _scaled(rng, 0, most, scale) if rng.random() < 0.5 + 0.5 * scale else 0 for cls, most in EXTRAS.items()}
    basin = rng.choice((*BASIN_DISHES, "Plate", None))
    optional = tuple(cls for cls in OPTIONAL_OBJECTS if rng.random() < 0.3 + 0.6 * scale)
    plan = _Plan(layout, extras, basin, optional)
    # Leave room for a little clutter: drop optional objects, then extras, then optional fixtures, while
    # the plan is too big.
    while plan.count() > target - 2:
        if plan.optional:
            plan.optional = plan.optional[:-1]
        elif any(plan.extras.values()):
            most = max(plan.extras, key=lambda c: (plan.extras[c], c))
            plan.extras[most] -= 1
        else:
            smaller = _smaller_layout(plan.layout)
            if smaller is None:
                break
            plan.layout = smaller
    return plan


def _smaller_layout(layout: Layout) -> Layout | None:
    """The layout with one optional fixture less (stools, chairs, shelves, upper cabinets, drawers, burners,
    lower cabinets, in that order), or None when it has only the fixtures every kitchen keeps."""
    for name, least in (("stools", 0), ("chairs", 1), ("shelves", 1), ("upper", 1), ("drawers", 2), ("burners", 2)):
        values = getattr(layout, name)
        if len(values) > least:
            return replace(layout, **{name: values[:-1]})
    spare = [k for k in layout.lower if k not in layout.drawers]
    if len(layout.lower) > 3 and spare:
        return replace(layout, lower=tuple(k for k in layout.lower if k != spare[-1]))
    return None


class _Generated:
    """Builds the objects of a generated kitchen on a scene whose fixtures are in place."""

    def __init__(self, scene: Scene, rng: random.Random) -> None:
        self.scene, self.rng = scene, rng

    def ids(self, *classes: str) -> list[str]:
        return [i.id for i in self.scene.items.values() if i.cls in classes]

    def put(self, cls: str, states: dict[str, bool] | None = None) -> str:
        """Place `cls` in one of its HOMES (a seeded choice of class, then of instance with room)."""
        homes = [h for h in HOMES[cls] if h in self.scene.receptacles(cls) and self.ids(h)]
        self.rng.shuffle(homes)
        for home in homes:
            parents = [p for p in self.ids(home) if not (home == "Fridge" and len(self.scene.children(p)) >= 12)]
            try:
                return first_with_room(self.scene, cls, parents, states=states)
            except NoRoom:
                continue
        raise NoRoom(f"no room for a {cls} in any of {', '.join(HOMES[cls])}")

    def dirty(self, cls: str) -> dict[str, bool]:
        return {"isDirty": True} if cls in DISHES and self.rng.random() < 0.3 else {}

    def build(self, plan: _Plan) -> None:
        scene, rng = self.scene, self.rng
        add_paper_towel_roll(scene)
        burners = self.ids("StoveBurner")
        scene.place("Pot", burners[0], self.dirty("Pot"), center=True)
        if len(burners) >= 3:
            scene.place("Kettle", burners[-1], center=True)
        else:
            self.put("Kettle")
        scene.place("Pan", "Cabinet_" + str(len(plan.layout.lower)), self.dirty("Pan"))  # under the sink
        if plan.basin:
            scene.place(plan.basin, "SinkBasin_0", {"isDirty": True}, center=True)
        counts = {cls: 1 + plan.extras.get(cls, 0) for cls in CORE_OBJECTS}
        for cls, extra in plan.extras.items():
            counts.setdefault(cls, extra)
        for cls in ("PaperTowelRoll", "Kettle", "Pan"):
            counts.pop(cls)
        counts["Pot"] -= 1
        filled_cup = rng.random() < 0.6
        coffee_mug = counts["Mug"] >= 2 and rng.random() < 0.3
        for cls, count in counts.items():
            for k in range(count):
                states = self.dirty(cls)
                if cls == "Cup" and k == 0 and filled_cup:
                    states.update(WATER)
                elif cls == "Mug" and k == 0 and coffee_mug:
                    states.update(COFFEE)
                elif cls == "Bottle" and k == 0 and rng.random() < 0.75 or cls in ("Bowl", "Pot") and rng.random() < 0.1:
                    states.update(WATER)
                self.put(cls, states)
        for cls in plan.optional:
            self.put(cls)

    def clutter(self, total: int) -> None:
        """Like add_clutter, from a bigger bag, skipping a class that finds no room."""
        scene = self.scene
        bag = [cls for cls, limit in CLUTTER for _ in range(limit * GENERATED_CLUTTER_FACTOR)]
        self.rng.shuffle(bag)
        while len(scene.items) < total:
            if not bag:
                raise SceneError(f"clutter ran out at {len(scene.items)} instances (wanted {total}); "
                                 "ask for fewer objects")
            cls = bag.pop()
            parents = _clutter_parents(scene, cls)
            if parents:
                try:
                    first_with_room(scene, cls, parents)
                except NoRoom:
                    continue

    def hide(self, most: int) -> None:
        """Mark a seeded few of the objects in closed cabinets, drawers and the fridge unobserved."""
        hidden = _closed_away(self.scene, frozenset({"Cabinet", "Drawer", "Fridge"}))
        k = self.rng.randint(0, min(most, len(hidden)))
        for ident in self.rng.sample(hidden, k):
            self.scene.items[ident].observed = False


def build_generated_scene(seed: int, variant: str, objects: tuple[int, int], ontology: Ontology) -> Scene:
    """A seeded variation of the example kitchen with between objects[0] and objects[1] instances."""
    lo, hi = objects
    rng = random.Random(f"kitchen-{seed}-{lo}-{hi}")
    target = rng.randint(lo, hi)
    scale = min(1.0, max(0.0, (target - 60) / 70))  # 0 for a 60-instance kitchen, 1 for 130 and more
    plan = _draw_plan(rng, target, scale)
    if plan.count() > target:
        raise SceneError(f"objects={objects}: a generated kitchen has at least {plan.count()} instances "
                         f"(fixtures and the objects tasks need); ask for more")
    scene = Scene(ontology, rng)
    build_fixtures(scene, plan.layout)
    builder = _Generated(scene, rng)
    builder.build(plan)
    if variant == "unobserved":
        _remove_unobserved_classes(scene)
    builder.clutter(target)
    builder.hide(UNOBSERVED_COUNT if variant == "unobserved" else MAX_UNOBSERVED_GENERATED)
    check_scene(scene, objects, example_sink=False)
    return scene


# -- the world-state dict and file ----------------------------------------------------------------
def comment_for(variant: str, scene: Scene, seed: int | None = None) -> str:
    n = len(scene.items)
    if seed is not None:
        hidden = sum(not i.observed for i in scene.items.values())
        what = " without its coffee machine, knives and mugs" if variant == "unobserved" else ""
        return (f"A generated TEACh-style kitchen (seed {seed}, {n} instances){what}: countertops and an island, "
                f"cabinets, drawers and fridge with contents, a sink basin, a stove, appliances and clutter; "
                f"{hidden} objects in closed containers are unobserved.")
    if variant == "unobserved":
        return (f"The example TEACh-size kitchen ({n} instances) without its coffee machine, knives and mugs, "
                f"which planners must Search for; {UNOBSERVED_COUNT} objects in closed cabinets and drawers are unobserved.")
    return (f"A TEACh-size AI2-THOR-style kitchen ({n} instances): countertops and an island, closed cabinets, drawers "
            "and fridge with contents, a sink basin holding one dirty plate, a four-burner stove, appliances and clutter.")


def _agent_position(seed: int, objects: tuple[int, int] | None) -> list[float]:
    if objects is None:
        return list(AGENT_POSITION)
    rng = random.Random(f"agent-{seed}")
    return [round(rng.uniform(2.6, 5.6), 2), AGENT_POSITION[1], round(rng.uniform(2.6, 4.7), 2)]


def generate_kitchen(seed: int, variant: str = "full", objects: tuple[int, int] | None = None) -> dict[str, Any]:
    """The world-state JSON dict of a kitchen (docs/world-state.md), deterministic for the arguments.

    Without `objects`, the example kitchen: ``generate_kitchen(0)`` is ``examples/kitchen.json`` and
    ``generate_kitchen(0, "unobserved")`` is ``examples/kitchen_unobserved.json``. With ``objects=(lo, hi)``,
    a seeded variation with between lo and hi instances (see the module docstring). A scene that cannot
    be built or breaks a rule raises a SceneError (a DanliError) saying why.
    """
    from danli_plan.domain import load_domain

    if variant not in VARIANTS:
        raise SceneError(f"variant `{variant}`: expected one of {', '.join(VARIANTS)}")
    if isinstance(seed, bool) or not isinstance(seed, int):
        raise SceneError(f"seed: expected an integer, found {seed!r}")
    ontology = load_domain("teach").ontology
    if objects is None:
        scene = build_example_scene(seed, variant, ontology)
    else:
        if (not isinstance(objects, (tuple, list)) or len(objects) != 2
                or not all(isinstance(v, int) and not isinstance(v, bool) for v in objects)):
            raise SceneError(f"objects: expected (lo, hi), two integers, found {objects!r}")
        lo, hi = objects
        if not 0 < lo <= hi:
            raise SceneError(f"objects: expected 0 < lo <= hi, found ({lo}, {hi})")
        scene = build_generated_scene(seed, variant, (lo, hi), ontology)
    return {
        "schema_version": SCHEMA_VERSION,
        "domain": "teach",
        "comment": comment_for(variant, scene, None if objects is None else seed),
        "agent": {"position": _agent_position(seed, objects), "heading": 0, "holding": None},
        "instances": [item.to_json() for item in scene.items.values()],
    }


def kitchen_json_text(world: dict[str, Any]) -> str:
    """The world-state file text, one instance per line (like examples/coffee_small.json)."""
    head = {k: v for k, v in world.items() if k != "instances"}
    lines = ["{"] + [f" {json.dumps(k)}: {json.dumps(v)}," for k, v in head.items()]
    lines.append(' "instances": [')
    lines.append(",\n".join(f"  {json.dumps(entry)}" for entry in world["instances"]))
    lines += [" ]", "}"]
    return "\n".join(lines) + "\n"
