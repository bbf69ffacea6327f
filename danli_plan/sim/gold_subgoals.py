"""Gold DANLI subgoals of a task on a scene: the `(Patient, Predicate, Destination)` steps a person would
follow (slice the bread, toast a slice, rinse the plate, put the toast on it), in order.

Each step has two forms. `subgoal` is DANLI's, in class names, what a subgoal predictor should say.
`oracle` is what the oracle plans: the same step with the one object the task is about fixed where it
matters (the plate that gets the toast, the mug that gets the coffee, the drawer that gets all the forks),
so that planning the steps one after another on the true world reaches the goal.
"""

from __future__ import annotations

import random
from collections.abc import Callable
from dataclasses import dataclass

from danli_plan.domain import DomainSpec, load_domain
from danli_plan.subgoal import Subgoal
from danli_plan.tasks.families import Task
from danli_plan.world import Instance, WorldState

COOKED_SLICE = {"Bread": "Toast", "Potato": "CookedPotatoSlice"}  # DANLI's special patients for cooked slices
PLACE = "parentReceptacles"


@dataclass(frozen=True)
class GoldStep:
    """One gold subgoal in DANLI's words and in the oracle's (instances fixed)."""

    subgoal: Subgoal
    oracle: Subgoal


class _Builder:
    """The steps of one task, with the instances already chosen as targets."""

    def __init__(self, world: WorldState, domain: DomainSpec, rng: random.Random, avoid: frozenset[str]) -> None:
        self.world, self.domain, self.rng, self.avoid = world, domain, rng, avoid
        self.steps: list[GoldStep] = []
        self.taken: set[str] = set()
        self.displaced: set[str] = set()  # targets an earlier step moves (into the sink, the coffee machine)

    def add(self, patient: str, predicate: str, destination: str | None = None,
            oracle_patient: str | None = None, oracle_destination: str | None = None) -> None:
        self.steps.append(GoldStep(Subgoal(patient, predicate, destination),
                                   Subgoal(oracle_patient or patient, predicate, oracle_destination or destination)))

    def of(self, name: str) -> list[Instance]:
        members = set(self.domain.ontology.members(name))
        return [i for i in self.world.instances if i.class_name in members]

    def pick(self, name: str) -> Instance:
        """A seeded choice among the instances of a class not yet used as another target (and not to avoid)."""
        free = ([i for i in self.of(name) if i.id not in self.taken | self.avoid]
                or [i for i in self.of(name) if i.id not in self.taken] or self.of(name))
        chosen = self.rng.choice(free)
        self.taken.add(chosen.id)
        return chosen

    def ancestors(self, instance: Instance) -> set[str]:
        return set(self.world.ancestors(instance.id))

    def slice_if_needed(self, food: str) -> None:
        if not self.of(f"{food}Sliced"):
            self.add(food, "isSliced")

    def clean(self, target: Instance) -> None:
        if target.state("isDirty"):
            self.add(target.class_name, "isClean", oracle_patient=target.id)
            self.displaced.add(target.id)

    def clean_for_serving(self, target: Instance, serving_spot: str | None) -> None:
        """Rinse the dish if it is dirty, then carry it to the serving spot, or out of the sink onto a counter
        (food is not served in the sink)."""
        self.clean(target)
        if serving_spot:
            self.move(target, serving_spot)
        elif target.id in self.displaced:
            self.move(target, "CounterTop")

    def cook_slices(self, food: str, count: int) -> None:
        for _ in range(count):
            self.add(f"{food}Sliced", "isCooked")

    def serve(self, target: Instance, food: str, count: int, cooked: bool) -> None:
        """`count` slices of `food` (cooked ones, or toast for bread) onto the target dish."""
        special = COOKED_SLICE.get(food) if cooked else None
        for _ in range(count):
            self.add(f"{food}Sliced", PLACE, target.class_name, oracle_patient=special, oracle_destination=target.id)

    def move(self, target: Instance, place: str) -> None:
        """The target onto a receptacle of class `place`, unless it is already on one and stays there."""
        places = self.domain.ontology.members(place)
        if target.id in self.displaced or not any(self.world.by_id[a].class_name in places for a in self.ancestors(target)):
            self.add(target.class_name, PLACE, place, oracle_patient=target.id)


def _dish(b: _Builder, dish: str, count: int, food: str, cooked: bool, serving_spot: str | None = None) -> None:
    """Slices of one food on a clean plate or bowl, optionally carried to a serving spot first."""
    target = b.pick(dish)
    b.slice_if_needed(food)
    if cooked:
        b.cook_slices(food, count)
    b.clean_for_serving(target, serving_spot)
    b.serve(target, food, count, cooked)


def _mixed_plate(b: _Builder, parts: list[tuple[str, int, bool]], serving_spot: str | None = None) -> None:
    """A sandwich or a salad: several foods on one clean plate."""
    target = b.pick("Plate")
    for food, count, _cooked in parts:
        if count:
            b.slice_if_needed(food)
    for food, count, cooked in parts:
        if count and cooked:
            b.cook_slices(food, count)
    b.clean_for_serving(target, serving_spot)
    for food, count, cooked in parts:
        b.serve(target, food, count, cooked)


def _coffee(b: _Builder, serving_spot: str | None = None) -> None:
    mug = b.pick("Mug")
    b.clean(mug)
    b.add("Mug", "simbotIsFilledWithCoffee", oracle_patient=mug.id)
    b.displaced.add(mug.id)
    if serving_spot:
        b.move(mug, serving_spot)


def _put_all(b: _Builder, what: str, place: str, one: bool) -> None:
    items = b.of(what)
    places = {i.id for i in b.of(place)}
    if one:
        holding = {p: sum(1 for i in items if p in b.ancestors(i)) for p in sorted(places)}
        best = max(holding.values())
        target = b.rng.choice([p for p, n in holding.items() if n == best])
        for item in items:
            if target not in b.ancestors(item):
                b.add(item.class_name, PLACE, place, oracle_patient=item.id, oracle_destination=target)
        return
    for item in items:
        if not b.ancestors(item) & places:
            b.add(item.class_name, PLACE, place, oracle_patient=item.id)


def _clean_all(b: _Builder, what: str) -> None:
    for item in b.of(what):
        b.clean(item)


def _breakfast(b: _Builder, p: dict[str, object]) -> None:
    spot = str(p["serving_spot"])
    for _ in range(int(p["coffees"])):  # type: ignore[call-overload]
        _coffee(b, spot)
    for _ in range(int(p["plates_of_toast"])):  # type: ignore[call-overload]
        _dish(b, "Plate", 1, "Bread", True, spot)
    for _ in range(int(p["potato_dishes"])):  # type: ignore[call-overload]
        _dish(b, str(p["potato_container"]), 2, "Potato", True, spot)
    for _ in range(int(p["apple_dishes"])):  # type: ignore[call-overload]
        _dish(b, str(p["apple_container"]), 1, "Apple", False, spot)
    for _ in range(int(p["sandwiches"])):  # type: ignore[call-overload]
        _mixed_plate(b, [("Bread", 2, True), ("Lettuce", int(p["sandwich_lettuce"]), False),  # type: ignore[call-overload]
                         ("Tomato", int(p["sandwich_tomato"]), False)], spot)  # type: ignore[call-overload]
    for _ in range(int(p["salads"])):  # type: ignore[call-overload]
        _mixed_plate(b, [("Lettuce", int(p["salad_lettuce"]), False), ("Tomato", int(p["salad_tomato"]), False),  # type: ignore[call-overload]
                         ("Potato", int(p["salad_potato"]), True)], spot)  # type: ignore[call-overload]


FAMILY_STEPS: dict[str, Callable[[_Builder, dict[str, object]], None]] = {
    "Water Plant": lambda b, p: b.add("HousePlant", "isFilledWithLiquid"),
    "Coffee": lambda b, p: _coffee(b),
    "Plate Of Toast": lambda b, p: _dish(b, "Plate", 1, "Bread", True),
    "Boil X": lambda b, p: b.add(str(p["X"]), "simbotIsBoiled"),
    "N Slices Of X In Y": lambda b, p: _dish(b, str(p["Y"]), int(p["N"]), str(p["X"]), False),  # type: ignore[call-overload]
    "N Cooked Slices Of X In Y": lambda b, p: _dish(b, str(p["Y"]), int(p["N"]), str(p["X"]), True),  # type: ignore[call-overload]
    "Clean All X": lambda b, p: _clean_all(b, str(p["X"])),
    "Put All X On Y": lambda b, p: _put_all(b, str(p["X"]), str(p["Y"]), one=False),
    "Put All X In One Y": lambda b, p: _put_all(b, str(p["X"]), str(p["Y"]), one=True),
    "Sandwich": lambda b, p: _mixed_plate(b, [("Bread", 2, True), ("Lettuce", int(p["lettuce"]), False),  # type: ignore[call-overload]
                                              ("Tomato", int(p["tomato"]), False)]),  # type: ignore[call-overload]
    "Salad": lambda b, p: _mixed_plate(b, [("Lettuce", int(p["lettuce"]), False), ("Tomato", int(p["tomato"]), False),  # type: ignore[call-overload]
                                           ("Potato", int(p["potato"]), True)]),  # type: ignore[call-overload]
    "Breakfast": _breakfast,
}


def gold_steps(task: Task, world: WorldState, rng: random.Random, domain: DomainSpec | None = None,
               avoid: frozenset[str] = frozenset()) -> tuple[GoldStep, ...]:
    """The task's gold subgoals on this world, in the order a person would do them (targets drawn from `rng`,
    not among `avoid` when there is a choice: the instances the oracle cannot reach)."""
    builder = _Builder(world, domain or load_domain(world.domain), rng, avoid)
    FAMILY_STEPS[task.name](builder, dict(task.params))
    return tuple(builder.steps)
