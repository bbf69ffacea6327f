"""The known effects of the agent's own successful actions on what it believes, read from the domain's PDDL
action with its conditional effects: switching on a closed microwave with a potato slice inside cooks the
slice, a faucet running over the mug in the sink rinses and fills it, putting a slice into a hot pan cooks it.
A perception from frames often cannot see such a change (the door is shut, the slice covers a few pixels), so
the agent believes what its own action did, as DANLI's state fusion does: the direct effects (the microwave is
on) are certain; the conditional ones rest on beliefs that may be wrong (which burner a knob lights, whether
the pot holds water), so they are expected, believed until perception reports the state with confidence.

The action is applied to the part of the world it can reach (its arguments, what they hold two levels deep,
what the hand holds, and the instances of linked classes: a knob and its burner, a faucet and its sink), so
that compiling the facts stays cheap whatever the size of the room; the latest compilations are kept, keyed by
what they read of that part (`_part_key`), since the agent reads one action's effects twice (the grounding what
it may change, the executor what it did) in the same belief.
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Mapping
from dataclasses import dataclass, field, replace

from danli_plan.compiler import compile_facts
from danli_plan.domain import DomainSpec
from danli_plan.pddl.semantics import World
from danli_plan.pddl.syntax import Action, And, Atom, Effect, ForallEffect, Literal, When
from danli_plan.plan import PlanStep
from danli_plan.world import Instance, WorldState

PLACE = "Place"
"""The domain's action that puts an item into or onto a receptacle: its effects are what a receptacle does to
what lies in it."""
DEPTH = 2
"""Levels of contents an action may reach: a microwave, the bowl in it, the egg in the bowl."""

KEPT = 8
"""Compilations of parts of the world kept for reuse (the least recently used out): one action's readings follow
each other."""

Effects = dict[tuple[str, str], bool]
"""(instance id, state) -> the value the action gave it."""


@dataclass(frozen=True)
class KnownEffects:
    """What a successful step did to the states, by the domain: `direct` (its unconditional effects) and
    `conditional` (those of its `when` clauses whose conditions the belief met), never both for one state."""

    direct: Effects = field(default_factory=dict)
    conditional: Effects = field(default_factory=dict)


def known_effects(domain: DomainSpec, world: WorldState, step: PlanStep) -> KnownEffects | None:
    """The states the step sets when it succeeds in `world` (the belief before it), over the ontology's states
    except the hand's, which the memory tracks itself; None when the domain has no such action or an argument
    is not in the world."""
    return known_effects_of(domain, world, [step])[0]


def known_effects_of(domain: DomainSpec, world: WorldState, steps: list[PlanStep]) -> list[KnownEffects | None]:
    """`known_effects` of each step, each read in `world` as it is (not one after the other), from one
    compilation of the part of the world the steps reach."""
    reading = _Reading.of(domain, world, steps)
    results: list[KnownEffects | None] = []
    for step in steps:
        if reading is None or step not in reading.usable:
            results.append(None)
            continue
        action, binding = reading.bound(step)
        direct = reading.effects(replace(action, effects=tuple(e for e in action.effects if isinstance(e, Literal))), binding)
        every = reading.effects(action, binding)
        results.append(KnownEffects(direct, {key: value for key, value in every.items() if key not in direct}))
    return results


def changeable(domain: DomainSpec, world: WorldState, step: PlanStep) -> set[tuple[str, str]] | None:
    """The (instance id, state) pairs a successful step may change, by the domain: its effects with those of
    every `when` clause whose relations hold in `world` whatever the states (each state some action sets taken as
    possibly true; a clause that needs a state false is read in `world` as it is), and what the receptacles it
    may change then do to what lies in them (PLACE's effects there: the pan on the burner a knob lit cooks what is
    in it). A faucet switched on may rinse and fill what the belief puts in its sink; putting a slice on a plate
    changes none of the plate's states. None when the domain has no such action or an argument is not in the world."""
    reading = _Reading.of(domain, world, [step])
    if reading is None:
        return None
    action, binding = reading.bound(step)
    fluents = _fluents(domain)
    possible = reading.init | {Atom(f, (o,)) for f in fluents for o in reading.objects}
    found = set(reading.effects(action, binding)) | set(reading.effects(action, binding, possible))
    adds, deletes = reading.semantics.effects(action, binding, possible)
    touched = set(binding.values()) | {a.args[0] for a in adds | deletes if len(a.args) == 1}
    place = reading.actions.get(PLACE.lower())
    if place is not None and len(place.parameters) == 2:
        (item, _), (receptacle, _) = place.parameters
        parent = domain.fact("parent").lower()
        for atom in reading.init:
            if atom.predicate == parent and len(atom.args) == 2 and atom.args[1] in touched:
                found |= set(reading.effects(place, {item: atom.args[0], receptacle: atom.args[1]}, possible))
    return found


def held_argument(domain: DomainSpec, action: str) -> int | None:
    """The position of the parameter that the action's precondition says is held (Place's item, Slice's knife),
    None when it has none."""
    found = {a.name.lower(): a for a in domain.pddl.actions.values()}.get(action.lower())
    if found is None:
        return None
    held = domain.fact("holding").lower()
    parts = found.precondition.parts if isinstance(found.precondition, And) else (found.precondition,)
    picked = {p.args[0] for p in parts if isinstance(p, Atom) and p.predicate == held and len(p.args) == 1}
    return next((k for k, (variable, _) in enumerate(found.parameters) if variable in picked), None)


@dataclass(frozen=True)
class _Reading:
    """The part of the world some steps reach, compiled once, and the domain's semantics to read effects in it."""

    usable: tuple[PlanStep, ...]
    actions: dict[str, Action]
    names: Mapping[str, str]
    semantics: World
    init: frozenset[Atom]
    objects: tuple[str, ...]
    states: dict[str, str]

    @staticmethod
    def of(domain: DomainSpec, world: WorldState, steps: list[PlanStep]) -> _Reading | None:
        actions = {name.lower(): a for name, a in domain.pddl.actions.items()}
        usable = tuple(s for s in steps if (a := actions.get(s.action.lower())) is not None
                       and len(a.parameters) == len(s.args) and all(arg in world.by_id for arg in s.args))
        if not usable:
            return None
        reach = _reach(domain, world, tuple(arg for s in usable for arg in s.args))
        part = replace(world, instances=tuple(i for i in world.instances if i.id in reach))
        names, semantics = COMPILATIONS.of(domain, part)
        states = {s.lower(): s for s in domain.ontology.states if s.lower() != domain.fact("holding").lower()}
        return _Reading(usable, actions, names, semantics, semantics.problem.init, tuple(names), states)

    def bound(self, step: PlanStep) -> tuple[Action, dict[str, str]]:
        action = self.actions[step.action.lower()]
        ids = {v: k for k, v in self.names.items()}
        return action, {variable: ids[arg] for (variable, _), arg in zip(action.parameters, step.args, strict=True)}

    def effects(self, of: Action, binding: dict[str, str], state: frozenset[Atom] | None = None) -> Effects:
        adds, deletes = self.semantics.effects(of, binding, self.init if state is None else state)
        found: Effects = {}
        for atoms, value in ((deletes, False), (adds, True)):
            for atom in atoms:
                known = self.states.get(atom.predicate)
                if known is not None and len(atom.args) == 1 and atom.args[0] in self.names:
                    found[(self.names[atom.args[0]], known)] = value
        return found


class Compilations:
    """The latest compilations of parts of the world (`_part_key` -> the domain, the compiled part's object names ->
    ids and its semantics), the least recently used dropped beyond `size`: the grounding's reading of what an action
    may change and the executor's known effects read the same part one after the other."""

    def __init__(self, size: int) -> None:
        self.size = size
        self.kept: OrderedDict[tuple[object, ...], tuple[DomainSpec, Mapping[str, str], World]] = OrderedDict()

    def of(self, domain: DomainSpec, part: WorldState) -> tuple[Mapping[str, str], World]:
        """The part's object names -> ids and the domain's semantics over its facts, compiled unless one of the
        latest compilations read the same of it in the same domain."""
        key = _part_key(part)
        kept = self.kept.get(key)
        if kept is None or kept[0] is not domain:
            problem, names = compile_facts(domain, part)
            kept = self.kept[key] = (domain, names, World(domain.pddl, problem))
        self.kept.move_to_end(key)
        while len(self.kept) > self.size:
            self.kept.popitem(last=False)
        return kept[1], kept[2]

    def clear(self) -> None:
        self.kept.clear()


COMPILATIONS = Compilations(KEPT)


def _part_key(part: WorldState) -> tuple[object, ...]:
    """All that compiling the facts reads of a part of the world (compiler.facts: each instance's class, states,
    parents, whether it was observed, its centroid for links; what the agent holds), in the part's order; a
    confidence or a size is not read."""
    return (part.domain, part.agent.holding, tuple(_instance_key(i) for i in part.instances))


def _instance_key(instance: Instance) -> tuple[object, ...]:
    centroid = None if instance.centroid is None else tuple(instance.centroid)  # a caller's list hashes as a tuple
    return (instance.id, instance.class_name, instance.observed, tuple(sorted(instance.states.items())), tuple(instance.parents),
            centroid)


def _fluents(domain: DomainSpec) -> set[str]:
    """The one-argument predicates some action of the domain sets or clears (the states an action may change)."""
    found: set[str] = set()
    pending: list[Effect] = [e for a in domain.pddl.actions.values() for e in a.effects]
    while pending:
        effect = pending.pop()
        if isinstance(effect, Literal) and len(effect.atom.args) == 1:
            found.add(effect.atom.predicate)
        elif isinstance(effect, When | ForallEffect):
            pending.extend(effect.effects)
    return found


def _reach(domain: DomainSpec, world: WorldState, args: tuple[str, ...]) -> set[str]:
    linked = set().union(*(link.sources | link.targets for link in domain.links)) if domain.links else set()
    reach = set(args) | {i.id for i in world.instances if i.class_name in linked}
    if world.agent.holding:
        reach.add(world.agent.holding)
    level = set(reach)
    for _ in range(DEPTH):
        level = {child for parent in level for child in world.children.get(parent, ())} - reach
        reach |= level
    return reach
