"""The built-in detector: the simulator's segmentation turned into per-frame detections (class, mask,
score, state scores), with the instance ids thrown away and the seeded noise of
danli_plan.sim.detector_noise. It also serves the frame's depth, with the noise's depth error.

For evaluating the grounding (never for the agent) it keeps the true id behind each detection of the last
frame in `truth`.
"""

from __future__ import annotations

import numpy as np

from danli_plan.detection import Detection
from danli_plan.environment import Observation
from danli_plan.sim.detector_noise import DetectorNoise
from danli_plan.subgoal import instance_class

NOT_STATES = frozenset({"isPickedUp"})
"""States the frames cannot show (the agent knows what it holds)."""


class SimDetector:
    """Implements danli_plan.detection.Detector (and DepthSource) on the simulator's frames."""

    def __init__(self, noise: DetectorNoise | None = None) -> None:
        self.noise = noise or DetectorNoise()
        self.rng = np.random.default_rng(self.noise.seed)
        self.truth: list[str] = []
        self._alike: dict[str, tuple[str, ...]] = {}
        """Class -> the classes it may be confused with (the noise's look_alikes, asked once per class)."""

    def depth(self, observation: Observation) -> np.ndarray | None:
        """The observation's depth with the noise's relative error (readings stay positive)."""
        depth = observation.depth
        if depth is None or not self.noise.depth:
            return depth
        noisy = self.rng.standard_normal(depth.shape)  # the numbers rng.normal(0, sd) scales, in place
        noisy *= self.noise.depth
        noisy += 1.0
        noisy *= depth
        np.maximum(noisy, 1e-3, out=noisy)
        np.copyto(noisy, 0.0, where=~(depth > 0))
        return noisy.astype(np.float32)

    def detect(self, observation: Observation) -> list[Detection]:
        self.truth = []
        segmentation = observation.segmentation
        if segmentation is None:
            return []
        noise, rng = self.noise, self.rng
        area = segmentation.size
        known = {i.id: i for i in observation.visible}
        every = np.bincount(np.maximum(segmentation.reshape(-1), -1) + 1)[1:]  # pixels per label (-1: no object)
        labels = np.flatnonzero(every)
        counts = every[labels]
        detections = []
        interior: np.ndarray | None = None
        for label, count in zip(labels.tolist(), counts.tolist(), strict=True):
            if label >= len(observation.segment_ids):
                continue
            ident = observation.segment_ids[label]
            instance = known.get(ident)
            class_name = instance.class_name if instance is not None else instance_class(ident)
            if class_name is None or count < noise.min_pixels or rng.random() < noise.miss:
                continue
            mask = segmentation == label
            if noise.erode and rng.random() < noise.erode:
                interior = _interior(segmentation) if interior is None else interior
                eroded = mask & interior
                if np.count_nonzero(eroded) >= max(1, noise.min_pixels):
                    mask = eroded
            alike = self._alike.get(class_name)
            if alike is None:
                alike = self._alike[class_name] = noise.look_alikes(class_name)
            if alike and rng.random() < noise.confusion:
                class_name = alike[int(rng.integers(len(alike)))]
            states = {}
            if instance is not None and count >= noise.state_min_area * area:
                states = {s: self._score(s, v) for s, v in instance.states.items() if s not in NOT_STATES}
            score = 1.0 if not (noise.confusion or noise.miss) else self._uniform(0.5, 1.0)
            detections.append(Detection(class_name, mask, score, states))
            self.truth.append(ident)
        return detections

    def state_accuracy(self, state: str) -> float:
        """The noise's accuracy for the state (danli_plan.detection.StateAccuracy): what a validation of the
        estimator would find."""
        return self.noise.accuracy(state)

    def _score(self, state: str, value: bool) -> float:
        """A probability that the state holds, on the right side of 0.5 with the state's accuracy."""
        accuracy = self.noise.accuracy(state)
        if accuracy >= 1.0:
            return 1.0 if value else 0.0
        confidence = self._uniform(0.6, 0.99)
        right = self.rng.random() < accuracy
        return confidence if value == right else 1.0 - confidence

    def _uniform(self, low: float, high: float) -> float:
        """The number `rng.uniform(low, high)` draws (the same arithmetic on the same draw), at a third of
        its cost."""
        return low + (high - low) * self.rng.random()


def _interior(segmentation: np.ndarray) -> np.ndarray:
    """The pixels whose four neighbours show the same label (the frame's edge counts as another): a mask
    and these is the mask without its border pixels, for every label at once."""
    across = segmentation[:, 1:] == segmentation[:, :-1]  # each pixel and the one to its right
    down = segmentation[1:] == segmentation[:-1]  # each pixel and the one below it
    inner = np.zeros(segmentation.shape, dtype=bool)
    inner[1:-1, 1:-1] = across[1:-1, :-1] & across[1:-1, 1:] & down[:-1, 1:-1] & down[1:, 1:-1]
    return inner
