"""The unobserved variant of a kitchen: without the coffee machine, the knives and the mugs (planners must
search for them), and with objects in closed containers marked ``"observed": false``."""

from __future__ import annotations

import random

from danli_plan.sim.placement import SceneBuilder, SceneError

UNOBSERVED_COUNT = 10
REMOVED_WHEN_UNOBSERVED = frozenset({"CoffeeMachine", "Knife", "ButterKnife", "Mug"})


def remove_unobserved_classes(scene: SceneBuilder) -> None:
    """Remove the instances of REMOVED_WHEN_UNOBSERVED classes and everything in or on them."""
    removed = {i.id for i in scene.bodies.values() if i.cls in REMOVED_WHEN_UNOBSERVED}
    for ident in list(scene.bodies):
        if ident in removed or set(scene.ancestors(ident)) & removed:
            del scene.bodies[ident]


def closed_away(scene: SceneBuilder, containers: frozenset[str] = frozenset({"Cabinet", "Drawer"})) -> list[str]:
    """Ids of the instances directly inside a closed container of the given classes, sorted."""
    return sorted(i.id for i in scene.bodies.values()
                  if any(scene.bodies[p].cls in containers and scene.bodies[p].states.get("isOpen") is False
                         for p in i.parents))


def make_unobserved(scene: SceneBuilder, rng: random.Random) -> None:
    """Remove the coffee machine, knives and mugs; hide ten objects in closed cabinets and drawers."""
    remove_unobserved_classes(scene)
    hidden = closed_away(scene)
    if len(hidden) < UNOBSERVED_COUNT:
        raise SceneError(f"only {len(hidden)} objects in closed cabinets and drawers; need {UNOBSERVED_COUNT}")
    for ident in rng.sample(hidden, UNOBSERVED_COUNT):
        scene.bodies[ident].observed = False
