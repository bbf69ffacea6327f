"""Pass 3, candidates: which kept instances may fill each part of a request; those that already
satisfy it are not candidates, so that "make another coffee" plans a new one (as DANLI does)."""

from __future__ import annotations

from danli_plan.compiler.draft import Draft
from danli_plan.compiler.facts import build_init
from danli_plan.compiler.goal_formula import anchor_formula, parent_predicate, pddl_name
from danli_plan.errors import SubgoalError, did_you_mean
from danli_plan.pddl.semantics import World
from danli_plan.pddl.syntax import Problem
from danli_plan.world import Instance


def find_candidates(draft: Draft) -> None:
    world = draft.world
    kept_ids = {i.id for i in draft.kept}
    for r, request in enumerate(draft.requests):
        for name in (*(p.instance for p in request.parts), request.destination_instance):
            if name and name not in world.by_id:
                raise SubgoalError(f"subgoal `{request.subgoal}`: no instance `{name}` in the world state{did_you_mean(name, world.by_id)}")
        for k, part in enumerate(request.parts):
            if part.instance:
                draft.candidates[(r, k)] = [pddl_name(part.instance)]
            else:
                draft.candidates[(r, k)] = [pddl_name(i.id) for i in _nearest_first(draft, part.classes) if i.id in kept_ids]
        if request.destination_instance:
            draft.destinations[r] = [pddl_name(request.destination_instance)]
        else:
            draft.destinations[r] = [pddl_name(i.id) for i in _nearest_first(draft, request.destination_classes) if i.id in kept_ids]
    _exclude_satisfied(draft)


def _nearest_first(draft: Draft, classes: tuple[str, ...]) -> list[Instance]:
    return draft.world.nearest_first(i for i in draft.world.instances if i.class_name in classes)


def _exclude_satisfied(draft: Draft) -> None:
    domain = draft.domain
    state = frozenset(build_init(draft))  # before dummies are added: the kept instances' full initial state
    objects = [pddl_name(i.id) for i in draft.kept]
    world = World(domain.pddl, Problem("check", domain.name, {o: "object" for o in objects}, state))
    parent = parent_predicate(domain)
    originals = {pddl_name(i.id): i.id for i in draft.kept}
    for r, request in enumerate(draft.requests):
        if request.parts[0].instance:
            continue
        parts = {k: draft.candidates[(r, k)] for k in range(len(request.parts))}
        remaining = []
        for anchor in parts[0]:
            formula = anchor_formula(request, anchor, parts, draft.destinations[r], objects, parent)
            if world.holds(formula, state, {}):
                draft.explanation.excluded[originals[anchor]] = f"already satisfies `{request.subgoal}`"
            else:
                remaining.append(anchor)
        draft.candidates[(r, 0)] = remaining
