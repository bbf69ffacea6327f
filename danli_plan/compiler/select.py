"""Pass 2, relevance pruning: keep the instances a subgoal can need and drop the rest.

Kept: instances of relevant classes (patients, destinations, tools), their ancestors, the contents of
kept instances that move with them or fill a single slot, partners of links (knob and burner), the
held instance, and one free surface to put things down.
"""

from __future__ import annotations

from danli_plan.compiler.draft import Draft
from danli_plan.compiler.goals import relevant_classes
from danli_plan.domain import DomainSpec
from danli_plan.world import horizontal_distance


def select_relevant(draft: Draft) -> None:
    world, domain, why = draft.world, draft.domain, draft.explanation
    if not draft.prune:
        for instance in world.instances:
            why.keep(instance.id, "pruning is off")
        draft.kept = list(world.instances)
        return
    classes: dict[str, str] = {}
    named: dict[str, str] = {}
    for request in draft.requests:
        for cls, reason in relevant_classes(request, domain).items():
            classes.setdefault(cls, reason)
        for part in request.parts:
            if part.instance:
                named[part.instance] = f"patient of `{request.subgoal}`"
        if request.destination_instance:
            named[request.destination_instance] = f"destination of `{request.subgoal}`"
    frontier: list[str] = []
    for instance in world.instances:
        reason = named.get(instance.id) or classes.get(instance.class_name)
        if reason and why.keep(instance.id, reason):
            frontier.append(instance.id)
    held = world.agent.holding
    if held and why.keep(held, "held by the agent"):
        frontier.append(held)
    _close(draft, frontier)
    _free_surface(draft)
    draft.kept = [i for i in world.instances if i.id in why.kept]
    for instance in world.instances:
        if instance.id not in why.kept:
            why.pruned[instance.id] = "no subgoal needs its class"


def _close(draft: Draft, frontier: list[str]) -> None:
    """Add ancestors, contents that matter, and link partners until nothing changes."""
    world, domain, why = draft.world, draft.domain, draft.explanation
    single_slot = domain.class_facts.get(domain.facts.get("single_slot", ""), frozenset())
    linked = [(link.sources, link.targets) for link in domain.links]
    while frontier:
        current = world.by_id[frontier.pop()]
        related: list[tuple[str, str]] = [(p, f"holds {current.id}") for p in current.parents]
        if _holdable(domain, current.class_name) or current.class_name in single_slot:
            related += [(c, f"inside {current.id}") for c in world.children.get(current.id, ())]
        for sources, targets in linked:
            if current.class_name in sources:
                related += [(t.id, f"linked to {current.id}") for c in targets for t in world.of_class(c)]
            if current.class_name in targets:
                related += [(s.id, f"linked to {current.id}") for c in sources for s in world.of_class(c)]
        for other, reason in related:
            if other in world.by_id and why.keep(other, reason):
                frontier.append(other)


def _free_surface(draft: Draft) -> None:
    """Keep the nearest free surface when nothing kept could take what the agent puts down."""
    world, domain, why = draft.world, draft.domain, draft.explanation
    surfaces = [i for i in world.instances if i.class_name in domain.free_surfaces and not i.parents]
    if not surfaces or any(i in why.kept for i in (s.id for s in surfaces)):
        return
    origin = world.agent.position
    best = min(surfaces, key=lambda s: horizontal_distance(origin, s.centroid) if origin and s.centroid else float("inf"))
    if why.keep(best.id, "a free surface to put things down"):
        _close(draft, [best.id])


def _holdable(domain: DomainSpec, class_name: str) -> bool:
    """Whether instances of the class can be held, so that their contents move with them."""
    held_type = domain.pddl.predicates[domain.fact("holding").lower()][0][1]
    return held_type in domain.pddl.ancestors(domain.type_of(class_name))
