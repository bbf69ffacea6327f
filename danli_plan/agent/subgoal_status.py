"""Whether a subgoal holds in a world state: the instances that satisfy it, found by the compiler's own
candidate pass (it excludes instances that already satisfy a subgoal, so that "make another" plans anew)."""

from __future__ import annotations

from danli_plan.compiler.candidates import find_candidates
from danli_plan.compiler.draft import Draft
from danli_plan.compiler.goal_requests import resolve_goals
from danli_plan.compiler.select import select_relevant
from danli_plan.domain import DomainSpec
from danli_plan.errors import DanliError
from danli_plan.subgoal import Subgoal
from danli_plan.world import WorldState


def achieved_by(domain: DomainSpec, world: WorldState, subgoal: Subgoal) -> frozenset[str]:
    """Ids of the instances for which the subgoal holds in `world` (none for a subgoal the domain rejects)."""
    try:
        draft = Draft(domain, world, resolve_goals([subgoal], domain))
        select_relevant(draft)
        find_candidates(draft)
    except DanliError:
        return frozenset()
    return frozenset(draft.explanation.excluded)
