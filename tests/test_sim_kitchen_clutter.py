"""Kitchen clutter (danli_plan.sim.kitchen_clutter): seeded, up to a total, on the receptacles it may use."""

from __future__ import annotations

import random

import pytest

from danli_plan.domain import DomainSpec
from danli_plan.sim.kitchen_clutter import (
    CLUTTER,
    CLUTTER_RECEPTACLES,
    add_clutter,
    add_generated_clutter,
)
from danli_plan.sim.kitchen_layout import KitchenLayout, build_fixtures
from danli_plan.sim.placement import SceneBuilder, SceneError


def fixtures(teach: DomainSpec, seed: int) -> SceneBuilder:
    scene = SceneBuilder(teach.ontology, random.Random(seed))
    build_fixtures(scene, KitchenLayout())
    return scene


def test_clutter_fills_up_to_the_total_on_allowed_receptacles(teach: DomainSpec) -> None:
    scene = fixtures(teach, 3)
    before = set(scene.bodies)
    add_clutter(scene, len(before) + 20)
    added = [b for ident, b in scene.bodies.items() if ident not in before]
    assert len(added) == 20
    limits = dict(CLUTTER)
    for body in added:
        assert body.cls in limits and scene.bodies[body.parents[0]].cls in CLUTTER_RECEPTACLES
    assert all(sum(b.cls == cls for b in added) <= limits[cls] for cls in limits)
    assert sum(scene.bodies[b.parents[0]].cls == "GarbageCan" for b in added) <= 1


def test_the_bag_running_out_is_an_error(teach: DomainSpec) -> None:
    scene = fixtures(teach, 3)
    with pytest.raises(SceneError, match="clutter ran out"):
        add_clutter(scene, len(scene.bodies) + sum(limit for _, limit in CLUTTER) + 1)
    scene = fixtures(teach, 3)
    add_generated_clutter(scene, len(scene.bodies) + sum(limit for _, limit in CLUTTER) + 1)  # a bigger bag
