"""danli's compiled grounding as a unified-planning problem: one boolean fluent per atom, one action without
parameters per compiled action, costs as `MinimizeActionCosts`. Names are danli's own (`robotat_start`), so no
object or predicate name of the domain can clash with an engine's keywords."""

from __future__ import annotations

import re
from typing import TYPE_CHECKING, Any

from danli_plan.pddl.grounder import Condition
from danli_plan.pddl.syntax import Atom
from danli_plan.planners.ground_compile import CompiledTask

if TYPE_CHECKING:
    import unified_planning.model


def _fluent_name(atom: Atom, used: set[str]) -> str:
    base = "f_" + re.sub(r"[^a-z0-9_]", "_", "_".join((atom.predicate, *atom.args)).lower())
    name, n = base, 0
    while name in used:
        n += 1
        name = f"{base}__{n}"
    used.add(name)
    return name


def to_up_ground_problem(task: CompiledTask) -> unified_planning.model.Problem:
    """The compiled task as a unified-planning problem (costs only when some action costs something)."""
    from unified_planning.model import Fluent, InstantaneousAction, MinimizeActionCosts, Problem
    from unified_planning.shortcuts import And, BoolType, Int, Not

    problem = Problem("danli-ground")
    used: set[str] = set()
    fluents = {}
    for atom in task.atoms:
        fluent = Fluent(_fluent_name(atom, used), BoolType())
        problem.add_fluent(fluent, default_initial_value=False)
        fluents[atom] = fluent()
    for atom in task.init:
        problem.set_initial_value(fluents[atom], True)

    def condition(literals: Condition) -> Any:
        parts = [fluents[a] if v else Not(fluents[a]) for a, v in literals]
        return parts[0] if len(parts) == 1 else And(parts)

    costs = {}
    for compiled in task.actions:
        action = InstantaneousAction(compiled.name)
        for atom, value in compiled.precondition:
            action.add_precondition(fluents[atom] if value else Not(fluents[atom]))
        for effect in compiled.effects:
            action.add_effect(fluents[effect.atom], effect.value, condition(effect.conditions) if effect.conditions else True)
        problem.add_action(action)
        costs[action] = Int(compiled.cost)
    for atom, value in task.goal:
        problem.add_goal(fluents[atom] if value else Not(fluents[atom]))
    if any(a.cost for a in task.actions):
        problem.add_quality_metric(MinimizeActionCosts(costs, default=Int(0)))
    return problem
