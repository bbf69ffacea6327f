"""Joint planning: one plan for every subgoal still to do, so that the agent does not walk to the sink for the
mug, back to the counter, and to the sink again for the plate.

The executor asks for a joint plan when a subgoal needs a plan and more subgoals follow; the plan is kept only
when the joint problem compiles and plans within a budget (else the subgoal is planned alone, and the choice
is traced). The joint plan runs with the same monitoring; once the subgoal at hand holds, the rest of the plan
carries over to the next subgoal (`JointPlan`). An exception drops the carried steps and sends the subgoal at
hand to per-subgoal recovery: joint planning resumes with the next subgoal.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from enum import Enum
from typing import Protocol, runtime_checkable

from danli_plan.agent.memory import WorldMemory
from danli_plan.agent.plan_source import PlanAttempt
from danli_plan.plan import PlanStep
from danli_plan.subgoal import Subgoal, instance_class


class PlanScope(Enum):
    """Whether a plan was made for the remaining subgoals together or for the subgoal at hand alone."""

    JOINT = "joint"
    PER_SUBGOAL = "per-subgoal"


@dataclass(frozen=True)
class JointConfig:
    """Joint planning's settings: on or off (off by default: on 100 generated episodes it did not pay, see
    docs/agent.md); the time a joint plan may take; whether a failed joint plan falls back to planning the
    subgoal alone (else it counts as a failed plan); how many subgoals one joint problem holds."""

    enabled: bool = False
    budget_s: float = 3.0
    fallback: bool = True
    horizon: int = 2
    """Subgoals in one joint problem at most (the one at hand included)."""


@runtime_checkable
class JointPlanSource(Protocol):
    """A plan source that can plan several subgoals in one problem (DANLI's does; hand-written procedures do not)."""

    name: str

    def plan_together(self, memory: WorldMemory, subgoals: Sequence[Subgoal], timeout_s: float) -> PlanAttempt: ...


@dataclass(frozen=True)
class JointPlan:
    """What a joint plan leaves for the subgoals after the one at hand: the subgoals it was made for, as
    predicted (the next first); the steps not yet executed (used only when the next subgoal runs as predicted,
    not bound to other instances); and for each subgoal the instances that do not count as achieving it (those
    that satisfied it when the plan was made, and those claimed by an earlier subgoal since)."""

    subgoals: tuple[Subgoal, ...]
    steps: tuple[PlanStep, ...]
    baselines: tuple[frozenset[str], ...]
    planned: int = 0
    """How many of the subgoals, from the next, the steps are for (the joint problem's; those after it only
    share the baselines)."""

    def continues(self, subgoal: Subgoal) -> bool:
        """Whether the plan was made with this (predicted) subgoal next."""
        return bool(self.subgoals) and self.subgoals[0] == subgoal

    def baseline(self) -> frozenset[str]:
        return self.baselines[0]

    def hands_on(self) -> bool:
        """Whether the steps go on to a later subgoal once the next one holds (else they all serve the next one,
        down to the plan's last step: turning the faucet off)."""
        return self.planned > 1

    def planning(self, count: int) -> JointPlan:
        """The same record for a new joint plan of the next `count` subgoals."""
        return JointPlan(self.subgoals, (), self.baselines, count)

    def after(self, claimed: frozenset[str], steps: Sequence[PlanStep]) -> JointPlan:
        """The plan for the subgoals after the next one, which claimed these instances, with `steps` left."""
        return JointPlan(self.subgoals[1:], tuple(steps), tuple(b | claimed for b in self.baselines[1:]), max(0, self.planned - 1))


def claimed(subgoal: Subgoal, achieved: frozenset[str]) -> frozenset[str]:
    """The instances a subgoal uses up of those it achieved: for a class patient one (a joint plan may cook two
    slices at once, one for this subgoal and one for the next), else all."""
    if instance_class(subgoal.patient) or len(achieved) <= 1:
        return achieved
    return frozenset({min(achieved)})


@dataclass(frozen=True)
class JointDecision:
    """The outcome of trying a joint plan: the attempt to use (None: plan the subgoal alone) and why."""

    scope: PlanScope
    attempt: PlanAttempt | None
    reason: str

    def to_dict(self) -> dict[str, object]:
        attempt = self.attempt
        return {"scope": self.scope.value, "reason": self.reason, "status": attempt.status if attempt else "",
                "time_s": round(attempt.time_s, 4) if attempt else 0.0}


def joint_horizon(subgoals: Sequence[Subgoal], earlier: Sequence[Subgoal], classes: Callable[[str], frozenset[str]],
                  horizon: int = JointConfig.horizon) -> tuple[Subgoal, ...]:
    """The subgoals from the first up to the one that refers back to an earlier subgoal (done before, or before
    it here), which coreference binds only once that one is achieved: the mug just cleaned, the bowl the slices
    went into, the drawer of all the forks. A joint plan of the predicted subgoals would pick any instance."""
    kept = list(subgoals[:1])
    for subgoal in subgoals[1:horizon]:
        if any(_refers_to(subgoal, other, classes) for other in (*earlier, *kept)):
            break
        kept.append(subgoal)
    return tuple(kept)


def _refers_to(subgoal: Subgoal, other: Subgoal, classes: Callable[[str], frozenset[str]]) -> bool:
    patients = classes(subgoal.patient)
    if other.predicate != subgoal.predicate and patients & classes(other.patient):
        return True
    if subgoal.destination is None:
        return False
    return bool(classes(subgoal.destination) & classes(other.patient)) or other.destination == subgoal.destination


def try_joint(source: object, memory: WorldMemory, subgoals: Sequence[Subgoal], config: JointConfig) -> JointDecision:
    """Plan the subgoals together if the source can and the plan comes within the budget; else say why not."""
    if len(subgoals) < 2:
        return JointDecision(PlanScope.PER_SUBGOAL, None, "one subgoal left")
    if not isinstance(source, JointPlanSource):
        return JointDecision(PlanScope.PER_SUBGOAL, None, f"the `{getattr(source, 'name', source)}` plan source plans one subgoal at a time")
    attempt = source.plan_together(memory, subgoals, config.budget_s)
    if attempt.solved:
        return JointDecision(PlanScope.JOINT, attempt, f"{len(subgoals)} subgoals planned together")
    why = f"the joint problem gave {attempt.status}: {attempt.message}".rstrip(": ")
    if not config.fallback:
        return JointDecision(PlanScope.JOINT, attempt, f"{why}; no fallback to per-subgoal planning")
    return JointDecision(PlanScope.PER_SUBGOAL, None, f"{why}; planning the subgoal alone")

