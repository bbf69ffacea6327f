"""The one box type and placement engine (danli_plan.sim.placement): boxes, compatibility, seeded spots for
the scene builders and resting spots for the simulator's Place."""

from __future__ import annotations

import random

import pytest

from danli_plan.domain import DomainSpec
from danli_plan.sim.placement import (
    SPOT_STEP,
    Body,
    NoRoom,
    SceneBuilder,
    SceneError,
    first_with_room,
    overlap,
    resting_levels,
    resting_spot,
)


@pytest.fixture()
def builder(teach: DomainSpec) -> SceneBuilder:
    scene = SceneBuilder(teach.ontology, random.Random(0))
    scene.add("CounterTop", (1.0, 0.9, 1.0), (1.0, 0.05, 0.6))
    scene.add("Cabinet", (3.0, 0.35, 1.0), (0.5, 0.6, 0.5), {"isOpen": False})
    return scene


def test_a_body_at_a_centre_has_its_corners_and_world_state_entry() -> None:
    body = Body.at("Mug_0", "Mug", (1.0, 0.5, 2.0), (0.2, 0.1, 0.4), {"isDirty": True}, ["CounterTop_0"])
    assert body.box == ((0.9, 0.45, 1.8), (1.1, 0.55, 2.2))
    assert body.to_json() == {"id": "Mug_0", "class": "Mug", "states": {"isDirty": True}, "parents": ["CounterTop_0"],
                              "centroid": [1.0, 0.5, 2.0], "size": [0.2, 0.1, 0.4]}
    assert Body("Ghost_0", "Mug").lo is None


def test_boxes_that_only_touch_do_not_overlap() -> None:
    assert overlap((0.0, 0.0, 0.0), (1.0, 1.0, 1.0), (0.5, 0.5, 0.5), (2.0, 2.0, 2.0))
    assert not overlap((0.0, 0.0, 0.0), (1.0, 1.0, 1.0), (1.0, 0.0, 0.0), (2.0, 1.0, 1.0))


def test_placed_objects_stand_on_top_of_counters_and_inside_cabinets(builder: SceneBuilder) -> None:
    mug = builder.bodies[builder.place("Mug", "CounterTop_0")]
    counter = builder.bodies["CounterTop_0"]
    assert mug.box[0][1] == pytest.approx(counter.box[1][1], abs=1e-3)
    assert mug.states == {"isDirty": False, "isFilledWithLiquid": False}  # the false states its class affords
    bowl = builder.bodies[builder.place("Bowl", "Cabinet_0")]
    cabinet = builder.bodies["Cabinet_0"]
    assert cabinet.box[0][1] < bowl.box[0][1] and bowl.box[1][1] < cabinet.box[1][1]
    assert builder.ancestors(mug.id) == ["CounterTop_0"] and builder.children("CounterTop_0") == [mug.id]


def test_placements_the_ontology_does_not_allow_are_scene_errors(builder: SceneBuilder) -> None:
    builder.add("Apple", (1.0, 1.0, 1.0), (0.1, 0.1, 0.1))
    with pytest.raises(SceneError, match="cannot place Mug in Apple: Apple is not a receptacle"):
        builder.place("Mug", "Apple_0")
    with pytest.raises(SceneError, match="cannot place Mug in Toaster: the ontology allows only Cabinet, CoffeeMachine"):
        builder.check_compatible("Mug", "Toaster")
    with pytest.raises(SceneError, match="cannot place Fridge in CounterTop: Fridge cannot be picked up"):
        builder.add("Fridge", (1.0, 1.0, 1.0), (0.5, 1.0, 0.5), parent="CounterTop_0")
    builder.add("Toaster", (1.2, 1.0, 1.0), (0.2, 0.2, 0.2), parent="CounterTop_0")  # a mount the ontology lists


def test_a_full_receptacle_has_no_room(builder: SceneBuilder) -> None:
    with pytest.raises(NoRoom, match="no free spot for a Pan"):
        builder.place("Pan", "Cabinet_0", size=(0.6, 0.07, 0.6))
    with pytest.raises(NoRoom, match="no room for a Pan in any of Cabinet_0"):
        first_with_room(builder, "Pan", ["Cabinet_0"], size=(0.6, 0.07, 0.6))


def test_the_same_seed_places_at_the_same_spot(teach: DomainSpec) -> None:
    spots = []
    for _ in range(2):
        scene = SceneBuilder(teach.ontology, random.Random(7))
        scene.add("CounterTop", (1.0, 0.9, 1.0), (1.0, 0.05, 0.6))
        spots.append([scene.bodies[scene.place("Apple", "CounterTop_0")].box for _ in range(5)])
    assert spots[0] == spots[1] and len(set(spots[0])) == 5


def test_resting_spots_are_central_first_and_stack_on_what_is_there() -> None:
    counter = Body.at("CounterTop_0", "CounterTop", (1.0, 0.9, 1.0), (1.0, 0.05, 0.6))
    assert resting_levels(counter, inside=False, openable=False) == [counter.box[1][1]]
    size = (0.2, 0.1, 0.2)
    top = counter.box[1][1]
    x, y, z = resting_spot(counter, size, [top], 2.0, [], []) or (0.0, 0.0, 0.0)
    assert abs(x - 1.0) < SPOT_STEP and abs(z - 1.0) < SPOT_STEP and y == round(top + 0.05, 4)
    # A plate across the whole counter: a box rests on it if it may be stacked on, else nowhere.
    plate = Body.at("Plate_0", "Plate", (1.0, top + 0.01, 1.0), (1.0, 0.02, 0.6))
    assert resting_spot(counter, size, [top], 2.0, [plate], [True]) == (x, round(top + 0.02 + 0.05, 4), z)
    assert resting_spot(counter, size, [top], 2.0, [plate], [False]) is None
    assert resting_spot(counter, size, [top], top + 0.05, [], []) is None  # under a ceiling too low


def test_tall_cupboards_with_doors_have_a_second_level() -> None:
    fridge = Body.at("Fridge_0", "Fridge", (0.5, 0.9, 0.5), (0.8, 1.8, 0.8))
    assert resting_levels(fridge, inside=True, openable=True) == [pytest.approx(0.02), pytest.approx(0.9)]
    assert resting_levels(fridge, inside=True, openable=False) == [pytest.approx(0.02)]
