"""The noise model of the built-in detector: which masks it misses, how it erodes them, which classes it
confuses, how noisy its depth is and how accurate its state scores are. Seeded, so runs repeat.

Presets: `none` (the simulator's segmentation as it is), `default`, and `danli` (roughly what DANLI's
perception faced: missed and eroded masks, frequent confusions, the per-state accuracies of the domain's
`perception.json`), with no state scores for masks under DANLI's 1,000 pixels of 900x900. Any field can be
set on top of a preset: `danli,confusion=0.2,seed=3`.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields, replace
from pathlib import Path
from typing import Any

from danli_plan.detection import look_alikes
from danli_plan.errors import DanliError, did_you_mean
from danli_plan.files import read_json

DANLI_MIN_AREA = 1000 / (900 * 900)
"""DANLI estimated no states for detections under 1,000 pixels of its 900x900 frames: that share of the frame."""


class NoiseError(DanliError):
    """A detector noise setting that does not parse: an unknown preset or field, or a value out of range."""


@dataclass(frozen=True)
class DetectorNoise:
    """Everything the built-in detector gets wrong, and how often."""

    min_pixels: int = 0
    """Masks of fewer pixels are missed."""
    miss: float = 0.0
    """Probability that any other mask is missed."""
    erode: float = 0.0
    """Probability that a mask loses its border pixels (a mask that would vanish is kept as it is)."""
    confusion: float = 0.0
    """Probability that a detection of a class with look-alikes reports one of them instead."""
    depth: float = 0.0
    """Standard deviation of the depth error, as a share of the depth."""
    state_accuracy: float = 1.0
    """Probability that a state score is on the right side of 0.5."""
    per_state: bool = False
    """Use the domain's per-state accuracies instead of `state_accuracy`."""
    state_min_area: float = 0.0
    """Masks under this share of the frame get no state scores."""
    seed: int = 0
    accuracies: dict[str, float] = field(default_factory=dict, compare=False)
    confusions: tuple[tuple[str, ...], ...] = field(default=(), compare=False)

    def accuracy(self, state: str) -> float:
        return self.accuracies.get(state, self.state_accuracy) if self.per_state else self.state_accuracy

    def look_alikes(self, class_name: str) -> tuple[str, ...]:
        """The classes a detection of `class_name` may be confused with."""
        return tuple(c for group in self.confusions if class_name in group for c in group if c != class_name)


PRESETS: dict[str, DetectorNoise] = {
    "none": DetectorNoise(),
    "default": DetectorNoise(min_pixels=2, erode=0.3, confusion=0.02, depth=0.005, state_accuracy=0.95,
                             state_min_area=DANLI_MIN_AREA),
    "danli": DetectorNoise(min_pixels=4, miss=0.05, erode=0.6, confusion=0.08, depth=0.02, per_state=True,
                           state_accuracy=0.85, state_min_area=DANLI_MIN_AREA),
}
_FIELDS = {f.name: f for f in fields(DetectorNoise) if f.name not in ("accuracies", "confusions")}


def parse_noise(text: str, domain_folder: Path | None = None, seed: int | None = None) -> DetectorNoise:
    """A preset name with optional `field=value` settings after commas (`default,depth=0.02`), with the
    domain's confusions and per-state accuracies; `seed` (per episode) replaces the seed unless given."""
    name, *settings = [part.strip() for part in text.split(",") if part.strip()] or ["default"]
    if name not in PRESETS:
        raise NoiseError(f"detector noise `{text}`: unknown preset `{name}`; known: {', '.join(PRESETS)}{did_you_mean(name, PRESETS)}")
    values: dict[str, Any] = {}
    for setting in settings:
        key, _, raw = setting.partition("=")
        if key not in _FIELDS or not raw:
            raise NoiseError(f"detector noise `{text}`: expected field=value with a field among {', '.join(_FIELDS)}, "
                             f"found `{setting}`{did_you_mean(key, _FIELDS)}")
        values[key] = _value(key, raw, text)
    if seed is not None and "seed" not in values:
        values["seed"] = seed
    noise = replace(PRESETS[name], **values)
    if domain_folder is not None:
        noise = with_domain(noise, domain_folder)
    return noise


def _value(key: str, raw: str, text: str) -> Any:
    kind = _FIELDS[key].type
    try:
        if kind == "bool":
            if raw.lower() not in ("true", "false", "1", "0", "yes", "no"):
                raise ValueError(raw)
            return raw.lower() in ("true", "1", "yes")
        if kind == "int":
            return int(raw)
        value = float(raw)
    except ValueError:
        raise NoiseError(f"detector noise `{text}`: {key}: expected a {kind}, found `{raw}`") from None
    if not 0.0 <= value <= 1.0:
        raise NoiseError(f"detector noise `{text}`: {key}: expected a value in [0, 1], found {value:g}")
    return value


def with_domain(noise: DetectorNoise, folder: Path) -> DetectorNoise:
    """The noise with the look-alike groups and per-state accuracies of a domain's `perception.json`
    (a domain without that file has neither)."""
    path = folder / "perception.json"
    if not path.is_file():
        return noise
    data = read_json(path, NoiseError, "perception settings")
    accuracies = data.get("state_accuracy", {})
    if not isinstance(accuracies, dict) or not all(isinstance(v, (int, float)) and 0 <= v <= 1 for v in accuracies.values()):
        raise NoiseError(f"{path}: state_accuracy: expected state -> accuracy in [0, 1]")
    return replace(noise, confusions=look_alikes(folder), accuracies={k: float(v) for k, v in accuracies.items()})
