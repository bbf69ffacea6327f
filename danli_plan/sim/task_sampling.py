"""Sampling a task that fits a scene: a family and parameters (X, Y, N) for which the objects exist and the
goal is not already met, with parameter choices like TEACh's (mostly potatoes to boil, plates and bowls to
serve on, tableware and cookware to clean).
"""

from __future__ import annotations

import random
from collections.abc import Callable, Sequence
from dataclasses import replace

from danli_plan.domain import DomainSpec, load_domain
from danli_plan.errors import did_you_mean
from danli_plan.tasks.families import FAMILIES, ParamValue, Task, TaskError, check_goal
from danli_plan.world import WorldState

Params = dict[str, ParamValue]
Sampler = Callable[[random.Random, WorldState, DomainSpec], Params | None]

SLICEABLE_SERVED = ("Apple", "Tomato", "Lettuce", "Potato", "Bread")
SERVING = {"Plate": "on", "Bowl": "in"}
CLEANABLE = ("Plate", "Mug", "Bowl", "Cup", "Pot", "Pan", "Dishware", "Tableware", "Drinkware")
MOVABLE = ("Fork", "Spoon", "Cup", "Mug", "SaltShaker", "PepperShaker", "Apple", "Tomato", "Potato", "Egg", "Bottle",
           "Vase", "Candle", "Book", "CellPhone", "Watch", "KeyChain", "Pencil", "Statue", "SprayBottle",
           "Silverware", "Fruit", "Drinkware")
SURFACES = ("CounterTop", "DiningTable", "Tables", "Shelf")
# Receptacles that hold several small things (a bowl or a plate takes one or two; TEACh's "one Y" tasks are
# drawers, cabinets, tables and the like).
CONTAINERS = ("Drawer", "Cabinet", "Fridge", "CounterTop", "Shelf", "DiningTable")
MAX_OBJECTS = 4  # the most instances an `all` task may move or clean, so reference sequences stay TEACh-like


def _count(world: WorldState, domain: DomainSpec, name: str, **states: bool) -> int:
    members = set(domain.ontology.members(name))
    return sum(1 for i in world.instances if i.class_name in members and all(i.state(k) == v for k, v in states.items()))


def _has(world: WorldState, *classes: str) -> bool:
    present = {i.class_name for i in world.instances}
    return all(c in present for c in classes)


def _fits(domain: DomainSpec, item: str, receptacle: str) -> bool:
    """Every class of `item` may be placed in some class of `receptacle`."""
    ontology = domain.ontology
    targets = set(ontology.members(receptacle))
    return all(ontology.classes[c].receptacles & targets for c in ontology.members(item))


def _water_plant(rng: random.Random, world: WorldState, domain: DomainSpec) -> Params | None:
    return {} if _has(world, "HousePlant", "Faucet") else None


def _coffee(rng: random.Random, world: WorldState, domain: DomainSpec) -> Params | None:
    return {} if _has(world, "Mug", "CoffeeMachine") else None


def _plate_of_toast(rng: random.Random, world: WorldState, domain: DomainSpec) -> Params | None:
    return {} if _has(world, "Bread", "Plate", "Toaster", "Knife") else None


def _boil(rng: random.Random, world: WorldState, domain: DomainSpec) -> Params | None:
    options = [x for x in ("Potato", "Potato", "Potato", "Egg") if _has(world, x)]
    return {"X": rng.choice(options)} if options and _has(world, "Pot") else None


def _serve(rng: random.Random, world: WorldState, domain: DomainSpec, foods: Sequence[str]) -> Params | None:
    pairs = [(x, y) for x in foods for y in SERVING
             if _has(world, x, y, "Knife") and _fits(domain, f"{x}Sliced", y)]
    if not pairs:
        return None
    x, y = rng.choice(pairs)
    return {"N": rng.choice((1, 1, 2, 2, 3)), "X": x, "preposition": SERVING[y], "Y": y}


def _slices(rng: random.Random, world: WorldState, domain: DomainSpec) -> Params | None:
    return _serve(rng, world, domain, SLICEABLE_SERVED)


def _cooked_slices(rng: random.Random, world: WorldState, domain: DomainSpec) -> Params | None:
    return _serve(rng, world, domain, ("Potato",))


def _clean_all(rng: random.Random, world: WorldState, domain: DomainSpec) -> Params | None:
    options = [x for x in CLEANABLE if 1 <= _count(world, domain, x, isDirty=True) <= MAX_OBJECTS]
    return {"X": rng.choice(options)} if options and _has(world, "Faucet") else None


def _put_all(rng: random.Random, world: WorldState, domain: DomainSpec, places: Sequence[str]) -> Params | None:
    pairs = [(x, y) for x in MOVABLE for y in places
             if 1 <= _count(world, domain, x) <= MAX_OBJECTS and _count(world, domain, y) >= 1 and _fits(domain, x, y)
             and not set(domain.ontology.members(x)) & set(domain.ontology.members(y))]
    if not pairs:
        return None
    x, y = rng.choice(pairs)
    return {"X": x, "preposition": "on" if y in SURFACES else "in", "Y": y}


def _put_all_on(rng: random.Random, world: WorldState, domain: DomainSpec) -> Params | None:
    return _put_all(rng, world, domain, SURFACES)


def _put_all_in_one(rng: random.Random, world: WorldState, domain: DomainSpec) -> Params | None:
    return _put_all(rng, world, domain, CONTAINERS)


def _sandwich(rng: random.Random, world: WorldState, domain: DomainSpec) -> Params | None:
    if not _has(world, "Bread", "Lettuce", "Plate", "Knife", "Toaster"):
        return None
    tomato = rng.choice((0, 0, 1)) if _has(world, "Tomato") else 0
    return {"lettuce": rng.choice((1, 1, 2)), "tomato": tomato}


def _salad(rng: random.Random, world: WorldState, domain: DomainSpec) -> Params | None:
    if not _has(world, "Lettuce", "Plate", "Knife"):
        return None
    tomato = rng.choice((0, 1, 1)) if _has(world, "Tomato") else 0
    potato = rng.choice((0, 0, 1)) if _has(world, "Potato") else 0
    return {"lettuce": rng.choice((1, 1, 2)), "tomato": tomato, "potato": potato}


BREAKFAST_DISHES = ("plates_of_toast", "sandwiches", "salads", "potato_dishes")


def _breakfast(rng: random.Random, world: WorldState, domain: DomainSpec) -> Params | None:
    """A coffee and one dish (sometimes a plate of apple slices too) on a counter or the table; dishes that
    would share the same kind of slice are not combined, so that one dish never takes another's slices."""
    if not _has(world, "Mug", "CoffeeMachine", "Plate", "Knife"):
        return None
    fits = {"plates_of_toast": _plate_of_toast, "sandwiches": _sandwich, "salads": _salad,
            "potato_dishes": lambda r, w, d: {} if _has(w, "Potato") else None}
    dishes = [d for d in BREAKFAST_DISHES if fits[d](random.Random(0), world, domain) is not None]
    if not dishes:
        return None
    dish = rng.choice(dishes)
    plates = _count(world, domain, "Plate")
    apple = plates >= 2 and _has(world, "Apple") and rng.random() < 0.4
    params: Params = {"coffees": 1, "plates_of_toast": 0, "potato_dishes": 0, "potato_container": "Plate",
                      "apple_dishes": int(apple), "apple_container": "Plate", "sandwiches": 0, "sandwich_lettuce": 1,
                      "sandwich_tomato": 0, "salads": 0, "salad_lettuce": 1, "salad_tomato": 1 if _has(world, "Tomato") else 0,
                      "salad_potato": 0, "serving_spot": rng.choice(("CounterTop", "DiningTable"))}
    params[dish] = 1
    return params


SAMPLERS: dict[str, Sampler] = {
    "Water Plant": _water_plant, "Coffee": _coffee, "Plate Of Toast": _plate_of_toast, "Boil X": _boil,
    "N Slices Of X In Y": _slices, "N Cooked Slices Of X In Y": _cooked_slices, "Clean All X": _clean_all,
    "Put All X On Y": _put_all_on, "Put All X In One Y": _put_all_in_one, "Sandwich": _sandwich, "Salad": _salad,
    "Breakfast": _breakfast,
}


def check_families(families: Sequence[str]) -> None:
    """A TaskError (with a hint) unless every name is one of the twelve families."""
    if not families:
        raise TaskError(f"tasks: expected at least one of {', '.join(FAMILIES)}")
    for name in families:
        if name not in SAMPLERS:
            raise TaskError(f"task family `{name}`: unknown; expected one of {', '.join(FAMILIES)}{did_you_mean(name, FAMILIES)}")


ALL_FAMILIES = ("Clean All X", "Put All X On Y", "Put All X In One Y")


def sample_task(world: WorldState, rng: random.Random, families: Sequence[str] = FAMILIES,
                domain: DomainSpec | None = None, tries: int = 20, avoid: frozenset[str] = frozenset()) -> Task:
    """A task of one of `families` (drawn in seeded order) that the scene allows and has not already done;
    parameters are chosen as if the instances in `avoid` were not there, and the `all` families must not
    involve any of them. A TaskError when none fits."""
    spec = domain or load_domain(world.domain)
    check_families(families)
    within_reach = replace(world, instances=tuple(i for i in world.instances if i.id not in avoid)) if avoid else world
    for _ in range(tries):
        name = rng.choice(list(families))
        params = SAMPLERS[name](rng, within_reach, spec)
        if params is None:
            continue
        if name in ALL_FAMILIES and avoid:
            members = set(spec.ontology.members(str(params["X"])))
            if any(i.id in avoid for i in world.instances if i.class_name in members):
                continue
        task = Task(name, params)
        status = check_goal(task, world, spec)
        if not status.success and status.satisfied < status.total:
            return task
    raise TaskError(f"no task of {', '.join(families)} fits this scene (tried {tries} draws)")
