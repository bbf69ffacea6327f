"""Check a plan against a problem: every precondition holds in turn and the goal holds at the end."""

from __future__ import annotations

from dataclasses import dataclass

from danli_plan.errors import PlanFileError, did_you_mean
from danli_plan.pddl import writer
from danli_plan.pddl.semantics import State, World, ground_formula
from danli_plan.pddl.syntax import Domain, Problem
from danli_plan.plan import Plan


@dataclass(frozen=True)
class Validation:
    """The verdict on a plan: its cost when valid, else the first failing step and why."""

    valid: bool
    cost: float
    failed_step: int | None = None
    reason: str = ""
    final_state: State = frozenset()


def validate_plan(domain: Domain, problem: Problem, plan: Plan, world: World | None = None) -> Validation:
    """Simulate `plan` from the initial state; names are matched case-insensitively.

    An action or object the problem does not have is a PlanFileError (bad input, not an invalid plan).
    """
    world = world or World(domain, problem)
    state: State = problem.init
    total = 0.0
    for index, step in enumerate(plan):
        name = step.action.lower()
        action = domain.actions.get(name)
        if action is None:
            raise PlanFileError(f"step {index + 1}: unknown action `{step.action}`{did_you_mean(name, domain.actions)}")
        args = tuple(a.lower() for a in step.args)
        if len(args) != len(action.parameters):
            raise PlanFileError(f"step {index + 1}: `{name}` takes {len(action.parameters)} argument(s), found {len(args)}")
        for arg, (param, type_name) in zip(args, action.parameters, strict=False):
            if arg not in world.object_types:
                raise PlanFileError(f"step {index + 1}: unknown object `{arg}`{did_you_mean(arg, world.object_types)}")
            if not world.is_a(arg, type_name):
                return Validation(False, total, index, f"step {index + 1} {step}: `{arg}` is a {world.object_types[arg]}, "
                                  f"expected a {type_name} for {param}")
        binding = dict(zip((p for p, _ in action.parameters), args, strict=False))
        failed = world.first_false(action.precondition, state, binding)
        if failed is not None:
            why = writer.formula(ground_formula(failed, binding))
            return Validation(False, total, index, f"step {index + 1} {step}: precondition {why} does not hold")
        state, cost = world.apply(action, binding, state)
        total += cost
    missing = world.first_false(problem.goal, state, {})
    if missing is not None:
        return Validation(False, total, None, f"the goal is not reached: {writer.formula(missing)} does not hold", state)
    return Validation(True, total, None, "", state)
