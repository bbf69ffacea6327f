"""Subgoal-prediction scores as DANLI reported them: per-position accuracy of the future subgoals.

The predicted future sequence is aligned with the gold one by position: position i of the gold sequence is
compared with position i of the prediction (a missing prediction is wrong, extra predictions are not counted).
Patient, predicate and destination are scored separately; a destination is right when both are the same place
or both have none. Exact match counts instances whose whole future sequence is right; the completed subgoals
get an exact-match figure of their own. `without_incidental` leaves out the subgoals a person does on the way
(a knife put down, an object the commander never names moved aside), to score what the commander asked for.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass
from typing import Any

from danli_plan.domain import DomainSpec
from danli_plan.subgoal import Subgoal
from danli_plan.subgoal_source import Horizon, SubgoalPredictor, predict_all
from danli_plan.verbalise import dialog_of, lexicon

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


def predicted_pairs(source: SubgoalPredictor, instances: Sequence[Mapping[str, Any]], horizon: Horizon) -> list[Pair]:
    """The (completed, future) prediction of `source` for every instance, to the given horizon (batched when the
    source can)."""
    found = predict_all(source, [{**i, "danli_horizon": horizon.value} for i in instances])
    return [(p.completed, p.future) for p in found]


def incidental(subgoal: Subgoal, commander: str, domain: DomainSpec) -> bool:
    """Whether a subgoal is something a person does on the way rather than what the commander asked for: a
    slicing tool picked up or put down (`Knife parentReceptacles CounterTop`), or a placement of an object
    the commander never names (a salt shaker moved off the counter). `commander` is what the commander said."""
    if subgoal.predicate in ("parentReceptacles", "isPickedUp") and subgoal.patient in domain.predicates["isSliced"].tools:
        return True
    if subgoal.predicate != "parentReceptacles":
        return False
    return not any(re.search(rf"\b{re.escape(name)}(e?s)?\b", commander) for name in _names(subgoal.patient, domain))


def _names(patient: str, domain: DomainSpec) -> set[str]:
    """Words that name a patient: its own, its whole's (`tomato` for a tomato slice), those of the semantic
    classes it belongs to (`fruit`) and of the special patients made of it (`toast`, `sandwich`)."""
    lex, ontology = lexicon(domain), domain.ontology
    whole = domain.whole_of(patient)
    classes = {patient, *([whole.whole] if whole else [])}
    groups = {g for g in ontology.semantic_classes if classes & set(ontology.members(g))}
    specials = {n for n, parts in domain.special_patients.items() if any(p.class_name in classes for p in parts)}
    return {lex.words(name) for name in classes | groups | specials}


def commander_text(instance: Mapping[str, Any]) -> str:
    """Everything the commander said in an instance's dialog, lower case."""
    return " ".join(u for s, u in dialog_of(instance) if s == "Commander").lower()


def without_incidental(pairs: Sequence[Pair], instances: Sequence[Mapping[str, Any]], domain: DomainSpec) -> list[Pair]:
    """The (completed, future) pairs with the incidental future subgoals left out (gold or predicted alike)."""
    kept: list[Pair] = []
    for (done, todo), instance in zip(pairs, instances, strict=True):
        said = commander_text(instance)
        kept.append((done, tuple(s for s in todo if not incidental(s, said, domain))))
    return kept
