"""A detector of the user's own, for the `package.module:Class` path of the detector registry."""

from __future__ import annotations

from typing import Any

from danli_plan.detection import Detection
from danli_plan.environment import Observation


class BlindDetector:
    """Sees nothing; built as `Class(seed, noise, domain)`."""

    def __init__(self, seed: int, noise: str, domain: Any) -> None:
        self.seed, self.noise = seed, noise

    def detect(self, observation: Observation) -> list[Detection]:
        return []


class NotADetector:
    def __init__(self, seed: int, noise: str, domain: Any) -> None:
        pass
