"""State fusion: the detector's per-frame state scores accumulated per instance (log-odds with forgetting,
so that a state the world changed is believed from the frame that shows it), overridden by the known effects
of the agent's own actions, which are certain. Every fused value carries a confidence."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field

DECAY = 0.4
"""Weight of the evidence so far when a new frame's score arrives: below a half, so that one frame that
contradicts steady evidence of the same strength wins (the world changes at once: a microwave cooks what is
in it while the door is shut, and the agent may see it for one frame), with less confidence than before."""
CLAMP = 0.02
"""Scores are clamped to [CLAMP, 1 - CLAMP]: no single frame is certain."""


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
