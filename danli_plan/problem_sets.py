"""Generated subgoal problems: seeded kitchens (`danli_plan.sim.kitchens`) with subgoals their scenes make solvable.

`generate_subgoal_problems(n, seed)` gives `n` problems, deterministic for `(n, seed)` (and the first `k`
problems do not depend on `n`). Every four problems share a kitchen generated from a seed derived from
`seed`; each problem asks one subgoal drawn from templates covering every subgoal predicate of the
domain (`planning.json` `predicates`, except the recovery-only `isClear`) and the special patients
`Coffee`, `Toast`, `PlateOfToast` and `Sandwich`. Predicates are drawn in shuffled rounds, so a set of
problems covers them evenly.

No planner runs here: the templates only ask what the scene makes solvable. A patient class is one the
scene has (or the slice of a whole it has), an instance of it still needs the work (a dirty one for
`isClean`, a filled one for `isEmptied`, an empty one for `isFilledWithLiquid`), the class affords it
(`isSliced` for sliceable classes, `isCooked` for cookable ones, `simbotIsBoiled` for boilable ones,
`simbotIsFilledWithCoffee` for coffee-fillable ones), and the tools the plan needs are in the scene
(every generated kitchen has a sink with a faucet, a stove, a microwave, a toaster, a coffee machine,
a knife and cookware); a destination is a receptacle class of the scene that the ontology lets the
patient's class be placed in, with an instance of the patient not yet there. Each subgoal is also
checked against the domain (`check_subgoal`), and resampled when it fails.
"""

from __future__ import annotations

import random
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from danli_plan.domain import DomainSpec, load_domain
from danli_plan.errors import DanliError, SubgoalError
from danli_plan.sim.kitchens import generate_kitchen
from danli_plan.subgoal import check_subgoal, parse_subgoal
from danli_plan.world_io import world_from_dict

__all__ = ["PROBLEMS_PER_SCENE", "SPECIAL_PATIENTS", "SubgoalProblem", "generate_subgoal_problems"]

PROBLEMS_PER_SCENE = 4
RESAMPLES = 4
SPECIAL_PATIENTS = ("Coffee", "Toast", "PlateOfToast", "Sandwich")
SPECIAL = "special"
"""The pseudo-predicate of the rounds that asks `<special patient> parentReceptacles <destination>`."""
SPECIAL_DESTINATIONS: dict[str, tuple[str, ...]] = {
    "Coffee": ("DiningTable", "CounterTop"),
    "Toast": ("Plate", "DiningTable", "CounterTop"),
    "PlateOfToast": ("DiningTable", "CounterTop"),
    "Sandwich": ("DiningTable", "CounterTop"),
}


@dataclass(frozen=True)
class SubgoalProblem:
    name: str
    """Unique and deterministic: `gen-s<seed>-<index>`."""
    world: dict[str, Any]
    """A world-state JSON dict (schema_version 1, domain "teach"); each problem has its own copy."""
    subgoals: tuple[str, ...]
    """Subgoal texts such as `Mug simbotIsFilledWithCoffee`, for `danli_plan.subgoal.parse_subgoal`."""


class _Scene:
    """What the templates need to know about one world: instances by class, states, parents."""

    def __init__(self, world: dict[str, Any], domain: DomainSpec) -> None:
        self.domain = domain
        self.ontology = domain.ontology
        self.instances = world["instances"]
        self.class_of = {i["id"]: i["class"] for i in self.instances}
        self.by_class: dict[str, list[dict[str, Any]]] = {}
        for instance in self.instances:
            self.by_class.setdefault(instance["class"], []).append(instance)
        self.classes = sorted(self.by_class)
        self.contents: dict[str, list[str]] = {}
        for instance in self.instances:
            for parent in instance.get("parents", ()):
                self.contents.setdefault(parent, []).append(instance["class"])

    @staticmethod
    def state(instance: dict[str, Any], name: str) -> bool:
        return bool(instance.get("states", {}).get(name, False))

    def has(self, cls: str) -> bool:
        return cls in self.by_class

    def affords(self, cls: str, affordance: str) -> bool:
        return self.ontology.affords(cls, affordance)

    def any_where(self, cls: str, test: Callable[[dict[str, Any]], bool]) -> bool:
        return any(test(i) for i in self.by_class.get(cls, ()))

    def fact_class(self, fact: str, cls: str) -> bool:
        return cls in self.domain.class_facts.get(fact, frozenset())

    def sink_compatible(self, cls: str) -> bool:
        return bool(self.ontology.classes[cls].receptacles & {"Sink", "SinkBasin"})

    def unsliced_whole(self, slice_class: str) -> bool:
        """Whether the scene has an unsliced whole that slicing turns into `slice_class`."""
        whole = self.domain.whole_of(slice_class)
        return whole is not None and self.any_where(whole.whole, lambda i: not self.state(i, "isSliced"))

    def available(self, cls: str, test: Callable[[dict[str, Any]], bool]) -> bool:
        """An instance of `cls` for which `test` holds, or (for a slice class) an unsliced whole."""
        return self.any_where(cls, test) or self.unsliced_whole(cls)

    def inside(self, instance: dict[str, Any], receptacle_class: str) -> bool:
        return any(self.class_of.get(p) == receptacle_class for p in instance.get("parents", ()))

    def can_take(self, receptacle: dict[str, Any]) -> bool:
        """Whether something can be placed in the receptacle instance: it is not single-slot, or what fills
        its slot can be taken out (the sink's slot holds the basin for good)."""
        if not self.fact_class("singleSlot", receptacle["class"]):
            return True
        return all(self.affords(c, "pickupable") for c in self.contents.get(receptacle["id"], ()))

    def destinations(self, cls: str) -> list[str]:
        """Receptacle classes of the scene where some instance (or a future slice) of `cls` may be placed
        and is not yet."""
        result = []
        for receptacle in sorted(self.ontology.classes[cls].receptacles):
            if receptacle == cls or not self.affords(receptacle, "receptacle") or not self.any_where(receptacle, self.can_take):
                continue
            if self.unsliced_whole(cls) or any(not self.inside(i, receptacle) for i in self.by_class.get(cls, ())):
                result.append(receptacle)
        return result


# -- templates: scene -> candidate subgoal texts, sorted (so that sampling is deterministic) --------
def _slice_classes(scene: _Scene) -> list[str]:
    return sorted(s.slice for s in scene.domain.slices.values())


def _cooked(scene: _Scene) -> list[str]:
    classes = [c for c in sorted({*scene.classes, *_slice_classes(scene)}) if scene.affords(c, "cookable")]
    result = [f"{c} isCooked" for c in classes if scene.available(c, lambda i: not scene.state(i, "isCooked"))]
    if "BreadSliced isCooked" in result:
        result.append("2 BreadSliced isCooked")
    return result


def _clean(scene: _Scene) -> list[str]:
    return [f"{c} isClean" for c in scene.classes
            if scene.affords(c, "dirtyable") and scene.affords(c, "pickupable") and scene.sink_compatible(c)
            and scene.any_where(c, lambda i: scene.state(i, "isDirty"))]


def _picked_up(scene: _Scene) -> list[str]:
    return [f"{c} isPickedUp" for c in scene.classes if scene.affords(c, "pickupable")]


def _filled(scene: _Scene) -> list[str]:
    result = [f"{c} isFilledWithLiquid" for c in scene.classes
              if scene.affords(c, "fillable") and scene.affords(c, "pickupable") and scene.sink_compatible(c)
              and scene.any_where(c, lambda i: not scene.state(i, "isFilledWithLiquid"))]
    # A plant is watered from a container filled at the sink.
    if result and scene.any_where("HousePlant", lambda i: not scene.state(i, "isFilledWithLiquid")):
        result.append("HousePlant isFilledWithLiquid")
    return sorted(result)


def _emptied(scene: _Scene) -> list[str]:
    return [f"{c} isEmptied" for c in scene.classes
            if scene.affords(c, "pickupable") and scene.any_where(c, lambda i: scene.state(i, "isFilledWithLiquid"))]


def _sliced(scene: _Scene) -> list[str]:
    return [f"{c} isSliced" for c in scene.classes
            if scene.affords(c, "sliceable") and scene.any_where(c, lambda i: not scene.state(i, "isSliced"))]


def _boiled(scene: _Scene) -> list[str]:
    classes = sorted({*scene.classes, *_slice_classes(scene)})
    return [f"{c} simbotIsBoiled" for c in classes if scene.fact_class("isBoilable", c)
            and scene.available(c, lambda i: not scene.state(i, "simbotIsBoiled"))]


def _coffee(scene: _Scene) -> list[str]:
    return [f"{c} simbotIsFilledWithCoffee" for c in scene.classes if scene.fact_class("isCoffeeFillable", c)
            and scene.any_where(c, lambda i: not (scene.state(i, "simbotIsFilledWithCoffee") and not scene.state(i, "isDirty")))]


def _placed(scene: _Scene, rng: random.Random) -> list[str]:
    """A seeded patient class (or slice class) that may be placed somewhere, with its destinations."""
    classes = [c for c in sorted({*scene.classes, *_slice_classes(scene)})
               if scene.affords(c, "pickupable") and (scene.has(c) or scene.unsliced_whole(c)) and scene.destinations(c)]
    if not classes:
        return []
    patient = rng.choice(classes)
    return [f"{patient} parentReceptacles {d}" for d in scene.destinations(patient)]


def _special(scene: _Scene, patient: str) -> list[str]:
    """The special patient on one of its destinations, when the scene has all it needs."""
    if patient not in scene.domain.special_patients or not _special_possible(scene, patient):
        return []
    return [f"{patient} parentReceptacles {d}" for d in SPECIAL_DESTINATIONS[patient] if scene.has(d)]


def _special_possible(scene: _Scene, name: str) -> bool:
    """Every part of the special patient has an instance (or an unsliced whole) that can still do."""
    for part in scene.domain.special_patients[name]:
        if not scene.available(part.class_name, lambda i: True):
            return False
    return all(scene.has(tool) for tool in ("Toaster", "Knife", "CoffeeMachine", "Faucet", "SinkBasin"))


TEMPLATES: dict[str, Callable[[_Scene], list[str]]] = {
    "isCooked": _cooked,
    "isClean": _clean,
    "isPickedUp": _picked_up,
    "isFilledWithLiquid": _filled,
    "isEmptied": _emptied,
    "isSliced": _sliced,
    "simbotIsBoiled": _boiled,
    "simbotIsFilledWithCoffee": _coffee,
}
PLACED = "parentReceptacles"


class _Rounds:
    """Shuffled rounds over a list of choices: each choice comes once per round, in seeded order; a choice
    that fails now stays due and comes first next time."""

    def __init__(self, choices: list[str], rng: random.Random) -> None:
        self.choices, self.rng = list(choices), rng
        self.pending: list[str] = []

    def order(self) -> list[str]:
        """The pending choices first, then the others (a new round's), all distinct."""
        if not self.pending:
            self.pending = list(self.choices)
            self.rng.shuffle(self.pending)
        return self.pending + [c for c in self.choices if c not in self.pending]

    def used(self, choice: str) -> None:
        if choice in self.pending:
            self.pending.remove(choice)


class _Sampler:
    """Draws one subgoal text per problem: a predicate from the rounds, then a template's candidate."""

    def __init__(self, domain: DomainSpec, rng: random.Random) -> None:
        self.domain, self.rng = domain, rng
        predicates = [p for p in subgoal_predicates(domain) if p == PLACED or p in TEMPLATES]
        self.predicates = _Rounds([*predicates, SPECIAL], rng)
        self.specials = _Rounds([s for s in SPECIAL_PATIENTS if s in domain.special_patients], rng)

    def candidates(self, predicate: str, scene: _Scene) -> list[str]:
        if predicate == PLACED:
            return _placed(scene, self.rng)
        if predicate == SPECIAL:
            for patient in self.specials.order():
                options = _special(scene, patient)
                if options:
                    self.specials.used(patient)
                    return options
            return []
        return TEMPLATES[predicate](scene)

    def sample(self, predicate: str, scene: _Scene, taken: set[str]) -> str | None:
        """A text for `predicate`, resampled (at most RESAMPLES times) when invalid or already asked."""
        for _ in range(RESAMPLES):
            options = self.candidates(predicate, scene)
            if not options:
                return None
            text = self.rng.choice(options)
            if text not in taken and _valid(text, self.domain):
                return text
        return None

    def next(self, scene: _Scene, taken: set[str]) -> str | None:
        for predicate in self.predicates.order():
            text = self.sample(predicate, scene, taken)
            if text is not None:
                self.predicates.used(predicate)
                return text
        return None


def _valid(text: str, domain: DomainSpec) -> bool:
    try:
        for subgoal in parse_subgoal(text):
            check_subgoal(subgoal, domain)
    except SubgoalError:
        return False
    return True


def _copy(value: Any) -> Any:
    """A deep copy of parsed JSON (dicts, lists and scalars), several times faster than copy.deepcopy."""
    if isinstance(value, dict):
        return {k: _copy(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_copy(v) for v in value]
    return value


def subgoal_predicates(domain: DomainSpec) -> tuple[str, ...]:
    """The predicates problems are drawn for: the domain's, less those only recovery uses."""
    return tuple(name for name, spec in domain.predicates.items() if not spec.recovery_only)


def scene_seed(seed: int, index: int) -> int:
    """The kitchen seed of the `index`-th scene of problem set `seed`."""
    return random.Random(f"problem-set-{seed}-scene-{index}").randrange(2 ** 31)


def generate_subgoal_problems(n: int, seed: int, objects: tuple[int, int] = (60, 130)) -> list[SubgoalProblem]:
    """`n` subgoal problems, deterministic for `(n, seed)`; kitchens of `objects` = (lo, hi) instances."""
    if isinstance(n, bool) or not isinstance(n, int) or n < 0:
        raise DanliError(f"generate_subgoal_problems: n must be a non-negative integer, found {n!r}")
    domain = load_domain("teach")
    sampler = _Sampler(domain, random.Random(f"problem-set-{seed}"))
    problems: list[SubgoalProblem] = []
    scene: _Scene | None = None
    world: dict[str, Any] = {}
    taken: set[str] = set()
    for index in range(n):
        k = index // PROBLEMS_PER_SCENE
        if index % PROBLEMS_PER_SCENE == 0:
            world = generate_kitchen(scene_seed(seed, k), objects=objects)
            world_from_dict(world, domain.ontology, f"<scene {k} of problem set {seed}>")
            scene, taken = _Scene(world, domain), set()
        assert scene is not None
        text = sampler.next(scene, taken)
        if text is None:
            raise DanliError(f"generate_subgoal_problems: scene {k} of problem set {seed} allows no subgoal")
        taken.add(text)
        problems.append(SubgoalProblem(f"gen-s{seed}-{index:04d}", _copy(world), (text,)))
    return problems
