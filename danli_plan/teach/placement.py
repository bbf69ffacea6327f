"""Parents that an EDH instance does not give, inferred from geometry and the ontology's compatibility table:
the receptacle an object rests on or in is the nearest compatible one below it.

A receptacle supports an object when the object's floor point lies over its footprint (widened by
`FOOTPRINT_TOLERANCE`) and the object's bottom lies between the receptacle's bottom and a little above its
top; among those, the one whose top (or, for an object inside it, whose bottom) is nearest below the object
wins, the smaller box on a tie (a mug on a plate on a counter rests on the plate). Counters are long and
their boxes here are only defaults, so an object no footprint covers may still rest on a surface at its
height (`SURFACE_HEIGHT_TOLERANCE`) within `SURFACE_REACH`. Real players leave things where the table does
not expect them (a butter knife in a cabinet): an object inside the box of a receptacle the table does not
list for it is put in that one, and said so. Anything else fits nothing and is reported.
"""

from __future__ import annotations

import enum
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

from danli_plan.ontology import Ontology
from danli_plan.teach.geometry import Box

FOOTPRINT_TOLERANCE = 0.15
"""Metres an object's centre may lie beyond a receptacle's footprint (default boxes are approximate)."""
BELOW_TOLERANCE = 0.08
"""Metres an object's bottom may sink below a receptacle's bottom or top and still rest in or on it."""
ABOVE_TOLERANCE = 0.2
"""Metres an object's bottom may float above a receptacle's top and still rest on it."""
SURFACE_HEIGHT_TOLERANCE = 0.06
SURFACE_REACH = 2.5
FLOOR_HEIGHT = 0.06
"""Objects whose bottom is this low stand on the floor, which is no receptacle: no parent, no failure."""


class ParentSource(enum.Enum):
    """How an instance's parent was found."""

    GIVEN = "given"
    """The record's `parentReceptacles` or `simbotLastParentReceptacle`."""
    PART = "part"
    """Its objectId makes it part of another object (`Sink|...|SinkBasin` is in its sink)."""
    HISTORY = "history"
    """The action history placed it there."""
    FOOTPRINT = "footprint"
    """Inferred: a compatible receptacle whose box supports it."""
    SURFACE = "surface"
    """Inferred: a compatible surface at its height, nearby (no footprint covers it)."""
    CONTAINER = "container"
    """Inferred: inside the box of a receptacle the compatibility table does not list for its class."""
    FLOOR = "floor"
    """It stands on the floor."""
    NONE = "none"
    """Fits nothing: reported."""


@dataclass(frozen=True)
class Placed:
    """An object to place: its instance id, class and box."""

    ident: str
    class_name: str
    box: Box


@dataclass(frozen=True)
class ParentGuess:
    parent: str | None
    source: ParentSource


def infer_parent(item: Placed, receptacles: Sequence[Placed], ontology: Ontology, holds_inside: frozenset[str],
                 excluded: Iterable[str] = ()) -> ParentGuess:
    """The receptacle `item` rests on or in, from `receptacles` (compatible classes only; `excluded` ids,
    such as the item's own children, never); `holds_inside` are the receptacle classes whose contents rest
    inside their box (the others carry things on top)."""
    compatible = set(ontology.classes[item.class_name].receptacles) if item.class_name in ontology.classes else set()
    skip = {item.ident, *excluded}
    candidates = [r for r in receptacles if r.class_name in compatible and r.ident not in skip]
    guess = _supported(item, candidates, holds_inside)
    if guess is not None:
        return guess
    x, bottom, z = item.box.centre[0], item.box.lo[1], item.box.centre[2]
    surfaces = [(r.box.footprint_distance(x, z), r.ident) for r in candidates
                if abs(bottom - r.box.hi[1]) <= SURFACE_HEIGHT_TOLERANCE and r.box.footprint_distance(x, z) <= SURFACE_REACH]
    if surfaces:
        return ParentGuess(min(surfaces)[1], ParentSource.SURFACE)
    around = [r for r in receptacles if r.ident not in skip and r.class_name not in compatible
              and r.box.lo[1] - BELOW_TOLERANCE <= bottom < r.box.hi[1] - BELOW_TOLERANCE]
    inside = _supported(item, [r for r in around if r.class_name in holds_inside], holds_inside)
    if inside is not None:
        return ParentGuess(inside.parent, ParentSource.CONTAINER)
    if bottom <= FLOOR_HEIGHT:
        return ParentGuess(None, ParentSource.FLOOR)
    return ParentGuess(None, ParentSource.NONE)


def _supported(item: Placed, candidates: Sequence[Placed], holds_inside: frozenset[str]) -> ParentGuess | None:
    """The candidate whose box supports the item nearest below it, or None."""
    x, bottom, z = item.box.centre[0], item.box.lo[1], item.box.centre[2]
    supports = []
    for r in candidates:
        if not r.box.covers(x, z, FOOTPRINT_TOLERANCE) or not r.box.lo[1] - BELOW_TOLERANCE <= bottom <= r.box.hi[1] + ABOVE_TOLERANCE:
            continue
        on_top = bottom >= r.box.hi[1] - BELOW_TOLERANCE
        if not on_top and r.class_name not in holds_inside:
            continue
        gap = abs(bottom - (r.box.hi[1] if on_top else r.box.lo[1]))
        volume = r.box.size[0] * r.box.size[1] * r.box.size[2]
        supports.append((round(gap, 3), volume, r.ident))
    return ParentGuess(min(supports)[2], ParentSource.FOOTPRINT) if supports else None


def children_of(parents: Mapping[str, str | None], ident: str) -> set[str]:
    """Every instance held by `ident` at any depth, in a table of instance -> parent."""
    below: set[str] = set()
    frontier = [ident]
    while frontier:
        current = frontier.pop()
        for child, parent in parents.items():
            if parent == current and child not in below:
                below.add(child)
                frontier.append(child)
    return below
