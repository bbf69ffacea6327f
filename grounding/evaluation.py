"""How good the grounding is, against the truth of a simulator: instance-table precision and recall (a
grounded instance counts when a true one of its class is within 0.5 m of its centroid), identity switches
(a true instance matched to another grounded id than the last time), relation accuracy, state accuracy and
the time per frame. The link from grounded ids to true ids comes from a LabelledDetector, frame by frame."""

from __future__ import annotations

import math
from collections import Counter
from dataclasses import asdict, dataclass, field

from danli_plan.world import Instance, WorldState

MATCH_DISTANCE = 0.5
SEEN_AREA = 1000 / (900 * 900)
"""A true instance counts for recall once a detection covered this share of a frame (DANLI's 1,000 of
900x900 pixels): smaller glimpses are not expected to be grounded."""
NOT_COMPARED = frozenset({"isPickedUp"})


@dataclass(frozen=True)
class PerceptionFigures:
    """One episode's figures (or their means over episodes, see `mean_figures`)."""

    precision: float
    recall: float
    identity_switches: int
    relation_accuracy: float
    state_accuracy: float
    ms_per_frame: float
    frames: int
    instances: int
    true_seen: int
    frames_seen: int = 0
    """Frames observed; `frames` of them were grounded (grounding.keyframes skips some of a walk's)."""

    def to_dict(self) -> dict[str, float | int]:
        return {k: round(v, 4) if isinstance(v, float) else v for k, v in asdict(self).items()}


@dataclass
class PerceptionTracker:
    """Collects, frame by frame, which true instance each grounded id was matched to."""

    votes: dict[str, Counter[str]] = field(default_factory=dict)
    last: dict[str, str] = field(default_factory=dict)
    seen: set[str] = field(default_factory=set)
    switches: int = 0

    def frame(self, truth: list[str], assigned: tuple[str | None, ...], areas: list[float]) -> None:
        """One frame: per detection its true id, the grounded id it became, and its share of the frame."""
        for true_id, grounded, area in zip(truth, assigned, areas, strict=True):
            if area >= SEEN_AREA:
                self.seen.add(true_id)
            if grounded is None:
                continue
            self.votes.setdefault(grounded, Counter())[true_id] += 1
            if self.last.get(true_id, grounded) != grounded:
                self.switches += 1
            self.last[true_id] = grounded

    def true_id(self, grounded: str) -> str | None:
        """The true instance a grounded id was matched to most often."""
        votes = self.votes.get(grounded)
        return votes.most_common(1)[0][0] if votes else None

    def figures(self, grounded: list[Instance], truth: WorldState, held: set[str], ms_per_frame: float, frames: int) -> PerceptionFigures:
        """The figures at the end of an episode; `held` are the ids (grounded or true) in the agent's hand."""
        placed = [i for i in grounded if i.centroid is not None and i.id not in held]
        real = [t for t in truth.instances if t.centroid is not None and t.id not in held]
        by_class: dict[str, list[Instance]] = {}
        for t in real:
            by_class.setdefault(t.class_name, []).append(t)
        hits = sum(1 for i in placed if _near(i, by_class.get(i.class_name, [])))
        grounded_by_class: dict[str, list[Instance]] = {}
        for i in placed:
            grounded_by_class.setdefault(i.class_name, []).append(i)
        wanted = [t for t in real if t.id in self.seen]
        found = sum(1 for t in wanted if _near(t, grounded_by_class.get(t.class_name, [])))
        relations = states = relations_right = states_right = 0
        for instance in grounded:
            true_id = self.true_id(instance.id)
            other = truth.by_id.get(true_id or "")
            if other is None or instance.id in held:
                continue
            relations += 1
            mapped = {self.true_id(p) for p in instance.parents}
            relations_right += mapped == set(other.parents)
            for state, value in other.states.items():
                if state not in NOT_COMPARED:
                    states += 1
                    states_right += instance.state(state) == value
        return PerceptionFigures(hits / len(placed) if placed else 1.0, found / len(wanted) if wanted else 1.0, self.switches,
                                 relations_right / relations if relations else 1.0, states_right / states if states else 1.0,
                                 ms_per_frame, frames, len(grounded), len(wanted))


def _near(instance: Instance, candidates: list[Instance]) -> bool:
    return any(math.dist(instance.centroid, c.centroid) <= MATCH_DISTANCE for c in candidates)  # type: ignore[arg-type]

