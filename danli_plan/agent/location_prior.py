"""Where each object class usually is, learned from training episodes: P(receptacle class | object class),
estimated by counting, in the start state of every episode of a training folder, the class of each pickupable
instance's receptacle (its first parent), with add-`smoothing` counts over the receptacle classes the ontology
allows for the class (so a place the training scenes never used keeps a small chance).

The search (`search.py`) opens closed containers in the order of this chance per action spent. The prior is
fitted on training scenes (`danli sim generate --split seen`, other floor plans than the unseen evaluation
set) and saved as a data file (`danli prior fit`); the agent never reads the scene generator's own table
(`placement.homes`). The domain's default prior is `location_prior.json` in its folder.
"""

from __future__ import annotations

import json
from collections import Counter, defaultdict
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from danli_plan.episode import load_episode
from danli_plan.errors import DanliError
from danli_plan.files import atomic_write, json_files, read_json_object
from danli_plan.ontology import Ontology
from danli_plan.progress_bar import ProgressBar
from danli_plan.world import WorldState

FORMAT = "danli-location-prior"
VERSION = 1
SMOOTHING = 0.5
"""Counts added to every receptacle class the ontology allows for an object class."""
DEFAULT_FILE = "location_prior.json"
"""The domain's default prior, in the domain's folder."""


class LocationPriorError(DanliError):
    """A prior file that cannot be read, or training data without any placed object."""


@dataclass(frozen=True)
class LocationPrior:
    """Counts of (object class, receptacle class) in training start states, and what they were counted on."""

    counts: Mapping[str, Mapping[str, int]]
    trained_on: str = ""
    smoothing: float = SMOOTHING
    episodes: int = 0
    allowed: Mapping[str, tuple[str, ...]] = field(default_factory=dict)
    """Object class -> the receptacle classes the ontology allows (the smoothing's support)."""

    def distribution(self, classes: Iterable[str]) -> dict[str, float]:
        """P(receptacle class | the object is of one of `classes`), the classes' counts pooled; {} for classes
        the prior knows nothing of."""
        pooled: Counter[str] = Counter()
        support: set[str] = set()
        for cls in classes:
            pooled.update(self.counts.get(cls, {}))
            support.update(self.allowed.get(cls, ()))
        support.update(pooled)
        total = sum(pooled.values()) + self.smoothing * len(support)
        if total <= 0:
            return {}
        return {r: (pooled.get(r, 0) + self.smoothing) / total for r in sorted(support)}

    def to_dict(self) -> dict[str, Any]:
        return {"format": FORMAT, "version": VERSION, "trained_on": self.trained_on, "episodes": self.episodes,
                "smoothing": self.smoothing, "counts": {c: dict(sorted(r.items())) for c, r in sorted(self.counts.items())},
                "allowed": {c: list(r) for c, r in sorted(self.allowed.items())}}


def fit_prior(worlds: Iterable[WorldState], ontology: Ontology, trained_on: str = "",
              smoothing: float = SMOOTHING) -> LocationPrior:
    """Count the receptacle class of every pickupable instance with a parent, over the worlds."""
    counts: defaultdict[str, Counter[str]] = defaultdict(Counter)
    episodes = 0
    for world in worlds:
        episodes += 1
        by_id = {i.id: i for i in world.instances}
        for instance in world.instances:
            if not instance.parents or not ontology.affords(instance.class_name, "pickupable"):
                continue
            parent = by_id.get(instance.parents[0])
            if parent is not None:
                counts[instance.class_name][parent.class_name] += 1
    if not counts:
        raise LocationPriorError(f"{trained_on or 'the training data'}: no pickupable instance with a receptacle in "
                                 f"{episodes} world(s); expected episode start states with parents")
    allowed = {c: tuple(sorted(ontology.classes[c].receptacles)) for c in counts if c in ontology.classes}
    return LocationPrior({c: dict(r) for c, r in counts.items()}, trained_on, smoothing, episodes, allowed)


def episode_files(paths: Iterable[Path]) -> list[Path]:
    """The episode files named, folders read for their `*.json` files (sorted)."""
    files = json_files(paths, LocationPriorError, "generated episodes or a folder of them")
    if not files:
        raise LocationPriorError(f"no episode files in {', '.join(map(str, paths))}; expected generated episodes "
                                 f"(`danli sim generate --split seen`)")
    return files


def fit_prior_from_episodes(paths: Iterable[Path], ontology: Ontology, progress: bool = False) -> LocationPrior:
    """The prior counted on the start states (`world`) of the episode files (folders of them); `trained_on`
    says how many, of which split, from where."""
    files = episode_files(paths)
    bar = ProgressBar(len(files), enabled=progress, unit="episodes", failure="")
    splits: set[str] = set()
    seeds: set[int] = set()

    def worlds() -> Iterable[WorldState]:
        for path in files:
            episode = load_episode(path)
            splits.add(episode.split)
            seeds.add(episode.seed)
            yield episode.world
            bar.step()
    folders = ", ".join(sorted({str(f.parent) for f in files}))
    try:
        prior = fit_prior(worlds(), ontology, folders)
    finally:
        bar.close()
    return replace(prior, trained_on=f"{len(files)} episode(s) of split {', '.join(sorted(splits))}, "
                                     f"seed {', '.join(map(str, sorted(seeds)))}, in {folders}")


def save_prior(prior: LocationPrior, path: Path) -> None:
    atomic_write(path, json.dumps(prior.to_dict(), indent=1) + "\n")


def load_prior(path: Path) -> LocationPrior:
    """Read a prior file written by `save_prior`; a wrong format or field is an error naming the file."""
    data = read_json_object(path, LocationPriorError, "location prior", "write one with `danli prior fit`")
    if data.get("format") != FORMAT:
        raise LocationPriorError(f"{path}: format is {data.get('format')!r}; expected {FORMAT!r} (a file of `danli prior fit`)")
    counts, allowed = data.get("counts"), data.get("allowed", {})
    if not isinstance(counts, dict) or not all(isinstance(r, dict) and all(isinstance(n, int) for n in r.values())
                                               for r in counts.values()):
        raise LocationPriorError(f"{path}: `counts` must map object classes to {{receptacle class: count}}")
    if not isinstance(allowed, dict) or not all(isinstance(r, list) for r in allowed.values()):
        raise LocationPriorError(f"{path}: `allowed` must map object classes to lists of receptacle classes")
    smoothing = data.get("smoothing", SMOOTHING)
    if not isinstance(smoothing, (int, float)) or smoothing < 0:
        raise LocationPriorError(f"{path}: `smoothing` must be a number >= 0, found {smoothing!r}")
    return LocationPrior(counts, str(data.get("trained_on", "")), float(smoothing), int(data.get("episodes", 0)),
                         {c: tuple(r) for c, r in allowed.items()})


def default_prior_path(domain_folder: Path) -> Path:
    return domain_folder / DEFAULT_FILE
