"""The unobserved variant (danli_plan.sim.kitchen_unobserved): classes removed with their contents, objects
in closed cabinets and drawers hidden."""

from __future__ import annotations

import random

import pytest

from danli_plan.domain import DomainSpec
from danli_plan.sim.kitchen_example import build_example_scene
from danli_plan.sim.kitchen_unobserved import (
    REMOVED_WHEN_UNOBSERVED,
    UNOBSERVED_COUNT,
    closed_away,
    make_unobserved,
)
from danli_plan.sim.placement import SceneError


def test_the_variant_removes_classes_and_hides_objects_in_closed_containers(teach: DomainSpec) -> None:
    scene = build_example_scene(0, "full", teach.ontology)
    closed = closed_away(scene)
    make_unobserved(scene, random.Random(1))
    assert not {b.cls for b in scene.bodies.values()} & REMOVED_WHEN_UNOBSERVED
    hidden = [b.id for b in scene.bodies.values() if not b.observed]
    assert len(hidden) == UNOBSERVED_COUNT and set(hidden) <= set(closed)
    for ident in hidden:
        parent = scene.bodies[scene.bodies[ident].parents[0]]
        assert parent.cls in ("Cabinet", "Drawer") and parent.states["isOpen"] is False


def test_too_few_closed_away_objects_is_an_error(teach: DomainSpec) -> None:
    scene = build_example_scene(0, "full", teach.ontology)
    for ident in closed_away(scene)[UNOBSERVED_COUNT - 5:]:
        del scene.bodies[ident]
    with pytest.raises(SceneError, match="objects in closed cabinets and drawers; need 10"):
        make_unobserved(scene, random.Random(1))
