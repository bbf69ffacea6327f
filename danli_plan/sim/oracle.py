"""Plans of the PDDL domain as simulator actions: `Goto ?from ?to` becomes the shortest walk to a pose from
which `?to` can be handled (or the closed container that hides it), every other step the TEACh action on its
instance by id. For oracles (reference action sequences) and for checking that plans execute."""

from __future__ import annotations

from dataclasses import dataclass

from danli_plan.environment import Action
from danli_plan.plan import Plan, PlanStep
from danli_plan.plan_actions import interaction
from danli_plan.sim.simulator import Simulator


@dataclass(frozen=True)
class Execution:
    """What running a plan did: the primitive actions taken and, if it stopped early, where and why."""

    actions: tuple[Action, ...]
    failed_step: PlanStep | None = None
    reason: str | None = None

    @property
    def success(self) -> bool:
        return self.failed_step is None


def step_actions(sim: Simulator, step: PlanStep) -> list[Action] | None:
    """The primitive actions for one plan step in the simulator's current state; None when there are none
    (a Search for something that does not exist, a place that cannot be reached)."""
    name = step.action.lower()
    if name in ("goto", "search"):
        target = step.args[-1]
        if target not in sim.house.bodies:
            return None
        while sim.house.enclosed(target):  # walk to the closed container that hides it
            target = sim.house.bodies[target].parents[0]
        route = sim.route_to(target)
        return None if route is None else [Action(a) for a in route]
    known = interaction(step)
    return None if known is None else [Action(known[0], instance=known[1])]


def execute_plan(sim: Simulator, plan: Plan) -> Execution:
    """Run the plan's steps in turn, stopping at the first that cannot be turned into actions or whose action
    fails."""
    taken: list[Action] = []
    for step in plan:
        actions = step_actions(sim, step)
        if actions is None:
            return Execution(tuple(taken), step, "no way to do it here")
        for action in actions:
            result = sim.step(action)
            taken.append(action)
            if not result.success:
                return Execution(tuple(taken), step, result.reason)
    return Execution(tuple(taken))
