"""The detector boundary: one frame in, per-frame `Detection`s out (class, pixel mask, score, state scores).

What crosses it is what a real panoptic model gives: no persistent instance ids. Identity, positions,
relations and states over time are the grounding's work (`grounding/`). The checks here turn a malformed
frame or detection into a `DetectionError` that says what was wrong, so that a plugged-in detector fails
clearly instead of deep inside the grounding.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Protocol, runtime_checkable

import numpy as np

from danli_plan.environment import Observation
from danli_plan.errors import DanliError, did_you_mean
from danli_plan.files import read_json
from danli_plan.ontology import Ontology
from danli_plan.registry import Entry, Registry

if TYPE_CHECKING:
    from danli_plan.domain import DomainSpec


class DetectionError(DanliError):
    """A frame or a detection the grounding cannot use: wrong shapes, NaN or negative depth, unknown classes."""


@dataclass(frozen=True, eq=False)
class Detection:
    """One object seen in one frame: its class, the pixels it covers (a boolean mask the frame's size), the
    detector's confidence, and optional scores (probability that it holds) per physical state."""

    class_name: str
    mask: np.ndarray
    score: float = 1.0
    states: Mapping[str, float] = field(default_factory=dict)

    @property
    def area(self) -> int:
        return int(np.count_nonzero(self.mask))  # ten times cheaper than a sum of booleans


@runtime_checkable
class Detector(Protocol):
    """Finds the objects in one observation (its depth, camera pose and whatever image the environment gives)."""

    def detect(self, observation: Observation) -> list[Detection]: ...


@runtime_checkable
class DepthSource(Protocol):
    """Gives the depth the grounding should use for an observation (a noisy sensor, a depth estimator);
    without one the grounding uses `observation.depth`."""

    def depth(self, observation: Observation) -> np.ndarray | None: ...


@runtime_checkable
class StateAccuracy(Protocol):
    """A detector whose state estimator's accuracy per state is known (validated on held-out frames): the
    probability that a state score is on the right side of 0.5. The grounding then takes each score as that
    probability, one frame counting as much as its estimator deserves; without it a frame counts for at most
    `grounding.states.FRAME_CONFIDENCE`."""

    def state_accuracy(self, state: str) -> float: ...


@runtime_checkable
class LabelledDetector(Protocol):
    """A detector that knows the true instance id behind each detection of its last frame (a simulator's):
    for evaluating the grounding only, never passed to the agent."""

    truth: list[str]

    def detect(self, observation: Observation) -> list[Detection]: ...


def check_frame(depth: object) -> np.ndarray:
    """A depth frame as float32 metres; a DetectionError when it is missing or unusable."""
    if depth is None:
        raise DetectionError("observation.depth: expected a depth frame (h, w) in metres, found none; "
                             "hint: the environment must render frames (the simulator's frame_size)")
    if not isinstance(depth, np.ndarray) or depth.ndim != 2 or min(depth.shape) < 1:
        shape = getattr(depth, "shape", type(depth).__name__)
        raise DetectionError(f"observation.depth: expected a 2-D array (h, w), found shape {shape}")
    depth = depth.astype(np.float32, copy=False)
    bad = ~np.isfinite(depth)
    if bad.any():
        row, column = np.argwhere(bad)[0]
        raise DetectionError(f"observation.depth: {int(bad.sum())} pixels are NaN or infinite (first at row {row}, "
                             f"column {column}); hint: mark missing depth with 0, not NaN")
    if (depth < 0).any():
        row, column = np.argwhere(depth < 0)[0]
        raise DetectionError(f"observation.depth: negative depth {float(depth[row, column]):g} m at row {row}, column {column}; "
                             "expected distances in metres, 0 for no reading")
    return depth


def check_detections(detections: Sequence[Detection], shape: tuple[int, int], ontology: Ontology) -> None:
    """A DetectionError naming the first detection whose class, mask, score or state scores are unusable (each
    test once; a message is built only for the detection that fails)."""
    classes, states = ontology.classes, ontology.states
    for n, detection in enumerate(detections):
        name, mask = detection.class_name, detection.mask
        if name not in classes:
            raise DetectionError(f"{_where(n, detection)}: unknown class `{name}`{did_you_mean(name, classes)}")
        if not isinstance(mask, np.ndarray) or mask.shape != shape or mask.dtype != bool:
            found = f"{mask.dtype} {mask.shape}" if isinstance(mask, np.ndarray) else type(mask).__name__
            raise DetectionError(f"{_where(n, detection)}: mask: expected a boolean array of the frame's shape {shape}, found {found}")
        if not 0.0 <= detection.score <= 1.0:
            raise DetectionError(f"{_where(n, detection)}: score: expected a probability in [0, 1], found {detection.score!r}")
        for state, value in detection.states.items():
            if state not in states:
                raise DetectionError(f"{_where(n, detection)}: states: unknown state `{state}`{did_you_mean(state, states)}")
            if not 0.0 <= value <= 1.0:
                raise DetectionError(f"{_where(n, detection)}: states.{state}: expected a probability in [0, 1], found {value!r}")


def _where(n: int, detection: Detection) -> str:
    """How an error names a detection: its place in the frame's list and its class."""
    return f"detection {n} ({detection.class_name})"


def look_alikes(folder: Path) -> tuple[tuple[str, ...], ...]:
    """The groups of classes that look alike, from a domain's `perception.json` (`confusions`; none
    without the file): what a detector may confuse, and what the grounding may take for one another."""
    path = Path(folder) / "perception.json"
    if not path.is_file():
        return ()
    data = read_json(path, DetectionError, "perception settings")
    groups = data.get("confusions", []) if isinstance(data, dict) else None
    if not isinstance(groups, list) or not all(isinstance(g, list) and all(isinstance(c, str) for c in g) for g in groups):
        raise DetectionError(f"{path}: confusions: expected a list of lists of class names")
    return tuple(tuple(g) for g in groups)


def look_alike_classes(groups: tuple[tuple[str, ...], ...]) -> dict[str, frozenset[str]]:
    """Class -> the classes that look like it, from the domain's look-alike groups (`look_alikes`)."""
    result: dict[str, set[str]] = {}
    for group in groups:
        for cls in group:
            result.setdefault(cls, set()).update(c for c in group if c != cls)
    return {cls: frozenset(others) for cls, others in result.items()}


def largest_extents(folder: Path) -> dict[str, float]:
    """Class -> the largest floor extent (metres) one instance has, from a domain's `perception.json`
    (`largest_extent`; none without the file): a grounding grows no box of the class past it."""
    path = Path(folder) / "perception.json"
    if not path.is_file():
        return {}
    data = read_json(path, DetectionError, "perception settings")
    extents = data.get("largest_extent", {}) if isinstance(data, dict) else None
    if not isinstance(extents, dict) or not all(isinstance(v, (int, float)) and not isinstance(v, bool) and v > 0 for v in extents.values()):
        raise DetectionError(f"{path}: largest_extent: expected an object of class names to positive metres")
    return {str(k): float(v) for k, v in extents.items()}


def _simulator_detector(seed: int, noise: str, domain: DomainSpec) -> Detector:
    from danli_plan.sim.detector import SimDetector
    from danli_plan.sim.detector_noise import parse_noise

    return SimDetector(parse_noise(noise, domain.folder, seed=seed))


def _builtin_detectors() -> Iterable[Entry[Detector]]:
    return [Entry("simulator", "the built-in simulator's segmentation without its ids, with a seeded noise model (--detector-noise)",
                  _simulator_detector)]


DETECTORS: Registry[Detector] = Registry("detector", "danli.detectors", Detector,
                                         "`detect(observation)` returning Detections (the danli Detector protocol)",
                                         _builtin_detectors, DetectionError)
"""Detectors by name; each factory takes the episode's seed, the noise setting and the domain (a
`package.module:Class` is called as `Class(seed, noise, domain)`)."""
