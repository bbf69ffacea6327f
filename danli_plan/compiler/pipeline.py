"""Run the passes in order and hand back the compiled problem with its explanation."""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from danli_plan.compiler.candidates import find_candidates
from danli_plan.compiler.draft import Draft
from danli_plan.compiler.dummies import add_dummies
from danli_plan.compiler.explanation import Explanation
from danli_plan.compiler.facts import build_distances, build_init, build_objects
from danli_plan.compiler.goal_formula import parent_predicate, pddl_name, request_formula
from danli_plan.compiler.goal_requests import resolve_goals
from danli_plan.compiler.select import select_relevant
from danli_plan.domain import DomainSpec
from danli_plan.files import atomic_write
from danli_plan.pddl import writer
from danli_plan.pddl.syntax import And, Atom, Problem
from danli_plan.subgoal import Subgoal
from danli_plan.world import WorldState

if TYPE_CHECKING:
    import unified_planning.model

@dataclass(frozen=True)
class CompiledProblem:
    """A PDDL problem for a domain, with the map back to instance ids and what the compiler did."""

    domain: DomainSpec
    problem: Problem
    names: dict[str, str]
    """PDDL object name -> instance id (or the agent object)."""
    explanation: Explanation
    subgoals: tuple[Subgoal, ...]
    total_instances: int
    compile_s: float

    @property
    def kept_instances(self) -> int:
        return len(self.explanation.kept)

    def problem_pddl(self) -> str:
        return writer.problem(self.problem)

    def write_pddl(self, folder: Path) -> tuple[Path, Path]:
        """Write domain.pddl and problem.pddl into `folder` (each atomically)."""
        domain_path, problem_path = folder / "domain.pddl", folder / "problem.pddl"
        atomic_write(domain_path, self.domain.pddl_text)
        atomic_write(problem_path, self.problem_pddl())
        return domain_path, problem_path

    def to_unified_planning(self) -> unified_planning.model.Problem:
        """The same problem as a unified-planning `Problem`, for its engines and tools."""
        from danli_plan.planners.up_bridge import to_up_problem

        return to_up_problem(self.domain.pddl_text, self.problem_pddl())


def compile_problem(domain: DomainSpec, world: WorldState, subgoals: list[Subgoal], prune: bool = True) -> CompiledProblem:
    """Compile subgoals on a world state into a problem (the subgoals are achieved together)."""
    start = time.perf_counter()
    draft = Draft(domain, world, resolve_goals(subgoals, domain), prune)
    select_relevant(draft)
    find_candidates(draft)
    add_dummies(draft)
    objects = build_objects(draft)
    init = frozenset(build_init(draft))
    numeric = {**build_distances(draft), Atom("total-cost", ()): 0.0}
    all_objects = [pddl_name(i.id) for i in draft.instances()]
    parent = parent_predicate(domain)
    goals = [request_formula(request, {k: draft.candidates[(r, k)] for k in range(len(request.parts))},
                             draft.destinations.get(r, []), all_objects, parent)
             for r, request in enumerate(draft.requests)]
    problem = Problem("danli", domain.pddl.name, objects, init, numeric,
                      goals[0] if len(goals) == 1 else And(tuple(goals)), "total-cost")  # no subgoals: And(()) is true
    return CompiledProblem(domain, problem, _names(draft), draft.explanation, tuple(subgoals), len(world.instances),
                           time.perf_counter() - start)


def compile_facts(domain: DomainSpec, world: WorldState) -> tuple[Problem, dict[str, str]]:
    """The world's objects and initial state as a problem with no goal and no distances, nothing pruned, with the
    map back to instance ids: the same objects and facts as `compile_problem(domain, world, [], prune=False)`, at
    a fraction of its cost, for reading what an action does (danli_plan.agent.action_effects)."""
    draft = Draft(domain, world, [], prune=False)
    select_relevant(draft)
    add_dummies(draft)
    problem = Problem("danli", domain.pddl.name, build_objects(draft), frozenset(build_init(draft)), {}, And(()), "total-cost")
    return problem, _names(draft)


def _names(draft: Draft) -> dict[str, str]:
    """PDDL object name -> instance id (or the agent object)."""
    names = {pddl_name(i.id): i.id for i in draft.instances()}
    names[draft.domain.agent_object] = draft.domain.agent_object
    return names
