"""State fusion: the detector's per-frame state scores accumulated per instance (log-odds with slow forgetting,
so that one wrong frame does not flip a belief), overridden by the known effects of the agent's own actions,
which are certain. Where the domain says the agent's action may have changed a state (the slice it put in the
hot pan, the mug in the sink under the faucet it switched on) that state's evidence is unsettled, so that the
change is believed from the next frame that shows it; the rest is not (a plate stays clean when a slice is
put on it). Every
fused value carries a confidence; a frame's score counts as its estimator's stated accuracy (`calibrated`), or
for at most FRAME_CONFIDENCE, so that a belief the agent takes as known (danli_plan.agent.memory.BELIEVED) rests
on one frame of an estimator right 90% of the time or more, else on frames that agree."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field

DECAY = 0.85
"""Weight of the evidence so far when a new frame's score arrives. States the agent's actions may change are
unsettled (`unsettle`), so what decays is only a hedge against changes nobody foresaw: a steady belief of an
estimator right 80% of the time keeps above the goal level (danli_plan.agent.memory.ASSURED) through one wrong
frame, and five frames that disagree turn it."""
UNSETTLE = 0.1
"""What is left of the evidence when the agent's own action may have changed the instance (a microwave it
switched on cooks what is in it while the door is shut): the next frame that shows it decides."""
FRAME_CONFIDENCE = 0.8
"""How sure one frame's score is taken to be from a detector that does not state its estimator's accuracy
(danli_plan.detection.StateAccuracy): a state estimator's score is no calibrated probability (DANLI's is right
about 80% of the time on its weakest states, dirtiness and fill level, whatever score it gives)."""
CLAMP = 0.02
"""Scores are clamped to [CLAMP, 1 - CLAMP]: no single frame is certain."""


def calibrated(p: float, accuracy: float | None) -> float:
    """A frame's score as the probability the agent takes it for: the estimator's accuracy on the score's side
    of 0.5 when the detector states it, else the score clamped to [1 - FRAME_CONFIDENCE, FRAME_CONFIDENCE]."""
    if accuracy is None:
        return min(max(p, 1.0 - FRAME_CONFIDENCE), FRAME_CONFIDENCE)
    return accuracy if p >= 0.5 else 1.0 - accuracy


def _log_odds(p: float) -> float:
    p = min(max(p, CLAMP), 1.0 - CLAMP)
    return math.log(p / (1.0 - p))


@dataclass
class StateBelief:
    """What the frames said about one instance's states, as log-odds per state."""

    evidence: dict[str, float] = field(default_factory=dict)

    def add(self, scores: Mapping[str, float]) -> None:
        """One frame's scores (probability that each state holds)."""
        for state, p in scores.items():
            self.evidence[state] = DECAY * self.evidence.get(state, 0.0) + _log_odds(p)

    def unsettle(self, state: str) -> None:
        """The world may have changed this state: keep only a trace of what the frames said of it so far."""
        if state in self.evidence:
            self.evidence[state] *= UNSETTLE

    def holds(self, state: str, certain: Mapping[str, bool] | None = None) -> bool | None:
        """The fused value of one state (None when nothing says it), as `fused` gives it."""
        if certain and state in certain:
            return certain[state]
        value = self.evidence.get(state)
        return None if value is None else 1.0 / (1.0 + math.exp(-value)) >= 0.5

    def fused(self, certain: Mapping[str, bool] | None = None) -> tuple[dict[str, bool], dict[str, float]]:
        """States and the confidence in each (the probability of the value given): certain ones at 1.0."""
        states: dict[str, bool] = {}
        confidence: dict[str, float] = {}
        for state, value in self.evidence.items():
            p = 1.0 / (1.0 + math.exp(-value))
            states[state] = p >= 0.5
            confidence[state] = round(max(p, 1.0 - p), 4)
        for state, fact in (certain or {}).items():
            states[state] = fact
            confidence[state] = 1.0
        return states, confidence
