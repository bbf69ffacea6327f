"""TEACh's episode metrics: success, goal-condition success and their path-length-weighted forms.

The formulas follow TEACh's `evaluate_traj` and its aggregation: T = init_total - init_satisfied,
GC = 1 - (final_total - final_satisfied) / T (1 when T = 0), weight = min(1, L / max(n, L)) with L the length of
the reference action sequence and n the agent's action count.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass


@dataclass(frozen=True)
class EpisodeScore:
    """One episode's goal-condition counts and path lengths, and the metrics they give."""

    success: bool
    init_total: int
    init_satisfied: int
    final_total: int
    final_satisfied: int
    reference_length: int
    agent_length: int

    @property
    def total_conditions(self) -> int:
        return self.init_total - min(self.init_total, self.init_satisfied)

    @property
    def unsatisfied_conditions(self) -> int:
        return self.final_total - min(self.final_total, self.final_satisfied)

    @property
    def completed_conditions(self) -> int:
        return self.total_conditions - self.unsatisfied_conditions

    @property
    def goal_condition_success(self) -> float:
        if self.total_conditions == 0:
            return 1.0
        return 1.0 - self.unsatisfied_conditions / self.total_conditions

    @property
    def path_length_weight(self) -> float:
        reference = self.reference_length
        return min(1.0, reference / max(self.agent_length, reference)) if reference else 0.0


@dataclass(frozen=True)
class Aggregate:
    """SR, GC, PLW-SR and PLW-GC over a set of episodes, as fractions in [0, 1]."""

    episodes: int
    success_rate: float
    goal_condition_rate: float
    plw_success_rate: float
    plw_goal_condition_rate: float


def aggregate(scores: Iterable[EpisodeScore]) -> Aggregate:
    """TEACh's aggregation: GC pools conditions over episodes; PLW metrics weight each episode by L."""
    scores = list(scores)
    if not scores:
        return Aggregate(0, 0.0, 0.0, 0.0, 0.0)
    total = sum(s.total_conditions for s in scores)
    lengths = sum(s.reference_length for s in scores)
    return Aggregate(
        episodes=len(scores),
        success_rate=sum(s.success for s in scores) / len(scores),
        goal_condition_rate=sum(s.completed_conditions for s in scores) / total if total else 1.0,
        plw_success_rate=sum(s.success * s.path_length_weight * s.reference_length for s in scores) / lengths if lengths else 0.0,
        plw_goal_condition_rate=(sum(s.goal_condition_success * s.path_length_weight * s.reference_length for s in scores) / lengths
                                 if lengths else 0.0),
    )
