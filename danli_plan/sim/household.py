"""The simulator's mutable truth: every instance's class, states, parents and box, what the agent holds, and
the relations the rules need (what is inside a closed container, what moves with what, free spots).

`world()` turns it back into a frozen `WorldState`. Boxes are kept as numpy arrays for the ray caster and
rebuilt only when something changes (`version` counts changes).
"""

from __future__ import annotations

import math

from danli_plan.domain import DomainSpec
from danli_plan.floor_plan import FloorPlan
from danli_plan.navigation import footprints
from danli_plan.sim.placement import STACK_HEIGHT, Body, resting_levels, resting_spot
from danli_plan.world import Agent, Instance, WorldState, ancestors

DRAWER_SLIDE = 0.6  # an open drawer slides out by this fraction of its depth, as AI2-THOR's do


class Household:
    """Instances by id (in world order, new slices last), the held instance, and derived tables."""

    def __init__(self, world: WorldState, domain: DomainSpec, floor_plan: FloorPlan) -> None:
        self.domain = domain
        self.ontology = domain.ontology
        self.floor_plan = floor_plan
        self.bodies: dict[str, Body] = {}
        for i in world.instances:
            states = {k: bool(v) for k, v in i.states.items() if k != "isPickedUp"}
            if i.centroid is None:
                self.bodies[i.id] = Body(i.id, i.class_name, states, list(i.parents), observed=i.observed)
            else:
                self.bodies[i.id] = Body.at(i.id, i.class_name, i.centroid, i.size or (0.0, 0.0, 0.0), states,
                                            i.parents, i.observed)
        self.holding: str | None = world.agent.holding if world.agent.holding in self.bodies else None
        if self.holding is not None:
            self.bodies[self.holding].parents = []
        self.gone: set[str] = {b.id for b in self.bodies.values()  # sliced wholes: in the world state, not in the room
                               if b.state("isSliced") and b.cls in domain.slices and self._has_slices(b.id)}
        self.version = 0  # counts changes of anything
        self.geometry = 0  # counts changes of what can be seen where (boxes, containers, the hand)
        self._tables_version = -1
        self.controls = self._links("controls")
        self.feeds = self._links("feeds")
        self.slides = {b.id: self._slide(b) for b in self.bodies.values() if b.cls == "Drawer" and b.lo is not None}
        for ident, body in self.bodies.items():
            if ident in self.slides and body.state("isOpen"):
                self.move(ident, self.slides[ident])

    def _has_slices(self, whole: str) -> bool:
        return any(ident.startswith(f"{self.domain.slices[self.bodies[whole].cls].slice}_from_{whole}_") for ident in self.bodies)

    # -- roles ------------------------------------------------------------------------------------
    def role(self, fact: str, cls: str) -> bool:
        """Whether the domain's class fact (`isSink`, `isCookware`, ...) holds for the class."""
        return cls in self.domain.class_facts.get(fact, frozenset())

    def affords(self, cls: str, affordance: str) -> bool:
        known = self.ontology.classes.get(cls)
        return known is not None and affordance in known.affordances

    def toggleable(self, cls: str) -> bool:
        """Toggleable and not driven by a switch (a burner is turned on by its knob)."""
        return self.role("isToggleable", cls) and not any(cls in link.targets and link.removes == "isToggleable"
                                                          for link in self.domain.links)

    def _links(self, fact: str) -> dict[str, str]:
        """Each source instance of the domain's link with its nearest target (the compiler's rule)."""
        result: dict[str, str] = {}
        for link in self.domain.links:
            if link.fact != fact:
                continue
            targets = [b for b in self.bodies.values() if b.cls in link.targets and b.lo is not None]
            for source in (b for b in self.bodies.values() if b.cls in link.sources and b.lo is not None):
                if targets:
                    result[source.id] = min(targets, key=lambda t: math.dist(source.centroid, t.centroid)).id
        return result

    def _slide(self, drawer: Body) -> tuple[float, float, float]:
        """Where a drawer slides when opened: out of its longer side that faces open floor."""
        sx, _, sz = drawer.size
        cx, _, cz = drawer.centroid
        blocks = [f for f in footprints(self._instances_for_footprints(drawer.id), self.ontology)]
        best, best_score = (0.0, 0.0, 0.0), -1.0
        for dx, dz in ((0, 1), (0, -1), (1, 0), (-1, 0)):
            depth = sz if dz else sx
            px, pz = cx + dx * (depth / 2 + 0.3), cz + dz * (depth / 2 + 0.3)
            clear = self.floor_plan.is_inside(px, pz) and not any(x0 <= px <= x1 and z0 <= pz <= z1 for x0, z0, x1, z1 in blocks)
            score = (2.0 if clear else 0.0) + (sx if dz else sz)
            if score > best_score:
                best, best_score = (dx * depth * DRAWER_SLIDE, 0.0, dz * depth * DRAWER_SLIDE), score
        return best

    def _instances_for_footprints(self, skip: str) -> list[Instance]:
        return [Instance(b.id, b.cls, parents=tuple(b.parents), centroid=b.centroid, size=b.size)
                for b in self.bodies.values() if b.id != skip and b.lo is not None]

    # -- relations --------------------------------------------------------------------------------
    def changed(self, geometry: bool = False) -> None:
        self.version += 1
        if geometry:
            self.geometry += 1

    def _tables(self) -> None:
        if self._tables_version == self.version:
            return
        self._children: dict[str, list[str]] = {}
        for body in self.bodies.values():
            if body.id in self.gone:
                continue
            for parent in body.parents:
                self._children.setdefault(parent, []).append(body.id)
        self._tables_version = self.version

    def children(self, ident: str) -> list[str]:
        self._tables()
        return self._children.get(ident, [])

    def ancestors(self, ident: str) -> list[str]:
        """What holds the instance at any depth (parents no longer in the room end a chain)."""
        return ancestors(ident, lambda i: [p for p in self.bodies[i].parents if p in self.bodies])

    def subtree(self, ident: str) -> list[str]:
        """The instance and everything in or on it, at any depth."""
        result, frontier = [], [ident]
        while frontier:
            current = frontier.pop()
            if current not in result:
                result.append(current)
                frontier.extend(self.children(current))
        return result

    def enclosed(self, ident: str) -> bool:
        """Inside a closed openable (hidden and out of reach)."""
        return any(self.affords(self.bodies[a].cls, "openable") and not self.bodies[a].state("isOpen")
                   for a in self.ancestors(ident))

    def locked(self, ident: str) -> bool:
        """In a running appliance that holds its contents (a toaster, a coffee machine)."""
        return any(self.role("locksWhenOn", self.bodies[p].cls) and self.bodies[p].state("isToggled")
                   for p in self.bodies[ident].parents if p in self.bodies)

    def with_agent(self, ident: str) -> bool:
        """The held instance or something in or on it."""
        return self.holding is not None and (ident == self.holding or self.holding in self.ancestors(ident))

    def hollow(self, body: Body) -> bool:
        """Seen into rather than at: an open container, or one without a door that holds something."""
        if body.cls not in self.ontology.placement.holds_inside:
            return False
        if self.affords(body.cls, "openable"):
            return body.state("isOpen")
        return bool(self.children(body.id))

    # -- geometry ---------------------------------------------------------------------------------
    def move(self, ident: str, delta: tuple[float, float, float]) -> None:
        """Translate the instance and everything in or on it."""
        for member in self.subtree(ident):
            body = self.bodies[member]
            if body.lo is not None and body.hi is not None:
                body.lo = tuple(a + d for a, d in zip(body.lo, delta, strict=True))  # type: ignore[assignment]
                body.hi = tuple(a + d for a, d in zip(body.hi, delta, strict=True))  # type: ignore[assignment]
        self.changed(geometry=True)

    def free_spot(self, receptacle: str, ident: str) -> tuple[float, float, float] | None:
        """The centroid at which `ident` would rest in or on the receptacle without passing through anything:
        on the receptacle's surface (a shelf half-way up a tall cupboard, else its bottom: what the agent put
        into the fridge stays within its reach), or stacked on pickupable things already there, up to
        STACK_HEIGHT higher (not above the top of a container with a door). Lattice points over the receptacle,
        lowest then nearest its centre first; None when full."""
        r, body = self.bodies[receptacle], self.bodies[ident]
        if r.lo is None or r.hi is None or body.lo is None:
            return None
        sy = body.size[1]
        (x0, y0, z0), (x1, y1, z1) = r.lo, r.hi
        openable = self.affords(r.cls, "openable")
        levels = resting_levels(r, r.cls in self.ontology.placement.holds_inside, openable)
        ceiling = y1 if openable else max(levels) + STACK_HEIGHT + sy
        levels = levels[::-1]  # a tall cupboard's shelf before its floor, which a hand at the door may not reach
        moving = set(self.subtree(ident))
        skip = moving | {receptacle, *self.ancestors(receptacle)} | self._set_into(receptacle)
        contents = set(self.subtree(receptacle))
        near = [b for b in self.bodies.values() if b.id not in skip and b.id not in self.gone and b.lo is not None
                and b.lo[0] < x1 and b.hi[0] > x0 and b.lo[2] < z1 and b.hi[2] > z0  # type: ignore[index]
                and b.hi[1] > y0 and b.lo[1] < ceiling]  # type: ignore[index]
        supports = [b.id in contents and self.affords(b.cls, "pickupable") for b in near]
        return resting_spot(r, body.size, levels, ceiling, near, supports)

    def _set_into(self, receptacle: str) -> set[str]:
        """Fixtures whose boxes the receptacle or its containers cut into (the countertop a sink is set in)."""
        chain = [self.bodies[i] for i in (receptacle, *self.ancestors(receptacle))]
        result = set()
        for body in self.bodies.values():
            if body.lo is None or body.parents or self.affords(body.cls, "pickupable"):
                continue
            for c in chain:
                if c.id != body.id and c.lo is not None and all(
                        body.lo[k] < c.hi[k] and c.lo[k] < body.hi[k] for k in range(3)):  # type: ignore[index]
                    result.add(body.id)
        return result

    # -- the world state --------------------------------------------------------------------------
    def instances(self) -> tuple[Instance, ...]:
        """The true state of every instance (sliced wholes included, with `isSliced`)."""
        result = []
        for body in self.bodies.values():
            states = dict(body.states)
            if self.affords(body.cls, "pickupable"):
                states["isPickedUp"] = body.id == self.holding
            centroid = tuple(round(v, 4) for v in body.centroid) if body.lo is not None else None
            size = tuple(round(v, 4) for v in body.size) if body.lo is not None else None
            result.append(Instance(body.id, body.cls, body.observed, states, tuple(body.parents), centroid, size))  # type: ignore[arg-type]
        return tuple(result)

    def world(self, position: tuple[float, float, float], heading: float, domain: str) -> WorldState:
        return WorldState(self.instances(), Agent(position, heading, self.holding), domain)

    def default_states(self, cls: str) -> dict[str, bool]:
        return self.ontology.default_states(cls)
