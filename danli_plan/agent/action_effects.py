"""The known effects of the agent's own successful actions on what it believes, read from the domain's PDDL
action with its conditional effects: switching on a closed microwave with a potato slice inside cooks the
slice, a faucet running over the mug in the sink rinses and fills it, putting a slice into a hot pan cooks it.
A perception from frames often cannot see such a change (the door is shut, the slice covers a few pixels), so
the agent believes what its own action did, as DANLI's state fusion does: the direct effects (the microwave is
on) are certain; the conditional ones rest on beliefs that may be wrong (which burner a knob lights, whether
the pot holds water), so they are expected, believed until perception reports the state with confidence.

The action is applied to the part of the world it can reach (its arguments, what they hold two levels deep,
what the hand holds, and the instances of linked classes: a knob and its burner, a faucet and its sink), so
that compiling the facts stays cheap whatever the size of the room.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

from danli_plan.compiler import compile_problem
from danli_plan.domain import DomainSpec
from danli_plan.pddl.semantics import World
from danli_plan.pddl.syntax import Action, Literal
from danli_plan.plan import PlanStep
from danli_plan.world import WorldState

DEPTH = 2
"""Levels of contents an action may reach: a microwave, the bowl in it, the egg in the bowl."""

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
    actions = {name.lower(): a for name, a in domain.pddl.actions.items()}
    usable = [s for s in steps if (a := actions.get(s.action.lower())) is not None
              and len(a.parameters) == len(s.args) and all(arg in world.by_id for arg in s.args)]
    if not usable:
        return [None] * len(steps)
    reach = _reach(domain, world, tuple(arg for s in usable for arg in s.args))
    part = replace(world, instances=tuple(i for i in world.instances if i.id in reach))
    compiled = compile_problem(domain, part, [], prune=False)
    ids = {v: k for k, v in compiled.names.items()}
    semantics = World(domain.pddl, compiled.problem)
    states = {s.lower(): s for s in domain.ontology.states if s.lower() != domain.fact("holding").lower()}

    def effects(of: Action, binding: dict[str, str]) -> Effects:
        adds, deletes = semantics.effects(of, binding, compiled.problem.init)
        found: Effects = {}
        for atoms, value in ((deletes, False), (adds, True)):
            for atom in atoms:
                state = states.get(atom.predicate)
                if state is not None and len(atom.args) == 1 and atom.args[0] in compiled.names:
                    found[(compiled.names[atom.args[0]], state)] = value
        return found

    results: list[KnownEffects | None] = []
    for step in steps:
        if step not in usable:
            results.append(None)
            continue
        action = actions[step.action.lower()]
        binding = {variable: ids[arg] for (variable, _), arg in zip(action.parameters, step.args, strict=True)}
        direct = effects(replace(action, effects=tuple(e for e in action.effects if isinstance(e, Literal))), binding)
        every = effects(action, binding)
        results.append(KnownEffects(direct, {key: value for key, value in every.items() if key not in direct}))
    return results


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
