"""Where an object is, the way a TEACh commander says it: the receptacle it is in or on, how high that is
(the top cabinet, the bottom drawer), and a landmark near it with a relation (left of the stove, above the
fridge, under the sink, by the coffee maker).

Everything is read from the world's instances (parents, centroids); left and right are as seen by someone
who faces the receptacle from the middle of the room. The words and landmark classes are data
(`domains/teach/commander_talk.json`, loaded by danli_plan.sim.commander_talk).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from enum import Enum

from danli_plan.domain import DomainSpec
from danli_plan.world import Instance, Vector, WorldState, horizontal_distance

NEAR = 1.2
"""Landmarks farther than this (metres, on the floor plane) from the receptacle are not named."""
SIDE = 0.25
"""How far (metres) sideways a receptacle must be from its landmark to be called left or right of it."""


class Relation(Enum):
    """How a receptacle stands to its landmark."""

    ABOVE = "above"
    UNDER = "under"
    LEFT = "left of"
    RIGHT = "right of"
    NEXT_TO = "next to"


@dataclass(frozen=True)
class Landmark:
    """An instance near a receptacle and how the receptacle stands to it."""

    id: str
    class_name: str
    relation: Relation


@dataclass(frozen=True)
class Heights:
    """Receptacles of these classes above `top` (centroid height, metres) are the top ones, below `bottom` the
    bottom ones (the top cabinet, the bottom drawer)."""

    top: float
    bottom: float
    classes: tuple[str, ...]


@dataclass(frozen=True)
class Place:
    """Where an instance is: its receptacle (`on` or `in` it), how high that is, and a landmark near it."""

    instance: str
    receptacle: str
    receptacle_class: str
    preposition: str
    height: str | None
    landmark: Landmark | None
    openable: bool


def place_of(world: WorldState, instance_id: str, domain: DomainSpec, landmarks: Sequence[str],
             heights: Heights) -> Place | None:
    """Where `instance_id` is in `world` (its first parent); None when it stands on nothing or is unknown."""
    instance = world.by_id.get(instance_id)
    if instance is None or not instance.parents or instance.parents[0] not in world.by_id:
        return None
    receptacle = world.by_id[instance.parents[0]]
    preposition = domain.ontology.placement.preposition(receptacle.class_name)
    height = None
    if receptacle.centroid is not None and receptacle.class_name in heights.classes:
        y = receptacle.centroid[1]
        height = "top" if y > heights.top else "bottom" if y < heights.bottom else None
    openable = domain.ontology.has_class(receptacle.class_name) and domain.ontology.affords(receptacle.class_name, "openable")
    return Place(instance_id, receptacle.id, receptacle.class_name, preposition, height,
                 _landmark(world, receptacle, instance, landmarks), openable)


def _landmark(world: WorldState, receptacle: Instance, instance: Instance, classes: Sequence[str]) -> Landmark | None:
    """The landmark nearest the instance (a counter is long: the paper towels by the tomato, not the counter's
    middle), none of its own receptacles or contents."""
    at = instance.centroid or receptacle.centroid
    if at is None:
        return None
    skip = {receptacle.id, instance.id, *world.ancestors(receptacle.id)}
    marks = [i for i in world.instances if i.class_name in classes and i.class_name != receptacle.class_name
             and i.id not in skip and i.centroid is not None and instance.id not in world.ancestors(i.id)]
    if not marks:
        return None
    mark = min(marks, key=lambda i: (horizontal_distance(at, _centroid(i)), i.id))
    if horizontal_distance(at, _centroid(mark)) > NEAR:
        return None
    return Landmark(mark.id, mark.class_name, _relation(at, _centroid(mark), _room_centre(world)))


def _centroid(instance: Instance) -> Vector:
    assert instance.centroid is not None
    return instance.centroid


def _room_centre(world: WorldState) -> Vector:
    points = [i.centroid for i in world.instances if i.centroid is not None]
    return (sum(p[0] for p in points) / len(points), 0.0, sum(p[2] for p in points) / len(points))


def _relation(at: Vector, mark: Vector, centre: Vector) -> Relation:
    """The receptacle at `at` against the landmark at `mark`, for a viewer facing `at` from `centre`."""
    if horizontal_distance(at, mark) < 0.45 and abs(at[1] - mark[1]) > 0.3:
        return Relation.ABOVE if at[1] > mark[1] else Relation.UNDER
    fx, fz = at[0] - centre[0], at[2] - centre[2]
    norm = math.hypot(fx, fz) or 1.0
    side = ((at[0] - mark[0]) * fz - (at[2] - mark[2]) * fx) / norm  # along the viewer's right, (fz, 0, -fx)
    return Relation.RIGHT if side > SIDE else Relation.LEFT if side < -SIDE else Relation.NEXT_TO


def destination_preposition(domain: DomainSpec, destination: str) -> str:
    """How a step says where it puts things: as a receptacle class is said, and "on" the tables and the plate
    (destination groups and the dish food is served on)."""
    return "on" if destination in ("Tables", "Plate") else domain.ontology.placement.preposition(destination)


def place_words(place: Place, name: Callable[[str], str], pick: Callable[[Sequence[str]], str], detail: float) -> str:
    """`place` in words (`in the top cabinet left of the stove`); `detail` (0 to 1, drawn by the caller) says
    how much: the receptacle alone, with its height, or with its landmark too."""
    words = [place.preposition, "the"]
    if place.height and detail > 0.4:
        words.append(pick((place.height, "upper" if place.height == "top" else "lower")))
    words.append(name(place.receptacle_class))
    if place.landmark is not None and detail > 0.55:
        words.extend([place.landmark.relation.value, "the", name(place.landmark.class_name)])
    return " ".join(words)
