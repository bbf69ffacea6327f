"""Uniform-cost search over a compiled ground task (danli_plan.planners.ground_compile): the optimum of the
compiled task, to compare with the lifted optimum."""

from __future__ import annotations

import heapq
import itertools

from danli_plan.pddl.syntax import Atom
from danli_plan.planners.ground_compile import CompiledAction, CompiledTask


def _holds(condition: tuple[tuple[Atom, bool], ...], state: frozenset[Atom]) -> bool:
    return all((atom in state) == value for atom, value in condition)


def _apply(action: CompiledAction, state: frozenset[Atom]) -> frozenset[Atom]:
    fired = [e for e in action.effects if _holds(e.conditions, state)]
    deleted = {e.atom for e in fired if not e.value}
    return frozenset((state - deleted) | {e.atom for e in fired if e.value})


def cheapest_plan(task: CompiledTask, limit: int = 200_000) -> tuple[float, list[str]] | None:
    """(cost, compiled action names) of a cheapest plan, or None when there is none within `limit` expansions."""
    tie = itertools.count()
    frontier: list[tuple[float, int, frozenset[Atom], list[str]]] = [(0.0, next(tie), task.init, [])]
    best = {task.init: 0.0}
    for _ in range(limit):
        if not frontier:
            return None
        cost, _, state, plan = heapq.heappop(frontier)
        if _holds(task.goal, state):
            return cost, plan
        for action in task.actions:
            if _holds(action.precondition, state):
                successor, new = _apply(action, state), cost + action.cost
                if new < best.get(successor, float("inf")):
                    best[successor] = new
                    heapq.heappush(frontier, (new, next(tie), successor, [*plan, action.name]))
    return None
