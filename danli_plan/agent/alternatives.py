"""The classes a search may take for the one a plan's dummy stands for: a tool the subgoal needs one of a group of
(`need` in the domain's planning.json: a butter knife slices as a knife does), so that a search for the knife the
plan picked ends at the butter knife it sees, and the agent plans again with it."""

from __future__ import annotations

from danli_plan.compiler.goal_requests import needed_groups, resolve_goals
from danli_plan.domain import DomainSpec
from danli_plan.errors import DanliError
from danli_plan.subgoal import Subgoal


def serving(domain: DomainSpec, subgoal: Subgoal, cls: str) -> frozenset[str]:
    """`cls` and, when it is a tool of the subgoal (not its patient or destination), the other classes of each group
    of alternatives the subgoal needs one of that holds it."""
    try:
        requests = resolve_goals([subgoal], domain)
    except DanliError:
        return frozenset({cls})
    found = {cls}
    for request in requests:
        if any(cls in part.classes for part in request.parts) or cls in request.destination_classes:
            continue
        found.update(c for group, _ in needed_groups(request, domain) if cls in group for c in group)
    return frozenset(found)
