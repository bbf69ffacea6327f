"""A complete custom planner: uniform-cost search (Dijkstra) over danli's grounding, in-process.

It is an example of the planner protocol (`danli_plan.planners.base`), not a fast planner: it has no
heuristic, so it expands every state cheaper than the goal. Use it as `--planner
examples.planners.bfs_planner:UniformCostPlanner`; see docs/adding-a-planner.md.
"""

from __future__ import annotations

import heapq
import itertools
import time

from danli_plan.pddl.grounder import GroundAction, Grounder
from danli_plan.pddl.semantics import World
from danli_plan.pddl.syntax import Atom
from danli_plan.planners.base import PlannerOutcome, PlanningTask

State = frozenset[Atom]


def applicable(action: GroundAction, state: State) -> bool:
    """Every precondition literal (atom, truth) has its truth in `state`."""
    return all((atom in state) == truth for atom, truth in action.precondition)


def apply(action: GroundAction, state: State) -> State:
    """The successor state: effect conditions are read in the old state; deletes come first, so an add wins."""
    successor = set(state)
    for effect in action.effects:
        if all((atom in state) == truth for atom, truth in effect.conditions):
            if effect.value:
                successor.add(effect.atom)
            else:
                successor.discard(effect.atom)
    return frozenset(successor)


class UniformCostPlanner:
    """Optimal for non-negative action costs: expands states cheapest first and stops at the first goal state."""

    name = "uniform-cost"
    check_every = 256
    """How many expansions between two looks at the clock."""

    def solve(self, task: PlanningTask, timeout_s: float) -> PlannerOutcome:
        start = time.perf_counter()
        deadline = start + timeout_s
        ground = Grounder(task.domain, task.problem).ground()
        world, goal = World(task.domain, task.problem), ground.goal
        if goal is False:  # the grounder proved it unreachable
            return PlannerOutcome("unsolvable", plan_s=time.perf_counter() - start, message="the goal is unreachable")
        tie = itertools.count()  # breaks cost ties first-in first-out, and keeps states out of comparisons
        frontier: list[tuple[float, int, State]] = [(0.0, next(tie), ground.init)]
        best: dict[State, float] = {ground.init: 0.0}
        came_from: dict[State, tuple[State, GroundAction]] = {}
        expanded = 0
        while frontier:
            cost, _, state = heapq.heappop(frontier)
            if cost > best[state]:
                continue  # a stale entry: the state was reached more cheaply since
            if goal is True or world.holds(goal, state, {}):
                plan: list[str] = []
                while state in came_from:
                    state, action = came_from[state]
                    plan.append(f"({action.name})")
                return PlannerOutcome("solved", tuple(reversed(plan)), cost, time.perf_counter() - start,
                                      f"{expanded} states expanded")
            if expanded % self.check_every == 0 and time.perf_counter() > deadline:
                return PlannerOutcome("timeout", plan_s=time.perf_counter() - start,
                                      message=f"{self.name} ran past {timeout_s:g} s after {expanded} expansions")
            expanded += 1
            for action in ground.actions:
                if applicable(action, state):
                    successor, new_cost = apply(action, state), cost + action.cost
                    if new_cost < best.get(successor, float("inf")):
                        best[successor] = new_cost
                        came_from[successor] = (state, action)
                        heapq.heappush(frontier, (new_cost, next(tie), successor))
        return PlannerOutcome("unsolvable", plan_s=time.perf_counter() - start,
                              message=f"every reachable state expanded ({expanded}); none satisfies the goal")
