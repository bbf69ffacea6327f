"""States a subgoal's goal depends on that the agent has never observed with confidence: the planner's closed
world would take an unknown `isDirty` as false (a plate never seen dirty is clean, food goes on it), so the
world handed to the compiler, and the one in which the executor counts what already satisfied a subgoal,
takes each such state not to satisfy the goal (a state a noisy estimator reported once is no better known: a
cup seen clean in one frame is rinsed unless a second frame agrees): an unknown `not isDirty ?d` is planned as
dirty (a rinse is planned), an unknown `isCooked ?p` as not cooked (what the closed world does anyway). A
perception that reports every state (the oracle) leaves the world as it is. The executor replans once a frame shows an assumed
state the other way (the plate the agent walks up to is clean), so the walk to the instance is the look at it.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import replace

from danli_plan.agent.memory import WorldMemory
from danli_plan.compiler.goal_requests import resolve_goals
from danli_plan.domain import DomainSpec
from danli_plan.errors import DanliError
from danli_plan.subgoal import Subgoal
from danli_plan.world import WorldState

Assumed = frozenset[tuple[str, str, bool]]
"""(instance id, state, the value assumed) for each state taken against the goal."""


def goal_states(domain: DomainSpec, subgoals: Iterable[Subgoal]) -> dict[str, dict[str, bool]]:
    """Class -> state -> the value the subgoals' goal literals ask of an instance of that class (patients and
    destinations), over the states every instance of an affording class lists (`listed_states`: a perception
    that reports all states always has them; relations, the hand and derived facts are left out)."""
    try:
        requests = resolve_goals(list(subgoals), domain)
    except DanliError:
        return {}
    ontology = domain.ontology
    wanted: dict[str, dict[str, bool]] = {}
    for request in requests:
        for part in request.parts:
            for literal in part.literals:
                if literal.predicate not in ontology.listed_states or len(literal.args) != 1:
                    continue
                classes = part.classes if literal.args[0] == "?p" else request.destination_classes if literal.args[0] == "?d" else ()
                for cls in classes:
                    wanted.setdefault(cls, {})[literal.predicate] = not literal.negated
    return wanted


def assumed(domain: DomainSpec, memory: WorldMemory, subgoals: Iterable[Subgoal], assured: bool = True) -> Assumed:
    """The states the goal asks of an instance whose class affords them and that the agent does not know (as a
    goal's states are known, `WorldMemory.knows`; without `assured`, as other states are), each with the value
    that does not satisfy the goal."""
    wanted = goal_states(domain, subgoals)
    ontology = domain.ontology
    result: set[tuple[str, str, bool]] = set()
    for ident, instance in memory.instances.items():
        for state, value in wanted.get(instance.class_name, {}).items():
            affordance = ontology.state_affordances.get(state)
            if (affordance is not None and ontology.affords(instance.class_name, affordance)
                    and not memory.knows(ident, state, goal=assured)):
                result.add((ident, state, not value))
    return frozenset(result)


def planning_world(domain: DomainSpec, memory: WorldMemory, subgoals: Iterable[Subgoal], assured: bool = True,
                   known: bool = False) -> WorldState:
    """The memory's world state with the unknown states the goal depends on taken against it (`assumed`); with
    `known`, the other states the agent does not know left out (closed-world false to a planner: a pot that one frame
    of an estimator right 80% of the time showed filled is planned as empty and filled at the sink, not poured from)."""
    world = memory.world_state(domain.name, known_only=known)
    against: dict[str, dict[str, bool]] = {}
    for ident, state, value in assumed(domain, memory, subgoals, assured):
        against.setdefault(ident, {})[state] = value
    if not against:
        return world
    instances = tuple(replace(i, states={**i.states, **against[i.id]}) if i.id in against else i for i in world.instances)
    return replace(world, instances=instances)


def perceived(memory: WorldMemory, ident: str, state: str) -> bool:
    """Whether perception has reported the state with confidence and no action of the agent's has set it."""
    return (ident in memory.instances and (ident, state) not in memory.certain and (ident, state) not in memory.expected
            and memory.knows(ident, state, goal=True))


def contradicted(memory: WorldMemory, states: Assumed) -> frozenset[str]:
    """Ids of the instances of which perception has shown an assumed state the other way (what the agent's own
    actions changed is what the plan meant them to change)."""
    return frozenset(ident for ident, state, value in states
                     if perceived(memory, ident, state) and memory.instances[ident].states[state] != value)


def settled(memory: WorldMemory, states: Assumed) -> frozenset[str]:
    """Ids of the instances all of whose assumed states perception has reported since, none of them set by the
    agent's own actions (what those changed is the agent's doing: the plate it rinsed)."""
    idents = {ident for ident, _, _ in states if ident in memory.instances}
    return frozenset(ident for ident in idents if all(perceived(memory, i, s) for i, s, _ in states if i == ident))
