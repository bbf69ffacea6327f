"""What a receptacle keeps doing to what lies in it, read from the domain: the conditional effects of putting an
instance where the agent believes it lies (a sink under a running faucet rinses and fills the bowl in it, a lit
burner heats the pan on it, a hot pan cooks the slice in it). What such a receptacle holds has those states
whoever put it there: the dish a previous player rinsed is clean while the faucet runs over it, and stays clean
when the agent takes it out. A perception from frames sees them only as noisy scores, so the agent expects them
(danli_plan.agent.memory.WorldMemory.expect) where it does not know them, before it plans; an effect's
conditions must rest on what it knows (the faucet seen on), as for the effects of its own actions.
"""

from __future__ import annotations

from danli_plan.agent.action_effects import PLACE, known_effects_of
from danli_plan.agent.memory import WorldMemory
from danli_plan.domain import DomainSpec
from danli_plan.plan import PlanStep
from danli_plan.world import WorldState


def expect_standing(memory: WorldMemory, domain: DomainSpec) -> dict[tuple[str, str], bool]:
    """Expect the states that the receptacles the agent knows to be working give what lies in them, where the
    agent does not know those states; returns what it expected. A perception that reports every state (the
    oracle) leaves nothing unknown, so nothing is computed."""
    ontology = domain.ontology
    afforded = {cls: ontology.default_states(cls) for cls in {i.class_name for i in memory.instances.values()}}
    unknown = [i for i in memory.instances.values()
               if i.parents and i.parents[0] in memory.instances and i.id != memory.holding and i.id not in memory.excluded
               and any(not memory.knows(i.id, s, goal=True) for s in afforded[i.class_name])]
    if not unknown:
        return {}
    world = memory.world_state(domain.name, known_only=True)
    working = _working(domain, world)
    unknown = [i for i in unknown if i.parents[0] in working]
    if not unknown:
        return {}
    steps = [PlanStep(PLACE, (i.id, i.parents[0])) for i in unknown]
    expected: dict[tuple[str, str], bool] = {}
    for effects in known_effects_of(domain, world, steps):
        for (ident, state), value in (effects.conditional.items() if effects is not None else ()):
            if state in ontology.listed_states and not memory.knows(ident, state, goal=True):
                expected[(ident, state)] = value
    for (ident, state), value in expected.items():
        memory.expect(ident, state, value)
    return expected


def _working(domain: DomainSpec, world: WorldState) -> set[str]:
    """Ids of the receptacles that may be doing something to what lies in them: those with a state known to hold
    (a lit burner, a hot pan), and those a link reaches from an instance with one (the sink of a running faucet).
    The rest (a counter, a shelf, a closed cabinet) are not read: a compilation per plan is not free."""
    working = {i.id for i in world.instances if any(i.states.values())}
    for link in domain.links:
        if any(i.class_name in link.sources and i.id in working for i in world.instances):
            working |= {i.id for i in world.instances if i.class_name in link.targets}
    return working
