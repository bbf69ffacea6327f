"""Seeded clutter for the generated kitchens: kitchen-plausible things on compatible, roomy receptacles."""

from __future__ import annotations

from danli_plan.sim.placement import (
    Body,
    NoRoom,
    SceneBuilder,
    SceneError,
    first_with_room,
)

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


def clutter_parents(scene: SceneBuilder, cls: str) -> list[str]:
    allowed = scene.receptacles(cls) & CLUTTER_RECEPTACLES
    return sorted(i.id for i in scene.bodies.values() if i.cls in allowed and not clutter_full(scene, i))


def add_clutter(scene: SceneBuilder, total: int) -> None:
    """Seeded clutter on compatible, roomy receptacles until the scene has `total` instances.

    Classes are drawn without replacement from a bag holding each CLUTTER class up to its limit."""
    bag = [cls for cls, limit in CLUTTER for _ in range(limit)]
    scene.rng.shuffle(bag)
    while len(scene.bodies) < total:
        if not bag:
            raise SceneError(f"clutter ran out at {len(scene.bodies)} instances; raise the limits in CLUTTER")
        cls = bag.pop()
        parents = clutter_parents(scene, cls)
        if not parents:
            raise SceneError(f"no receptacle left for clutter {cls}")
        first_with_room(scene, cls, parents)


def clutter_full(scene: SceneBuilder, receptacle: Body) -> bool:
    """Keep the garbage can and the fridge from filling up with clutter."""
    limit = {"GarbageCan": 1, "Fridge": 8}.get(receptacle.cls)
    return limit is not None and len(scene.children(receptacle.id)) >= limit


def add_generated_clutter(scene: SceneBuilder, total: int) -> None:
    """Like add_clutter, from a bag GENERATED_CLUTTER_FACTOR times bigger, skipping a class that finds no room."""
    bag = [cls for cls, limit in CLUTTER for _ in range(limit * GENERATED_CLUTTER_FACTOR)]
    scene.rng.shuffle(bag)
    while len(scene.bodies) < total:
        if not bag:
            raise SceneError(f"clutter ran out at {len(scene.bodies)} instances (wanted {total}); "
                             "ask for fewer objects")
        cls = bag.pop()
        parents = clutter_parents(scene, cls)
        if parents:
            try:
                first_with_room(scene, cls, parents)
            except NoRoom:
                continue
