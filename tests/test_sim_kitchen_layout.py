"""The kitchen's fixtures (danli_plan.sim.kitchen_layout): what a layout has is what gets built."""

from __future__ import annotations

import random

from danli_plan.domain import DomainSpec
from danli_plan.sim.kitchen_layout import (
    KitchenLayout,
    add_paper_towel_roll,
    build_fixtures,
)
from danli_plan.sim.placement import SceneBuilder


def build(teach: DomainSpec, layout: KitchenLayout) -> SceneBuilder:
    scene = SceneBuilder(teach.ontology, random.Random(0))
    build_fixtures(scene, layout)
    return scene


def test_fixture_count_counts_what_build_fixtures_builds(teach: DomainSpec) -> None:
    for layout in (KitchenLayout(), KitchenLayout(lower=(0, 2, 4), upper=(1,), drawers=(0, 2), burners=(0, 1),
                                                  stools=(), chairs=(3,), shelves=(0,))):
        scene = build(teach, layout)
        assert len(scene.bodies) == layout.fixture_count()
        assert len(scene.of_class("StoveBurner")) == len(scene.of_class("StoveKnob")) == len(layout.burners)
        assert len(scene.of_class("Cabinet")) == len(layout.lower) + 1 + len(layout.upper)  # one under the sink


def test_layout_states_override_the_fixtures_defaults(teach: DomainSpec) -> None:
    scene = build(teach, KitchenLayout(states={"Cabinet_1": {"isOpen": True}, "Blinds_0": {"isOpen": False}}))
    assert scene.bodies["Cabinet_1"].states["isOpen"] and not scene.bodies["Cabinet_0"].states["isOpen"]
    assert scene.bodies["Blinds_0"].states == {"isOpen": False}
    assert scene.bodies["SinkBasin_0"].parents == ["Sink_0"]


def test_the_paper_towel_roll_stands_on_the_first_counter(teach: DomainSpec) -> None:
    scene = build(teach, KitchenLayout())
    add_paper_towel_roll(scene)
    roll, counter = scene.bodies["PaperTowelRoll_0"], scene.bodies["CounterTop_0"]
    assert roll.parents == ["CounterTop_0"] and abs(roll.box[0][1] - counter.box[1][1]) < 1e-3
