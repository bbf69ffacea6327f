"""EDH-style training instances cut from generated episodes, annotated the way real TEACh instances are.

A real EDH instance stops its history somewhere in the middle of the task and its future is the short run of
actions up to the driver's next turn; its subgoals come from `state_changes` (danli_plan.teach.annotate), so
they include what a person does on the way (the knife put down on the counter, a dish moved out of the
sink, what is held when the segment ends). A generated episode's gold subgoals are the task's steps to the
end instead. `episode_segments` turns one generated episode into such instances: the history grows by the
first reference actions, the future is the next few interactions, the world is replayed up to the cut, and
the instance is exported to TEACh's layout (danli_plan.teach.export) and annotated from its state changes.

`interleaved_segments` cuts closer to real EDH instances, for episodes that record which reference actions do
which gold step (`extras.step_ends`, written by the generator): the dialog is said step by step
(danli_plan.sim.dialog.interleaved_dialog), the cut falls where the commander has just told a step, the
dialog stops there, the driver's turns are `Text` actions at their places in the history, and the future runs
to the driver's next turn. An episode generated with incidental moves (`danli sim generate --incidental P`)
gives segments whose futures hold them, annotated as TEACh's are; `danli_segment.incidental` lists them.
"""

from __future__ import annotations

import json
import logging
import random
from collections.abc import Iterable, Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

from danli_plan.domain import DomainSpec
from danli_plan.environment import INTERACTION_ACTIONS
from danli_plan.episode import ActionRecord, Episode, load_episode
from danli_plan.errors import DanliError
from danli_plan.files import atomic_write
from danli_plan.progress_bar import ProgressBar
from danli_plan.sim.dialog import interleaved_dialog
from danli_plan.sim.gold_subgoals import GoldStep
from danli_plan.sim.replay import episode_scene, to_action
from danli_plan.sim.scene import Scene
from danli_plan.sim.simulator import Simulator
from danli_plan.subgoal import Subgoal
from danli_plan.teach.actions import ACTION_INDEX, BY_NAME
from danli_plan.teach.annotate import annotate_edh
from danli_plan.teach.edh import edh_from_dict
from danli_plan.teach.export import episode_to_edh
from danli_plan.world import WorldState
from danli_plan.world_io import world_from_dict, world_to_dict

log = logging.getLogger(__name__)
SPAN = (1, 8)
"""Interactions in a segment's future: real TEACh futures hold 1 to 10 (median 3 in the shared train split)."""
TEXT = BY_NAME["Text"]


def episode_segments(episode: Episode, domain: DomainSpec, rng: random.Random, count: int,
                     diff: bool = False) -> list[dict[str, Any]]:
    """Up to `count` EDH instances cut from `episode` at different points (JSON-ready, `danli_subgoals` from
    the state changes of each cut's future); a cut whose future does not replay from the cut is left out.
    `diff`: the scene recorded as TEACh's diff (`danli_plan.teach.export`)."""
    future = episode.driver_actions_future
    interactions = [n for n, a in enumerate(future) if a.action_name in INTERACTION_ACTIONS]
    if not interactions:
        return []
    starts = sorted(rng.sample(range(len(interactions)), min(count, len(interactions))))
    result: list[dict[str, Any]] = []
    for k in starts:
        cut = _navigation_start(future, interactions[k])
        last = interactions[min(len(interactions) - 1, k + rng.randint(*SPAN) - 1)]
        segment = _segment(episode, domain, cut, last + 1, len(result), diff=diff)
        if segment is not None:
            result.append(segment)
    return result


def _navigation_start(future: Sequence[ActionRecord], index: int) -> int:
    """The cut before an interaction, moved back over the navigation that leads to it (the driver had not
    started walking when the history stops)."""
    while index > 0 and future[index - 1].action_name not in INTERACTION_ACTIONS:
        index -= 1
    return index


def _replays(episode: Episode, start: WorldState, actions: Sequence[ActionRecord]) -> bool:
    """Whether every action succeeds from the world at the cut (a few do not: the simulator's state holds
    more than the world it reports)."""
    sim = Simulator(Scene(episode.floor_plan, start, episode.instance_id, episode.split, episode.seed), None)
    return all(sim.step(to_action(a)).success for a in actions)


def interleaved_segments(episode: Episode, domain: DomainSpec, rng: random.Random, count: int,
                         diff: bool = False) -> list[dict[str, Any]]:
    """Up to `count` EDH instances cut from `episode` where the commander has just told a step (see the module
    docstring); none for an episode without `extras.step_ends`. `diff`: as `episode_segments`."""
    ends = episode.extras.get("step_ends")
    if not isinstance(ends, dict):
        return []
    bounds = step_bounds(len(episode.driver_action_history), ends.get("history", []), ends.get("future", []))
    steps = [GoldStep(s, Subgoal(*o)) for s, o in zip((*episode.completed_subgoals, *episode.future_subgoals),
                                                      _oracle_triples(episode), strict=True)]
    if len(bounds) != len(steps) + 1:
        return []
    initial = episode.extras.get("initial_world")
    world = world_from_dict(initial, domain.ontology, episode.instance_id) if initial else episode.world
    turns = interleaved_dialog(episode.task, steps, world, domain, rng)
    done = len(episode.completed_subgoals)
    told = sorted({t for role, _, t in turns if role == "Commander" and done <= t < len(steps)})
    history = len(episode.driver_action_history)
    result: list[dict[str, Any]] = []
    for t in sorted(rng.sample(told, min(count, len(told)))):
        said = [(role, text, at) for role, text, at in turns if at <= t]
        later = [at for role, _, at in turns if role == "Driver" and at > t]
        stop = bounds[min(later)] if later else bounds[-1]
        texts = [(bounds[at], text) for role, text, at in said if role == "Driver"]
        segment = _segment(episode, domain, bounds[t] - history, stop - history, len(result),
                           tuple((role, text) for role, text, _ in said), texts, diff)
        if segment is not None:
            result.append(segment)
    return result


def step_bounds(history: int, history_ends: Sequence[int], future_ends: Sequence[int]) -> list[int]:
    """How many actions (history, then future) were done when 0, 1, ... gold steps were: the last history
    step's end is the end of the history (it levels the camera after it)."""
    return [0, *history_ends[:-1], *([history] if history_ends else []), *(history + e for e in future_ends)]


def _oracle_triples(episode: Episode) -> list[tuple[str, str, str | None]]:
    oracle = episode.extras.get("oracle_subgoals") or {}
    triples = [*oracle.get("completed", []), *oracle.get("future", [])]
    gold = [*episode.completed_subgoals, *episode.future_subgoals]
    if len(triples) != len(gold):
        return [(s.patient, s.predicate, s.destination) for s in gold]
    return [(str(p), str(q), d) for p, q, d in triples]


def _with_texts(actions: list[dict[str, Any]], texts: Sequence[tuple[int, str]]) -> list[dict[str, Any]]:
    """The exported history with a TEACh `Text` action for each driver turn, before the action at its place."""
    result: list[dict[str, Any]] = []
    pending = sorted(enumerate(texts), key=lambda item: (item[1][0], item[0]))
    for n, action in [*enumerate(actions), (len(actions), None)]:
        while pending and pending[0][1][0] <= n:
            result.append({"action_id": TEXT.action_id, "action_idx": ACTION_INDEX[TEXT.name], "obj_interaction_action": 0,
                           "action_name": TEXT.name, "time_start": n - 0.5, "oid": None, "x": None, "y": None,
                           "utterance": pending.pop(0)[1][1]})
        if action is not None:
            result.append(action)
    return result


def _segment(episode: Episode, domain: DomainSpec, cut: int, stop: int, number: int,
             dialog: tuple[tuple[str, str], ...] | None = None, texts: Sequence[tuple[int, str]] = (),
             diff: bool = False) -> dict[str, Any] | None:
    """The segment of the reference actions from `cut` to `stop` (None when its future does not replay), its scene
    written as TEACh's diff with `diff` and annotated from what it records, as a real instance is."""
    prefix = episode.driver_actions_future[:cut]
    sim = Simulator(episode_scene(episode), None)
    for record in prefix:
        sim.step(to_action(record))
    # The world at the cut keeps the agent's place and heading but not its camera pitch: looks restore it.
    pitch = sim.pose.pitch
    looks = tuple(ActionRecord("Look Down" if pitch > 0 else "Look Up") for _ in range(abs(pitch) // 30))
    rest = (*looks, *episode.driver_actions_future[cut:stop])
    start = sim.world()
    if not _replays(episode, start, rest):
        return None
    initial = episode.extras.get("initial_world") or world_to_dict(episode.world)
    cut_episode = replace(episode, instance_id=f"{episode.instance_id}.seg{number}", world=start,
                          dialog_history=episode.dialog_history if dialog is None else dialog,
                          driver_action_history=(*episode.driver_action_history, *prefix), driver_actions_future=rest,
                          completed_subgoals=(), future_subgoals=(), extras={**episode.extras, "initial_world": initial})
    edh = episode_to_edh(cut_episode, domain, diff)
    annotation = annotate_edh(edh_from_dict(dict(edh), domain.ontology, cut_episode.instance_id, skip_unknown=True), domain)
    edh["danli_subgoals"] = annotation.to_dict()
    edh["danli_segment"] = {"episode": episode.instance_id, "cut": cut, "stop": stop, "interleaved": dialog is not None,
                            **({"teach_diff": True} if diff else {}),
                            **_incidental_within(episode, cut, stop, len(looks))}
    if dialog is not None:
        edh["driver_action_history"] = _with_texts(edh["driver_action_history"], texts)
    return edh


def _incidental_within(episode: Episode, cut: int, stop: int, shift: int) -> dict[str, Any]:
    """The episode's incidental moves done within the segment's future, their actions counted in that future
    (`extras.incidental` of the generator; nothing for an episode generated without)."""
    moves = episode.extras.get("incidental")
    if not isinstance(moves, dict):
        return {}
    inside = [m for m in moves.get("future", []) if cut <= m["actions"][0] and m["actions"][1] <= stop]
    return {"incidental": [{**m, "actions": [m["actions"][0] - cut + shift, m["actions"][1] - cut + shift]} for m in inside]}


def write_segments(paths: Iterable[Path], out: Path, domain: DomainSpec, per_episode: int = 2, seed: int = 0,
                   progress: bool = True, interleaved: bool = False, diff: bool = False) -> int:
    """Write `per_episode` segments of every episode file under `paths` into `out` (one file each, atomically;
    files already there are kept, so an interrupted run resumes); the number of files written. `interleaved`:
    `interleaved_segments` (episodes without step records give none); `diff`: scenes recorded as TEACh's diff."""
    cut = interleaved_segments if interleaved else episode_segments
    files = [f for p in paths for f in (sorted(p.glob("*.json")) if p.is_dir() else [p])]
    out.mkdir(parents=True, exist_ok=True)
    written = 0
    bar = ProgressBar(len(files), 0, progress, unit="episodes", failure="skipped")
    for path in files:
        marker = out / f".{path.stem}.done"
        if marker.exists():
            bar.step()
            continue
        rng = random.Random(f"danli-segments-{seed}-{path.name}")
        try:
            segments = cut(load_episode(path), domain, rng, per_episode, diff)
        except DanliError as error:
            log.warning("%s: no segments (%s)", path, error)
            bar.step(True)
            continue
        for segment in segments:
            atomic_write(out / f"{segment['instance_id']}.json", json.dumps(segment) + "\n")
            written += 1
        atomic_write(marker, "")
        bar.step()
    bar.close()
    return written
