"""Subgoal-prediction scores as DANLI reported them: per-position accuracy of the future subgoals.

The predicted future sequence is aligned with the gold one by position: position i of the gold sequence is
compared with position i of the prediction (a missing prediction is wrong, extra predictions are not counted).
Patient, predicate and destination are scored separately; a destination is right when both are the same place
or both have none. Exact match counts instances whose whole future sequence is right; the completed subgoals
get an exact-match figure of their own.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import asdict, dataclass

from danli_plan.subgoal import Subgoal

Pair = tuple[Sequence[Subgoal], Sequence[Subgoal]]


@dataclass(frozen=True)
class SubgoalScores:
    instances: int
    positions: int
    patient: float
    predicate: float
    destination: float
    exact_future: float
    exact_completed: float

    def to_dict(self) -> dict[str, float | int]:
        return asdict(self)

    def line(self) -> str:
        return (f"patient {100 * self.patient:.1f}, predicate {100 * self.predicate:.1f}, destination "
                f"{100 * self.destination:.1f}, exact future {100 * self.exact_future:.1f}, exact completed "
                f"{100 * self.exact_completed:.1f} ({self.instances} instances, {self.positions} future subgoals)")


def score(gold: Sequence[Pair], predicted: Sequence[Pair]) -> SubgoalScores:
    """Scores of predicted (completed, future) pairs against gold ones, instance by instance."""
    assert len(gold) == len(predicted), "one prediction per gold instance"
    right = {"patient": 0, "predicate": 0, "destination": 0}
    positions = exact_future = exact_completed = 0
    for (gold_done, gold_todo), (done, todo) in zip(gold, predicted, strict=False):
        exact_future += tuple(gold_todo) == tuple(todo)
        exact_completed += tuple(gold_done) == tuple(done)
        for n, target in enumerate(gold_todo):
            positions += 1
            if n < len(todo):
                for part in right:
                    right[part] += getattr(target, part) == getattr(todo[n], part)
    count, share = max(1, len(gold)), {part: right[part] / max(1, positions) for part in right}
    return SubgoalScores(len(gold), positions, share["patient"], share["predicate"], share["destination"],
                         exact_future / count, exact_completed / count)
