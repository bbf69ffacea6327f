"""Generate the example TEACh-size kitchen world states under ``examples/``.

The scene imitates an AI2-THOR kitchen: three countertops (one an island), a row of lower
cabinets with drawers, upper cabinets, a fridge, a sink with its basin and faucet, a four-burner
stove with one knob per burner, small appliances, a dining table with chairs, wall shelves, and
110-130 instances in all (fixtures, the objects TEACh tasks need, and seeded clutter).

Receptacle compatibility comes from ``domains/teach/ontology.json``
(``classes[Name]["receptacles"]``); the script fails loudly when an object would be placed in a
receptacle that table does not allow. That table only covers objects the agent can pick up; the few
fixed or heavy objects that stand in or on something in a real AI2-THOR kitchen (the basin in the
sink, appliances on a countertop, the house plant on the table) are allowed by name in
``MOUNTS`` below, and any other placement of an object that cannot be picked up is an error.

Variants:

* ``full`` (default): every object present and observed.
* ``unobserved``: the same scene without the coffee machine, the knives and the mugs (planners
  must search for them), and with ten objects in closed cabinets and drawers marked
  ``"observed": false``.

Output is deterministic for a given ``--seed`` (the seed picks clutter and positions).

Usage::

    python scripts/make_example_kitchen.py --seed 0 --out examples/kitchen.json
    python scripts/make_example_kitchen.py --seed 0 --variant unobserved --out examples/kitchen_unobserved.json
"""

from __future__ import annotations

import argparse
import json
import random
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable, Sequence

REPO_ROOT = Path(__file__).resolve().parent.parent
ONTOLOGY = REPO_ROOT / "domains" / "teach" / "ontology.json"

SCHEMA_VERSION = 1
AGENT_POSITION = (3.0, 0.9, 2.5)
FLOOR_X = (0.0, 6.0)
FLOOR_Z = (0.0, 5.0)
TOTAL_INSTANCES = 120  # fixtures + required objects + clutter
MIN_INSTANCES, MAX_INSTANCES = 110, 130
UNOBSERVED_COUNT = 10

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


class SceneError(Exception):
    """The scene breaks a rule (compatibility, geometry, counts); the message says which."""


class NoRoom(SceneError):
    """A receptacle has no free spot left for an object."""


def vec(values: Iterable[float]) -> Vec:
    x, y, z = (float(v) for v in values)
    return (x, y, z)


@dataclass
class Item:
    """One instance being built; ``to_json`` gives its world-state entry."""

    id: str
    cls: str
    centroid: Vec
    size: Vec
    states: dict[str, bool] = field(default_factory=dict)
    parents: list[str] = field(default_factory=list)
    observed: bool = True

    def low(self) -> Vec:
        return vec(c - s / 2 for c, s in zip(self.centroid, self.size))

    def high(self) -> Vec:
        return vec(c + s / 2 for c, s in zip(self.centroid, self.size))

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


def load_classes(path: Path = ONTOLOGY) -> dict[str, dict[str, Any]]:
    """The ontology's ``classes`` table: name -> {"affordances": [...], "receptacles": [...]}."""
    data = json.loads(path.read_text())
    return data["classes"]


def boxes_overlap(a: Item, b: Item, eps: float = 1e-6) -> bool:
    return all(lo1 < hi2 - eps and lo2 < hi1 - eps for lo1, hi1, lo2, hi2 in zip(a.low(), a.high(), b.low(), b.high()))


class Scene:
    """Instances with per-class id counters, compatibility checks and seeded free-spot placement."""

    def __init__(self, classes: dict[str, dict[str, Any]], rng: random.Random) -> None:
        self.classes = classes
        self.rng = rng
        self.items: dict[str, Item] = {}
        self.counters: dict[str, int] = {}

    # -- building -------------------------------------------------------------------------
    def affords(self, cls: str, affordance: str) -> bool:
        return affordance in self.classes[cls]["affordances"]

    def default_states(self, cls: str, states: dict[str, bool] | None) -> dict[str, bool]:
        result = {state: False for aff, state in DEFAULT_STATES.items() if self.affords(cls, aff)}
        result.update(states or {})
        return result

    def new_id(self, cls: str) -> str:
        if cls not in self.classes:
            raise SceneError(f"class `{cls}` is not in {ONTOLOGY.name}")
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
        """Fail loudly unless the ontology (or MOUNTS, for objects that cannot be picked up) allows it."""
        if not self.affords(receptacle_cls, "receptacle"):
            raise SceneError(f"cannot place {cls} in {receptacle_cls}: {receptacle_cls} is not a receptacle in the ontology")
        if self.affords(cls, "pickupable"):
            allowed = self.classes[cls]["receptacles"]
            if receptacle_cls not in allowed:
                raise SceneError(f"cannot place {cls} in {receptacle_cls}: the ontology allows only "
                                 f"{', '.join(allowed) or 'no receptacle at all'}")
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
        lo, hi = receptacle.low()[1], receptacle.high()[1]
        if receptacle.cls in ON_TOP:
            return [(hi, hi + height)]
        inner_lo, inner_hi = lo + 0.02, hi - 0.02
        n = max(1, int((inner_hi - inner_lo) // 0.3))
        step = (inner_hi - inner_lo) / n
        return [(inner_lo + k * step, inner_lo + (k + 1) * step) for k in range(n) if step >= height]

    def blocked(self, candidate: Item, receptacle: Item) -> bool:
        """Whether the candidate box intersects anything but the receptacle and its ancestors."""
        allowed = {receptacle.id, *self.ancestors(receptacle.id)}
        probe = Item(candidate.id, candidate.cls, candidate.centroid, (candidate.size[0], candidate.size[1] + 0.02, candidate.size[2]))
        return any(boxes_overlap(probe, other) for other in self.items.values() if other.id not in allowed)

    def find_spot(self, receptacle: Item, dims: Vec, center: bool) -> tuple[Vec, Vec] | None:
        (x0, _, z0), (x1, _, z1) = receptacle.low(), receptacle.high()
        cx, cz = (x0 + x1) / 2, (z0 + z1) / 2
        levels = self.levels(receptacle, dims[1])
        for attempt in range(400):
            sx, sy, sz = dims if attempt % 2 == 0 else (dims[2], dims[1], dims[0])
            if not levels:
                return None
            bottom, _ = levels[0] if center else self.rng.choice(levels)
            y = bottom + sy / 2
            if center or sx + 0.04 > x1 - x0 or sz + 0.04 > z1 - z0:
                if not center and (sx > x1 - x0 or sz > z1 - z0):
                    continue
                x, z = cx, cz
            else:
                x = self.rng.uniform(x0 + sx / 2 + 0.02, x1 - sx / 2 - 0.02)
                z = self.rng.uniform(z0 + sz / 2 + 0.02, z1 - sz / 2 - 0.02)
            candidate = Item("?", "?", (x, y, z), (sx, sy, sz))
            if not self.blocked(candidate, receptacle):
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


# -- the scene ------------------------------------------------------------------------------------
def build_fixtures(scene: Scene) -> None:
    """Countertops, cabinets, drawers, appliances, furniture and wall fixtures (ids in creation order)."""
    add = scene.add
    # Countertops: back-left run with the sink, back-right run, and the island.
    add("CounterTop", (2.1, 0.9, 0.325), (2.4, 0.05, 0.65))
    add("CounterTop", (5.25, 0.9, 0.325), (1.5, 0.05, 0.65))
    add("CounterTop", (3.0, 0.4625, 1.6), (1.8, 0.925, 0.9))  # island, a solid block
    # Lower cabinets (one under the sink) with a drawer above each of the others.
    lower_columns = [(0.9, 1.3), (1.3, 1.7), (2.5, 2.9), (2.9, 3.3), (4.5, 5.0), (5.0, 5.5), (5.5, 6.0)]
    for x0, x1 in lower_columns:
        add("Cabinet", ((x0 + x1) / 2, 0.35, 0.31), (x1 - x0 - 0.02, 0.6, 0.58))
    add("Cabinet", (2.1, 0.25, 0.31), (0.78, 0.4, 0.58))  # under the sink
    for x0, x1 in ((0.9, 1.6), (2.6, 3.3), (4.5, 5.25), (5.25, 6.0)):  # upper cabinets
        add("Cabinet", ((x0 + x1) / 2, 1.85, 0.175), (x1 - x0 - 0.02, 0.7, 0.35))
    for x0, x1 in lower_columns:
        add("Drawer", ((x0 + x1) / 2, 0.775, 0.31), (x1 - x0 - 0.02, 0.15, 0.58))
    add("Fridge", (0.45, 0.9, 0.4), (0.85, 1.8, 0.78))
    # Sink set into CounterTop_0; the basin is in the sink, the faucet behind it (closer to the basin).
    add("Sink", (2.1, 0.7, 0.33), (0.8, 0.45, 0.6))
    add("SinkBasin", (2.1, 0.785, 0.35), (0.66, 0.17, 0.44), parent="Sink_0")
    add("Faucet", (2.1, 1.075, 0.06), (0.08, 0.3, 0.08), {"isToggled": False})
    # Stove between the two back runs: four burners in a row, each knob right in front of its burner.
    for x in (3.45, 3.75, 4.05, 4.35):
        add("StoveBurner", (x, 0.93, 0.3), (0.25, 0.02, 0.25), {"isToggled": False})
    for x in (3.45, 3.75, 4.05, 4.35):
        add("StoveKnob", (x, 0.85, 0.66), (0.05, 0.05, 0.03), {"isToggled": False})
    add("Microwave", (5.6, 1.075, 0.3), (0.5, 0.3, 0.4), {"isOpen": False, "isToggled": False}, parent="CounterTop_1")
    add("Toaster", (1.1, 1.025, 0.3), (0.28, 0.2, 0.18), {"isToggled": False}, parent="CounterTop_0")
    add("CoffeeMachine", (4.85, 1.1, 0.25), (0.25, 0.35, 0.3), {"isToggled": False}, parent="CounterTop_1")
    add("GarbageCan", (0.25, 0.3, 1.2), (0.35, 0.6, 0.35))
    add("Stool", (2.5, 0.35, 2.35), (0.35, 0.7, 0.35))
    add("Stool", (3.5, 0.35, 2.35), (0.35, 0.7, 0.35))
    add("DiningTable", (1.2, 0.3875, 3.8), (1.4, 0.775, 0.9))
    for x, z in ((0.9, 3.1), (1.5, 3.1), (1.2, 4.55)):
        add("Chair", (x, 0.45, z), (0.45, 0.9, 0.45))
    add("Window", (2.1, 1.7, 0.02), (0.9, 0.8, 0.04))
    add("Blinds", (2.1, 1.95, 0.055), (0.9, 0.3, 0.03), {"isOpen": True})
    add("LightSwitch", (5.98, 1.3, 4.2), (0.02, 0.12, 0.08), {"isToggled": True})
    add("Shelf", (0.15, 1.2, 2.4), (0.3, 0.03, 1.0))
    add("Shelf", (0.15, 1.6, 2.4), (0.3, 0.03, 1.0))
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
    """The objects TEACh tasks need, where the brief puts them."""
    place = scene.place
    lower = [f"Cabinet_{n}" for n in range(0, 7)]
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
    if scene.classes["PaperTowelRoll"]["receptacles"]:
        scene.place("PaperTowelRoll", "CounterTop_0")
        return
    counter = scene.items["CounterTop_0"]
    size = SIZES["PaperTowelRoll"]
    scene.add("PaperTowelRoll", (3.15, counter.high()[1] + size[1] / 2, 0.12), size)


def add_clutter(scene: Scene, total: int) -> None:
    """Seeded clutter on compatible, roomy receptacles until the scene has `total` instances.

    Classes are drawn without replacement from a bag holding each CLUTTER class up to its limit."""
    bag = [cls for cls, limit in CLUTTER for _ in range(limit)]
    scene.rng.shuffle(bag)
    while len(scene.items) < total:
        if not bag:
            raise SceneError(f"clutter ran out at {len(scene.items)} instances; raise the limits in CLUTTER")
        cls = bag.pop()
        allowed = set(scene.classes[cls]["receptacles"]) & CLUTTER_RECEPTACLES
        parents = sorted(i.id for i in scene.items.values() if i.cls in allowed and not _clutter_full(scene, i))
        if not parents:
            raise SceneError(f"no receptacle left for clutter {cls}")
        first_with_room(scene, cls, parents)


def _clutter_full(scene: Scene, receptacle: Item) -> bool:
    """Keep the garbage can and the fridge from filling up with clutter."""
    limit = {"GarbageCan": 1, "Fridge": 8}.get(receptacle.cls)
    return limit is not None and len(scene.children(receptacle.id)) >= limit


# -- checks ---------------------------------------------------------------------------------------
def check_scene(scene: Scene, full: bool) -> None:
    """Fail loudly on any broken rule of the brief."""
    check_ids(scene)
    check_states(scene)
    for item in scene.items.values():
        for parent in item.parents:
            scene.check_compatible(item.cls, scene.items[parent].cls)
    check_geometry(scene)
    check_knobs(scene)
    check_sink(scene)
    n = len(scene.items)
    if full and not MIN_INSTANCES <= n <= MAX_INSTANCES:
        raise SceneError(f"{n} instances; expected {MIN_INSTANCES} to {MAX_INSTANCES}")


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
        (x0, y0, z0), (x1, _, z1) = item.low(), item.high()
        if x0 < FLOOR_X[0] - 1e-6 or x1 > FLOOR_X[1] + 1e-6 or z0 < FLOOR_Z[0] - 1e-6 or z1 > FLOOR_Z[1] + 1e-6 or y0 < -1e-6:
            raise SceneError(f"{item.id} is outside the kitchen")
        for parent_id in item.parents:
            parent = scene.items[parent_id]
            (px0, py0, pz0), (px1, py1, pz1) = parent.low(), parent.high()
            x, y, z = item.centroid
            top = py1 + (item.size[1] if parent.cls in ON_TOP else 0.0)
            if not (px0 <= x <= px1 and pz0 <= z <= pz1 and py0 <= y <= top):
                raise SceneError(f"{item.id} at {item.centroid} is not in/on {parent_id}")
    for n, a in enumerate(items):
        for b in items[n + 1:]:
            related = b.id in scene.ancestors(a.id) or a.id in scene.ancestors(b.id)
            if not related and (a.cls, b.cls) not in OVERLAP_OK and (b.cls, a.cls) not in OVERLAP_OK and boxes_overlap(a, b):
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


def check_sink(scene: Scene) -> None:
    """The basin holds exactly one dirty plate, and every faucet is nearest the basin."""
    for basin in scene.of_class("SinkBasin"):
        contents = [scene.items[c] for c in scene.children(basin.id)]
        if len(contents) != 1 or contents[0].cls != "Plate" or not contents[0].states.get("isDirty"):
            raise SceneError(f"{basin.id} must hold exactly one dirty Plate, holds {[c.id for c in contents]}")
    sinks = scene.of_class("Sink") + scene.of_class("SinkBasin")
    for faucet in scene.of_class("Faucet"):
        if min(sinks, key=lambda s: _distance(faucet, s)).cls != "SinkBasin":
            raise SceneError(f"{faucet.id} is nearer the Sink than the SinkBasin")


# -- variants and output --------------------------------------------------------------------------
def make_unobserved(scene: Scene, rng: random.Random) -> None:
    """Remove the coffee machine, knives and mugs; hide ten objects in closed cabinets and drawers."""
    removed = {i.id for i in scene.items.values() if i.cls in {"CoffeeMachine", "Knife", "ButterKnife", "Mug"}}
    for ident in list(scene.items):
        if ident in removed or set(scene.ancestors(ident)) & removed:
            del scene.items[ident]
    hidden = sorted(i.id for i in scene.items.values()
                    if any(scene.items[p].cls in {"Cabinet", "Drawer"} and scene.items[p].states.get("isOpen") is False
                           for p in i.parents))
    if len(hidden) < UNOBSERVED_COUNT:
        raise SceneError(f"only {len(hidden)} objects in closed cabinets and drawers; need {UNOBSERVED_COUNT}")
    for ident in rng.sample(hidden, UNOBSERVED_COUNT):
        scene.items[ident].observed = False


def build_scene(seed: int, variant: str, classes: dict[str, dict[str, Any]]) -> Scene:
    rng = random.Random(seed)
    scene = Scene(classes, rng)
    build_fixtures(scene)
    build_objects(scene)
    add_clutter(scene, TOTAL_INSTANCES)
    check_scene(scene, full=True)
    if variant == "unobserved":
        make_unobserved(scene, random.Random(f"{seed}-unobserved"))
        check_scene(scene, full=False)
    return scene


def comment_for(variant: str, scene: Scene) -> str:
    n = len(scene.items)
    if variant == "unobserved":
        return (f"The example TEACh-size kitchen ({n} instances) without its coffee machine, knives and mugs, "
                f"which planners must Search for; {UNOBSERVED_COUNT} objects in closed cabinets and drawers are unobserved.")
    return (f"A TEACh-size AI2-THOR-style kitchen ({n} instances): countertops and an island, closed cabinets, drawers "
            "and fridge with contents, a sink basin holding one dirty plate, a four-burner stove, appliances and clutter.")


def to_json_text(scene: Scene, variant: str) -> str:
    """The world-state file, one instance per line (like examples/coffee_small.json)."""
    head = {"schema_version": SCHEMA_VERSION, "domain": "teach", "comment": comment_for(variant, scene),
            "agent": {"position": list(AGENT_POSITION), "heading": 0, "holding": None}}
    lines = ["{"] + [f" {json.dumps(k)}: {json.dumps(v)}," for k, v in head.items()]
    lines.append(' "instances": [')
    entries = [f"  {json.dumps(item.to_json())}" for item in scene.items.values()]
    lines.append(",\n".join(entries))
    lines += [" ]", "}"]
    return "\n".join(lines) + "\n"


def parse_args(argv: Sequence[str] | None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--seed", type=int, default=0, help="seed for clutter and positions (default 0)")
    parser.add_argument("--out", type=Path, default=REPO_ROOT / "examples" / "kitchen.json", help="output JSON file")
    parser.add_argument("--variant", choices=("full", "unobserved"), default="full",
                        help="`full` (default) or `unobserved` (no coffee machine, knives or mugs; hidden objects)")
    return parser.parse_args(argv)


def main(argv: Sequence[str] | None = None) -> int:
    args = parse_args(argv)
    try:
        scene = build_scene(args.seed, args.variant, load_classes())
    except SceneError as error:
        print(f"make_example_kitchen: {error}", file=sys.stderr)
        return 1
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(to_json_text(scene, args.variant))
    print(f"wrote {args.out}: {len(scene.items)} instances")
    return 0


if __name__ == "__main__":
    sys.exit(main())
