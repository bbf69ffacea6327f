"""Where an object is in a commander's words: its receptacle, how high it is, a landmark and the side it is on,
as seen by someone facing the wall from the middle of the room."""

from __future__ import annotations

from danli_plan.domain import DomainSpec
from danli_plan.sim.spoken_places import Heights, Relation, place_of, place_words
from danli_plan.world import Instance, WorldState

LANDMARKS = ("StoveBurner", "DiningTable")
HEIGHTS = Heights(1.4, 0.55, ("Cabinet", "Drawer", "Shelf"))


def _kitchen() -> WorldState:
    """A wall of units at x = 3 (the stove in the middle at z = 2, a drawer each side, a cabinet above), a table
    across the room: a viewer in the middle faces +x, so -z is to the right."""
    def at(ident: str, x: float, y: float, z: float, *parents: str) -> Instance:
        return Instance(ident, ident.split("_")[0], parents=parents, centroid=(x, y, z), size=(0.4, 0.4, 0.4))

    return WorldState((at("StoveBurner_0", 3.0, 0.9, 2.0), at("Cabinet_0", 3.0, 1.8, 2.0), at("Drawer_0", 3.0, 0.7, 1.4),
                       at("Drawer_1", 3.0, 0.7, 2.6), at("Knife_0", 3.0, 0.7, 1.4, "Drawer_0"),
                       at("Fork_0", 3.0, 0.7, 2.6, "Drawer_1"), at("Mug_0", 3.0, 1.8, 2.0, "Cabinet_0"),
                       at("DiningTable_0", 0.0, 0.4, 2.0), at("Chair_0", -1.0, 0.4, 2.0), at("Apple_0", 0.0, 0.8, 2.0, "DiningTable_0")))


def test_the_side_of_a_landmark_is_the_viewers(teach: DomainSpec) -> None:
    world = _kitchen()
    knife, fork = place_of(world, "Knife_0", teach, LANDMARKS, HEIGHTS), place_of(world, "Fork_0", teach, LANDMARKS, HEIGHTS)
    assert knife is not None and fork is not None
    assert (knife.receptacle, knife.preposition, knife.openable) == ("Drawer_0", "in", True)
    assert knife.landmark is not None and (knife.landmark.id, knife.landmark.relation) == ("StoveBurner_0", Relation.RIGHT)
    assert fork.landmark is not None and fork.landmark.relation is Relation.LEFT


def test_a_high_cabinet_over_a_landmark_is_the_top_one_above_it(teach: DomainSpec) -> None:
    mug = place_of(_kitchen(), "Mug_0", teach, LANDMARKS, HEIGHTS)
    assert mug is not None and mug.height == "top"
    assert mug.landmark is not None and mug.landmark.relation is Relation.ABOVE
    words = {"Cabinet": "cabinet", "StoveBurner": "stove"}
    assert place_words(mug, words.__getitem__, lambda options: options[0], 1.0) == "in the top cabinet above the stove"
    assert place_words(mug, words.__getitem__, lambda options: options[0], 0.0) == "in the cabinet"


def test_a_surface_is_on_and_a_landmark_is_never_its_own_receptacle(teach: DomainSpec) -> None:
    apple = place_of(_kitchen(), "Apple_0", teach, LANDMARKS, HEIGHTS)
    assert apple is not None and (apple.receptacle, apple.preposition, apple.height, apple.landmark) == \
        ("DiningTable_0", "on", None, None)


def test_what_stands_on_nothing_has_no_place(teach: DomainSpec) -> None:
    world = _kitchen()
    assert place_of(world, "DiningTable_0", teach, LANDMARKS, HEIGHTS) is None
    assert place_of(world, "Spoon_9", teach, LANDMARKS, HEIGHTS) is None
