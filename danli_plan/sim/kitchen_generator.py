"""Seeded variations of the example kitchen: an instance count drawn in [lo, hi], reached by varying the
optional fixtures (cabinets, drawers, burners, chairs, stools, shelves), the number of dishes, utensils and
food items, and the amount of clutter; and varied initial states (dirty dishes, what the sink basin holds, a
filled cup or bottle, a mug of coffee, open cabinets, objects in closed cabinets and the fridge, some of them
unobserved). Every scene keeps at least one instance of each class TEACh tasks need (`CORE_OBJECTS`), so the
subgoals of `danli_plan.problem_sets` can be planned.
"""

from __future__ import annotations

import random
from dataclasses import dataclass, replace

from danli_plan.ontology import Ontology
from danli_plan.sim.kitchen_clutter import add_generated_clutter
from danli_plan.sim.kitchen_layout import (
    BURNER_XS,
    CHAIR_SPOTS,
    LOWER_COLUMNS,
    SHELF_YS,
    STOOL_XS,
    UPPER_COLUMNS,
    KitchenLayout,
    add_paper_towel_roll,
    build_fixtures,
)
from danli_plan.sim.kitchen_unobserved import (
    UNOBSERVED_COUNT,
    closed_away,
    remove_unobserved_classes,
)
from danli_plan.sim.placement import NoRoom, SceneBuilder, SceneError, first_with_room
from danli_plan.sim.scene_checks import check_scene


def _subset(rng: random.Random, size: int, k: int) -> tuple[int, ...]:
    return tuple(sorted(rng.sample(range(size), max(0, min(size, k)))))


def _scaled(rng: random.Random, low: int, high: int, scale: float) -> int:
    """An integer in [low, high] near low + scale * (high - low), give or take one."""
    value = round(low + scale * (high - low) + rng.uniform(-1.0, 1.0))
    return max(low, min(high, value))


@dataclass
class KitchenPlan:
    """What a generated kitchen will hold, drawn before anything is placed (so the count is known)."""

    layout: KitchenLayout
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
WATER = {"isFilledWithLiquid": True, "simbotIsFilledWithWater": True}
COFFEE = {"isFilledWithLiquid": True, "simbotIsFilledWithCoffee": True}
MAX_UNOBSERVED_GENERATED = 5


def _draw_plan(rng: random.Random, target: int, scale: float) -> KitchenPlan:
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
    layout = KitchenLayout(lower, upper, drawers, burners, stools, chairs, shelves, states)
    extras = {cls: _scaled(rng, 0, most, scale) if rng.random() < 0.5 + 0.5 * scale else 0 for cls, most in EXTRAS.items()}
    basin = rng.choice((*BASIN_DISHES, "Plate", None))
    optional = tuple(cls for cls in OPTIONAL_OBJECTS if rng.random() < 0.3 + 0.6 * scale)
    plan = KitchenPlan(layout, extras, basin, optional)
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


def _smaller_layout(layout: KitchenLayout) -> KitchenLayout | None:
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

    def __init__(self, scene: SceneBuilder, rng: random.Random) -> None:
        self.scene, self.rng = scene, rng

    def ids(self, *classes: str) -> list[str]:
        return [i.id for i in self.scene.bodies.values() if i.cls in classes]

    def put(self, cls: str, states: dict[str, bool] | None = None) -> str:
        """Place `cls` in one of its homes (the ontology's `placement.homes`; a seeded choice of class, then of instance with room)."""
        homes = [h for h in self.scene.ontology.placement.homes[cls] if h in self.scene.receptacles(cls) and self.ids(h)]
        self.rng.shuffle(homes)
        for home in homes:
            parents = [p for p in self.ids(home) if not (home == "Fridge" and len(self.scene.children(p)) >= 12)]
            try:
                return first_with_room(self.scene, cls, parents, states=states)
            except NoRoom:
                continue
        raise NoRoom(f"no room for a {cls} in any of {', '.join(self.scene.ontology.placement.homes[cls])}")

    def dirty(self, cls: str) -> dict[str, bool]:
        return {"isDirty": True} if cls in DISHES and self.rng.random() < 0.3 else {}

    def build(self, plan: KitchenPlan) -> None:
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
                elif (cls == "Bottle" and k == 0 and rng.random() < 0.75) or (cls in ("Bowl", "Pot") and rng.random() < 0.1):
                    states.update(WATER)
                self.put(cls, states)
        for cls in plan.optional:  # an optional object whose homes are full is left out
            try:
                self.put(cls)
            except NoRoom:
                continue

    def hide(self, most: int) -> None:
        """Mark a seeded few of the objects in closed cabinets, drawers and the fridge unobserved."""
        hidden = closed_away(self.scene, frozenset({"Cabinet", "Drawer", "Fridge"}))
        k = self.rng.randint(0, min(most, len(hidden)))
        for ident in self.rng.sample(hidden, k):
            self.scene.bodies[ident].observed = False


def build_generated_scene(seed: int, variant: str, objects: tuple[int, int], ontology: Ontology) -> SceneBuilder:
    """A seeded variation of the example kitchen with between objects[0] and objects[1] instances."""
    lo, hi = objects
    rng = random.Random(f"kitchen-{seed}-{lo}-{hi}")
    target = rng.randint(lo, hi)
    scale = min(1.0, max(0.0, (target - 60) / 70))  # 0 for a 60-instance kitchen, 1 for 130 and more
    plan = _draw_plan(rng, target, scale)
    if plan.count() > target:
        raise SceneError(f"objects={objects}: a generated kitchen has at least {plan.count()} instances "
                         f"(fixtures and the objects tasks need); ask for more")
    scene = SceneBuilder(ontology, rng)
    build_fixtures(scene, plan.layout)
    builder = _Generated(scene, rng)
    builder.build(plan)
    if variant == "unobserved":
        remove_unobserved_classes(scene)
    add_generated_clutter(scene, target)
    builder.hide(UNOBSERVED_COUNT if variant == "unobserved" else MAX_UNOBSERVED_GENERATED)
    check_scene(scene, objects, example_sink=False)
    return scene


