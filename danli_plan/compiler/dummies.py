"""Pass 4, dummies: unobserved instances for what the subgoal needs but nobody has seen, and potential
slices of sliceable instances, so that plans can search for things and slice before slices exist.

A dummy `<Class>_dummy` is searchable (Search finds it, at a high cost, so real instances are preferred);
a dummy patient is assumed to still need the work (a dummy mug is dirty for `Mug isClean`). A potential
slice `<Slice>_from_<Whole>` is not observed and not searchable: only slicing its whole reveals it.
"""

from __future__ import annotations

from danli_plan.compiler.draft import Draft
from danli_plan.compiler.goal_formula import literal, pddl_name
from danli_plan.compiler.goal_requests import Part, needed_groups
from danli_plan.pddl.syntax import Atom, Not
from danli_plan.world import Instance


def add_dummies(draft: Draft) -> None:
    domain = draft.domain
    draft.searchable.update(i.id for i in draft.kept if not i.observed)
    for r, request in enumerate(draft.requests):
        for k, part in enumerate(request.parts):
            _fill_part(draft, (r, k), part, str(request.subgoal))
        if not draft.destinations.get(r) and request.destination_classes:
            dummy = _add_dummy(draft, request.destination_classes[0], f"no {request.destination_classes[0]} seen: destination of `{request.subgoal}`")
            draft.destinations[r] = [pddl_name(dummy.id)]
        for group, reason in needed_groups(request, domain):
            if not any(i.class_name in group for i in draft.instances()):
                _add_dummy(draft, group[0], f"none seen: {reason}")


def _fill_part(draft: Draft, key: tuple[int, int], part: Part, subgoal: str) -> None:
    """Make sure the part has at least `count` candidates, slicing wholes before searching."""
    candidates = draft.candidates[key]
    if len(candidates) >= part.count or part.instance:
        return
    domain = draft.domain
    for cls in part.classes:
        whole = domain.whole_of(cls)
        if whole is None:
            continue
        wholes = [i for i in draft.instances() if i.class_name == whole.whole and not i.state(domain.slice_predicate or "")]
        if not wholes:
            wholes = [_add_dummy(draft, whole.whole, f"no {whole.whole} seen: its slices fill `{subgoal}`")]
        needed = min(whole.max, part.count - len(candidates))
        for source in wholes:
            for n in range(1, needed + 1):
                piece = Instance(f"{cls}_from_{source.id}_{n}", cls, observed=False, parents=())
                if piece.id not in draft.slice_of:
                    draft.added.append(piece)
                    draft.slice_of[piece.id] = source.id
                    draft.explanation.dummies[piece.id] = f"a slice that slicing {source.id} would make"
                if pddl_name(piece.id) not in candidates:
                    candidates.append(pddl_name(piece.id))
        if len(candidates) >= part.count:
            return
    while len(candidates) < part.count:
        dummy = _add_dummy(draft, part.classes[0], f"no {part.classes[0]} left that still needs `{subgoal}`")
        candidates.append(pddl_name(dummy.id))
        for template in part.literals:
            if template.variables() == {"?p"}:
                goal = literal(template, {"?p": pddl_name(dummy.id)})
                if isinstance(goal, Not) and isinstance(goal.formula, Atom):
                    draft.assumed.add(goal.formula)


def _add_dummy(draft: Draft, class_name: str, reason: str) -> Instance:
    taken = {i.id for i in draft.instances()} | set(draft.world.by_id)
    ident, n = f"{class_name}_dummy", 1
    while ident in taken:
        n += 1
        ident = f"{class_name}_dummy{n}"
    dummy = Instance(ident, class_name, observed=False)
    draft.added.append(dummy)
    draft.searchable.add(ident)
    draft.explanation.dummies[ident] = reason
    return dummy
