"""A real TEACh instance as a runnable episode, in EDH mode (from the instance's start, with its dialog and
action history) or TfD mode (from the game's start, with the whole dialog and no history; danli_plan.teach.tfd),
scored with the goal conditions TEACh counts from the instance's state changes.

`danli teach episode EDH... --out DIR` writes `<instance>.episode.json` (format `danli-teach-episode`): the
scene as built (floor plan and world state, which a user may edit), the objectId of every instance, the
summary of what was inferred, and the EDH instance itself, from which the goal, the reference path and the
gold subgoals are read again when the file is loaded. `danli run` and `danli eval` read these files, and
EDH files directly.
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from danli_plan.domain import DomainSpec
from danli_plan.episode_mode import Mode, mode_of
from danli_plan.errors import DanliError, TeachError
from danli_plan.files import atomic_write, read_json
from danli_plan.floor_plan import FloorPlan
from danli_plan.metrics import EpisodeScore
from danli_plan.sim.scene import Scene
from danli_plan.subgoal import Subgoal
from danli_plan.teach.annotate import triple
from danli_plan.teach.edh import REQUIRED_KEYS, edh_from_dict
from danli_plan.teach.edh_scene import EdhScene, build_scene
from danli_plan.teach.goals import component_counts, teach_records
from danli_plan.teach.pipeline import ReadInstance, file_stem, read_edh, score_run
from danli_plan.teach.tfd import tfd_view
from danli_plan.world import WorldState
from danli_plan.world_io import world_from_dict, world_to_dict

FORMAT = "danli-teach-episode"
VERSION = 1


@dataclass(frozen=True)
class TeachEpisode:
    """A real instance ready to run: its scene, the EDH-layout data the subgoal sources read (with the gold
    `danli_subgoals`), and what scoring needs (`built.read`: goal components, objectIds, instances picked up)."""

    mode: Mode
    built: EdhScene
    data: Mapping[str, Any]
    original: Mapping[str, Any]
    """The EDH instance as the file gives it."""

    @property
    def read(self) -> ReadInstance:
        return self.built.read

    @property
    def instance_id(self) -> str:
        return self.read.edh.instance_id

    @property
    def scene(self) -> Scene:
        return self.built.scene

    @property
    def dialog(self) -> tuple[tuple[str, str], ...]:
        return self.read.edh.dialog

    @property
    def completed_subgoals(self) -> tuple[Subgoal, ...]:
        return self.read.annotation.completed

    @property
    def future_subgoals(self) -> tuple[Subgoal, ...]:
        return self.read.future_subgoals

    @property
    def reference_length(self) -> int:
        return len(self.read.edh.future)

    @property
    def touched(self) -> tuple[str, ...]:
        """Instances the driver's history acts on, the latest last (they seed the agent's coreference)."""
        by_oid = self.read.scene.by_object_id
        latest = dict.fromkeys(by_oid[a.oid] for a in reversed(self.read.edh.history) if a.oid in by_oid)
        return tuple(latest)[::-1]

    def score(self, final: WorldState, picked_up: Iterable[str], agent_length: int, domain: DomainSpec) -> tuple[EpisodeScore, list[str]]:
        """TEACh's metrics of a run that ended in `final`, and the goal components it left unmet."""
        picked = frozenset(picked_up)
        score = score_run(self.read, final, picked, agent_length, domain)
        records = teach_records(final, self.read.scene.object_ids, self.read.scene.picked_up | picked, domain.ontology)
        unmet = [f"{c.count} {c.object_type} {c.prop}={c.conditions[c.prop]}: {n.satisfied} of {n.total} conditions"
                 for c, n in component_counts(self.read.components, records) if not n.success]
        return score, unmet


def teach_episode(path: Path, domain: DomainSpec, mode: Mode = Mode.EDH) -> TeachEpisode:
    """An EDH file or a `danli-teach-episode` file as a runnable episode (bad input: a TeachError naming
    the file and the field)."""
    data = read_json(path, TeachError, "EDH instance")
    if isinstance(data, dict) and data.get("format") == FORMAT:
        return _load(data, str(path), domain, mode)
    return from_edh(data, str(path), domain, mode)


def is_teach_file(data: Any) -> bool:
    """Whether parsed JSON is an EDH instance or a `danli-teach-episode` (not a danli episode)."""
    return isinstance(data, dict) and (data.get("format") == FORMAT or ("format" not in data and any(k in data for k in REQUIRED_KEYS)))


def from_edh(data: Any, source: str, domain: DomainSpec, mode: Mode = Mode.EDH) -> TeachEpisode:
    """Build the scene of an EDH instance (parsed JSON) for a mode."""
    if not isinstance(data, dict):
        edh_from_dict(data, domain.ontology, source)  # the one-line error for what is not an EDH instance
    view = tfd_view(data, source) if mode is Mode.TFD else dict(data)
    read = read_edh(edh_from_dict(view, domain.ontology, source), domain)
    built = build_scene(read, domain)
    return TeachEpisode(mode, built, _with_gold(view, built.read), data)


def _with_gold(view: Mapping[str, Any], read: ReadInstance) -> dict[str, Any]:
    """The data subgoal sources read; the oracle's `danli_subgoals` are the annotation's (or the file's own)."""
    return {**view, "danli_subgoals": {"completed": [triple(s) for s in read.annotation.completed],
                                       "future": [triple(s) for s in read.future_subgoals]}}


def episode_to_dict(episode: TeachEpisode) -> dict[str, Any]:
    """The `danli-teach-episode` JSON (module docstring); the EDH instance is stored as given."""
    return {"format": FORMAT, "version": VERSION, "mode": episode.mode.value, "instance_id": episode.instance_id,
            "source": episode.read.edh.source, "summary": episode.built.summary.to_dict(),
            "object_ids": dict(episode.read.scene.object_ids), "floor_plan": episode.scene.floor_plan.to_dict(),
            "world": world_to_dict(episode.scene.world), "edh": dict(episode.original)}


def save_episode(episode: TeachEpisode, out_dir: Path) -> Path:
    """Write `<instance>.episode.json` (`.tfd.episode.json` in TfD mode) into `out_dir`, in one rename."""
    suffix = ".tfd.episode.json" if episode.mode is Mode.TFD else ".episode.json"
    path = out_dir / f"{file_stem(episode.instance_id)}{suffix}"
    atomic_write(path, json.dumps(episode_to_dict(episode), indent=1) + "\n")
    return path


def _load(data: dict[str, Any], source: str, domain: DomainSpec, mode: Mode) -> TeachEpisode:
    if data.get("version") != VERSION:
        raise TeachError(f"{source}: version: expected {VERSION}, found {data.get('version')!r}")
    stored = mode_of(str(data.get("mode")))
    if stored is not mode:
        raise TeachError(f"{source}: mode: this episode was built for {stored.value.upper()}, not {mode.value.upper()}; "
                         f"build it again with `danli teach episode --mode {mode.value}` from its EDH file")
    if "edh" not in data:
        raise TeachError(f"{source}: edh: missing; a danli-teach-episode holds the EDH instance it was built from")
    episode = from_edh(data["edh"], source, domain, mode)
    try:
        plan = FloorPlan.from_dict(data["floor_plan"], f"{source}: floor_plan")
        world = world_from_dict(data["world"], domain.ontology, f"{source}: world")
    except KeyError as missing:
        raise TeachError(f"{source}: {missing.args[0]}: missing; a danli-teach-episode holds its scene") from None
    except DanliError as error:
        raise TeachError(str(error)) from None
    scene = Scene(plan, world, episode.instance_id)
    built = replace(episode.built, scene=scene, read=replace(episode.read, scene=replace(episode.read.scene, world=world)))
    return replace(episode, built=built)
