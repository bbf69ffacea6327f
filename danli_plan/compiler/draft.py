"""The value the passes hand on: the world, the goal requests, and what each pass decided so far."""

from __future__ import annotations

from dataclasses import dataclass, field

from danli_plan.compiler.explanation import Explanation
from danli_plan.compiler.goal_requests import GoalRequest
from danli_plan.domain import DomainSpec
from danli_plan.pddl.syntax import Atom
from danli_plan.world import Instance, WorldState


@dataclass
class Draft:
    """A problem being compiled; each pass reads it and fills in its own fields."""

    domain: DomainSpec
    world: WorldState
    requests: list[GoalRequest]
    prune: bool = True
    explanation: Explanation = field(default_factory=Explanation)
    kept: list[Instance] = field(default_factory=list)
    added: list[Instance] = field(default_factory=list)
    """Dummies and potential slices; they are not in the world state."""
    searchable: set[str] = field(default_factory=set)
    slice_of: dict[str, str] = field(default_factory=dict)
    assumed: set[Atom] = field(default_factory=set)
    """Facts assumed of dummies so that they still need the subgoal's work."""
    candidates: dict[tuple[int, int], list[str]] = field(default_factory=dict)
    """(request index, part index) -> instance ids that may fill that part."""
    destinations: dict[int, list[str]] = field(default_factory=dict)

    def instances(self) -> list[Instance]:
        return self.kept + self.added

    def by_id(self) -> dict[str, Instance]:
        return {i.id: i for i in self.instances()}
