"""What the evaluation runs: an episode file seen in a mode, whatever its kind. A generated episode
(`danli-episode`) or a real TEACh instance (an EDH file, or a `danli-teach-episode` built from one), in EDH
mode (from the instance's start, with the dialog and the action history so far) or TfD mode (from the
game's start, with the whole dialog and no history).

`Runnable` holds the scene, the EDH-layout data that subgoal sources read (with the gold `danli_subgoals`),
the instances the history touched, the reference path length, and the scoring: the task's goal check for a
generated episode, the goal conditions TEACh counts from the state changes for a real instance.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from danli_plan.domain import DomainSpec
from danli_plan.episode_mode import Mode
from danli_plan.errors import DanliError
from danli_plan.files import read_json
from danli_plan.metrics import EpisodeScore
from danli_plan.subgoal import Subgoal
from danli_plan.world import WorldState

if TYPE_CHECKING:
    from danli_plan.sim.scene import Scene

Scorer = Callable[[WorldState, frozenset[str], int], tuple[EpisodeScore, list[str]]]
"""(the true world at the end, the instances the run picked up, the agent's action count) -> the score
and the goal conditions left unmet."""
REAL_TASK = "TEACh instance"
"""The task name of real instances in records and reports (an EDH file names no task family)."""


class RunnableError(DanliError):
    """An episode file of no kind the evaluation runs, or a mode it cannot be run in."""


@dataclass(frozen=True)
class Runnable:
    instance_id: str
    task: str
    mode: Mode
    scene: Scene
    """The simulator's scene (floor plan and world state) the run starts from."""
    subgoal_input: Mapping[str, Any]
    touched: tuple[str, ...]
    dialog: tuple[tuple[str, str], ...]
    gold_future: tuple[Subgoal, ...]
    reference_length: int
    score: Scorer
    object_ids: Mapping[str, str] | None = None
    """Instance id -> TEACh objectId, for real instances (records and traces name both)."""
    summary: Mapping[str, Any] | None = None
    """What the scene builder inferred, for real instances."""

    @property
    def floor_plan(self) -> Any:
        """The scene's floor plan (what an environment factory reads, with `world` and `instance_id`)."""
        return self.scene.floor_plan

    @property
    def world(self) -> WorldState:
        return self.scene.world


def load_runnable(path: Path, mode: Mode, domain: DomainSpec) -> Runnable:
    """The file as a Runnable; bad input is a DanliError naming the file and the field."""
    from danli_plan.teach.real_episode import is_teach_file

    data = read_json(path, RunnableError, "episode file")
    if is_teach_file(data):
        return _real(path, mode, domain)
    return _generated(path, mode, domain)


def check_file(path: Path) -> None:
    """Read and validate a file the evaluation will run, cheaply (its scene is built when it runs)."""
    from danli_plan.domain import load_domain
    from danli_plan.episode import load_episode
    from danli_plan.teach.edh import edh_from_dict
    from danli_plan.teach.real_episode import FORMAT, is_teach_file

    data = read_json(path, RunnableError, "episode file")
    if not is_teach_file(data):
        load_episode(path)
    elif data.get("format") != FORMAT:
        edh_from_dict(data, load_domain("teach").ontology, str(path))


def _generated(path: Path, mode: Mode, domain: DomainSpec) -> Runnable:
    from danli_plan.episode import load_episode

    return from_episode(load_episode(path), mode, domain, str(path))


def from_episode(episode: Any, mode: Mode, domain: DomainSpec, source: str = "<episode>") -> Runnable:
    """A generated episode (danli_plan.episode.Episode) in a mode. In TfD mode it starts from the game's
    initial state (`extras.initial_world`) with the whole dialog (`extras.tfd_dialog`, or the dialog as
    told), no history, and all of the task's gold subgoals; its reference path is all of the driver's actions."""
    from danli_plan.episode import episode_to_dict
    from danli_plan.sim import Scene
    from danli_plan.tasks.families import check_goal
    from danli_plan.world_io import world_from_dict

    data = episode_to_dict(episode)
    world = episode.world
    reference = len(episode.driver_action_history) + len(episode.driver_actions_future) if mode is Mode.TFD else len(episode.driver_actions_future)
    init = (episode.init_goal_conditions_total, episode.init_goal_conditions_satisfied)
    touched = tuple(dict.fromkeys(a.oid for a in reversed(episode.driver_action_history) if a.oid))[::-1]
    gold = episode.future_subgoals
    if mode is Mode.TFD:
        if episode.extras.get("initial_world"):
            world = world_from_dict(episode.extras["initial_world"], domain.ontology, f"{source}: extras.initial_world")
        start = check_goal(episode.task, world, domain)
        init, touched, gold = (start.total, start.satisfied), (), episode.completed_subgoals + episode.future_subgoals
        dialog = episode.extras.get("tfd_dialog") or data["dialog_history"]
        data = {**data, "dialog_history": dialog, "driver_action_history": [],
                "driver_actions_future": data["driver_action_history"] + data["driver_actions_future"],
                "danli_subgoals": {"completed": [], "future": [[s.patient, s.predicate, s.destination] for s in gold]}}

    def score(final: WorldState, picked: frozenset[str], agent_length: int) -> tuple[EpisodeScore, list[str]]:
        check = check_goal(episode.task, final, domain)
        return EpisodeScore(check.success, init[0], init[1], check.total, check.satisfied, reference, agent_length), list(check.unsatisfied)

    dialog_turns = tuple((str(r), str(u)) for r, u in data["dialog_history"])
    return Runnable(episode.instance_id, episode.task.name, mode, Scene(episode.floor_plan, world, episode.instance_id),
                    data, touched, dialog_turns, gold, reference, score)


def _real(path: Path, mode: Mode, domain: DomainSpec) -> Runnable:
    from danli_plan.teach import real_episode

    episode = real_episode.teach_episode(path, domain, mode)

    def score(final: WorldState, picked: frozenset[str], agent_length: int) -> tuple[EpisodeScore, list[str]]:
        return episode.score(final, picked, agent_length, domain)

    return Runnable(episode.instance_id, REAL_TASK, mode, episode.scene, episode.data, episode.touched, episode.dialog,
                    episode.future_subgoals, episode.reference_length, score, episode.read.scene.object_ids,
                    episode.built.summary.to_dict())
