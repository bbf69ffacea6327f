"""Evaluate an agent on episodes with TEACh's metrics: run each episode (generated, or a real TEACh
instance; EDH or TfD: danli_plan.agent.runnable) in the simulator, count the goal conditions on the
simulator's true world at the end (the task's, or those TEACh counts from a real instance's state changes),
and score it (danli_plan.metrics). Records go to a JSONL file one episode at a time (danli_plan.jobs), so an
interrupted evaluation resumes without losing or repeating an episode.
"""

from __future__ import annotations

import logging
import time
import traceback
import zlib
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import TYPE_CHECKING, Any

from danli_plan.agent.actor import Limits
from danli_plan.agent.agents import AGENTS
from danli_plan.agent.environments import ENVIRONMENTS, GROUNDED_FRAME_SIZE
from danli_plan.agent.executor import AgentConfig, EpisodeRun, Executor, Observer
from danli_plan.agent.joint_planning import JointConfig
from danli_plan.agent.landmarks import dialog_landmarks, whereabouts
from danli_plan.agent.location_prior import LocationPrior, default_prior_path, load_prior
from danli_plan.agent.perception import (
    KEYFRAME_DISTANCE,
    NOISY_STATES,
    PERCEPTIONS,
    FramePerception,
    FrameSettings,
    check_keyframe_distance,
    make_perception,
)
from danli_plan.agent.runnable import Runnable, check_file, load_runnable
from danli_plan.agent.shared_destinations import shared_destinations
from danli_plan.agent.subgoals import SOURCES, make_subgoal_source
from danli_plan.cpu_time import cpu_seconds
from danli_plan.domain import DomainSpec, load_domain
from danli_plan.episode_mode import mode_of
from danli_plan.errors import DanliError
from danli_plan.files import json_files
from danli_plan.jobs import BatchProgress, Record, check_backend, run_resumable
from danli_plan.planners import DEFAULT_PLANNER
from danli_plan.subgoal import Subgoal
from danli_plan.world import WorldState

if TYPE_CHECKING:
    from danli_plan.viewer import ViewerOutput

log = logging.getLogger(__name__)


class EvaluationError(DanliError):
    """Bad evaluation settings: a time limit that is not positive; no episodes."""


@dataclass(frozen=True)
class AgentSettings:
    """Everything that decides how the agent runs an episode; records carry its label to resume safely."""

    agent: str = "danli"
    perception: str = "oracle"
    subgoals: str = "oracle"
    model: str | None = None
    prune: bool = True
    replan: bool = True
    last_subgoal_only: bool = False
    joint: bool = False
    joint_budget_s: float = JointConfig.budget_s
    planner: str = DEFAULT_PLANNER
    plan_timeout_s: float = 10.0
    seed: int = 0
    environment: str = "sim"
    mode: str = "edh"
    """`edh` or `tfd` (danli_plan.episode_mode)."""
    detector: str = "simulator"
    """For `--perception grounded`: the detector (a DETECTORS name or package.module:Class)."""
    detector_noise: str = "default"
    """For the built-in detector: a noise preset with optional field=value settings (`danli,confusion=0.2`)."""
    keyframe_distance: float = KEYFRAME_DISTANCE
    """For `--perception grounded`: metres the camera moves on a walk between two grounded frames (0: every frame)."""
    location_prior: str = "default"
    """Where the search expects objects: `default` (the domain's `location_prior.json`, if it has one), `none`
    (no prior: containers by volume alone), or a prior file of `danli prior fit`."""

    def check(self) -> None:
        """The registry's error for a name it does not know or a `package.module:NAME` that does not import."""
        from danli_plan.detection import DETECTORS

        mode_of(self.mode)
        for value, registry in ((self.agent, AGENTS), (self.perception, PERCEPTIONS), (self.subgoals, SOURCES),
                                (self.environment, ENVIRONMENTS), (self.detector, DETECTORS)):
            registry.check(value)
        if self.detector == "simulator":
            from danli_plan.sim.detector_noise import parse_noise

            parse_noise(self.detector_noise)
        check_keyframe_distance(self.keyframe_distance)
        if self.location_prior not in ("default", "none"):
            load_prior(Path(self.location_prior))
        for what, seconds in (("planning time limit", self.plan_timeout_s), ("joint planning budget", self.joint_budget_s)):
            if seconds <= 0:
                raise EvaluationError(f"the {what} must be positive, found {seconds:g}")

    @property
    def label(self) -> str:
        """A short name of the settings (`danli/oracle/oracle`, `danli/oracle/oracle/no-prune`)."""
        flags = [f for f, on in (("no-prune", not self.prune), ("no-replan", not self.replan),
                                 ("last-subgoal-only", self.last_subgoal_only), ("joint", self.joint)) if on]
        extra = [f"model={self.model}"] if self.subgoals == "learned" and self.model else []
        extra += [f"planner={self.planner}"] if self.planner != DEFAULT_PLANNER else []
        extra += [f"seed={self.seed}"] if self.seed else []
        extra += [f"joint-budget={self.joint_budget_s:g}"] if self.joint_budget_s != JointConfig.budget_s and self.joint else []
        extra += [f"environment={self.environment}"] if self.environment != "sim" else []
        if self.perception == "grounded":
            extra += [f"detector={self.detector}"] if self.detector != "simulator" else []
            extra += [f"noise={self.detector_noise}"] if self.detector_noise != "default" else []
            extra += [f"keyframes={self.keyframe_distance:g}"] if self.keyframe_distance != KEYFRAME_DISTANCE else []
        extra += {"default": [], "none": ["no-prior"]}.get(self.location_prior, [f"prior={self.location_prior}"])
        extra += [self.mode] if self.mode != "edh" else []
        return "/".join([self.agent, self.perception, self.subgoals, *flags, *extra])


@lru_cache(maxsize=4)
def _location_prior(setting: str, domain_folder: Path) -> LocationPrior | None:
    """The prior the settings name: the domain's default file when it has one, none, or a file."""
    if setting == "none":
        return None
    path = default_prior_path(domain_folder) if setting == "default" else Path(setting)
    return load_prior(path) if setting != "default" or path.is_file() else None


@lru_cache(maxsize=4)
def _subgoal_source(name: str, model: str | None) -> Any:
    return make_subgoal_source(name, Path(model) if model else None)


def run_episode(episode: Runnable, settings: AgentSettings, domain: DomainSpec | None = None,
                observer: Observer | None = None) -> tuple[EpisodeRun, Any, tuple[Subgoal, ...]]:
    """Run the agent on one episode in a fresh environment (the settings' `environment`, the built-in simulator
    by default), watched by `observer` if given; the run, the environment, and the predicted subgoals."""
    from danli_plan.agent.navigator import Navigator

    domain = domain or load_domain("teach")
    prediction = _subgoal_source(settings.subgoals, settings.model).predict(episode.subgoal_input)
    seed = zlib.crc32(f"{episode.instance_id}/{settings.seed}".encode())  # the same in every process, unlike hash()
    if settings.environment == "sim" and settings.perception == "grounded":
        simulator = ENVIRONMENTS.create(settings.environment, episode, domain, frame_size=GROUNDED_FRAME_SIZE)
    else:
        simulator = ENVIRONMENTS.create(settings.environment, episode, domain)
    frames = FrameSettings(settings.detector, settings.detector_noise, settings.keyframe_distance)
    perception = make_perception(settings.perception, seed, frames, domain)
    executor = Executor(simulator, domain, AGENTS.create(settings.agent, domain, settings), perception,
                        Navigator(domain.ontology),
                        AgentConfig(replan=settings.replan, last_subgoal_only=settings.last_subgoal_only, limits=Limits(), seed=seed,
                                    joint=JointConfig(enabled=settings.joint, budget_s=settings.joint_budget_s)),
                        landmarks=whereabouts(dialog_landmarks(episode.dialog, domain.ontology),
                                              _location_prior(settings.location_prior, domain.folder)),
                        observer=observer, shared=shared_destinations(episode.dialog, domain.ontology))
    return executor.run(prediction.future, prediction.completed, episode.touched, episode.world), simulator, prediction.future


def evaluate_episode(path: str, settings: AgentSettings, keep_trace: bool = False, viewer: ViewerOutput | None = None) -> Record:
    """One episode's record: scores, failure reason, subgoal outcomes, exceptions (and the whole trace when
    asked for; the viewer's page where `viewer` says). Never raises: an episode that cannot run is a record
    with its `error`."""
    from danli_plan.viewer import Recorder, write_viewer

    start, cpu_start = time.perf_counter(), cpu_seconds()
    record: Record = {"file": path, "settings": settings.label}
    try:
        domain = load_domain("teach")
        episode = load_runnable(Path(path), mode_of(settings.mode), domain)
        record.update(episode=episode.instance_id, task=episode.task)
        recorder = Recorder() if viewer is not None else None
        record.update(episode_record(episode, settings, domain, keep_trace, recorder))
        if viewer is not None and recorder is not None:
            write_viewer(viewer, recorder, episode, record)
    except DanliError as error:
        record.update(error=str(error))
        if keep_trace:
            raise
    except Exception as error:  # noqa: BLE001 - one broken episode is recorded, the evaluation goes on
        log.debug("episode %s crashed:\n%s", path, traceback.format_exc())
        record.update(error=f"{type(error).__name__}: {error}")
    record.update(time_s=round(time.perf_counter() - start, 4), cpu_s=round(cpu_seconds() - cpu_start, 4))
    return record


def episode_record(episode: Runnable, settings: AgentSettings, domain: DomainSpec, keep_trace: bool = False,
                   observer: Observer | None = None) -> Record:
    """Run the agent on a loaded episode and score the simulator's true world at the end as TEACh does."""
    record: Record = {"episode": episode.instance_id, "task": episode.task, "mode": episode.mode.value}
    run, simulator, predicted = run_episode(episode, settings, domain, observer)
    truth = simulator.world()
    picked = frozenset(e["target"] for e in run.trace.events if e["event"] == "action" and e["action"] == "Pickup" and e["success"])
    score, unsatisfied = episode.score(truth, picked, run.steps)
    record.update(
        success=score.success, init_total=score.init_total, init_satisfied=score.init_satisfied,
        final_total=score.final_total, final_satisfied=score.final_satisfied,
        reference_length=score.reference_length, agent_length=score.agent_length,
        failed_actions=run.failed_actions, ended_by=run.ended_by,
        failure=None if score.success else failure_reason(run, predicted, episode.gold_future, settings, truth),
        unsatisfied=unsatisfied[:5],
        subgoals=[o.to_dict() for o in run.outcomes],
        exceptions=dict(run.exceptions), handled=dict(run.handled))
    if episode.object_ids is not None:
        targets = {str(e["target"]) for e in run.trace.events if e.get("target")} if keep_trace else set()
        named = {i for o in run.outcomes for i in o.instances} | targets
        record["object_ids"] = {i: episode.object_ids[i] for i in sorted(named) if i in episode.object_ids}
    if episode.summary is not None:
        record["scene"] = dict(episode.summary)
    if isinstance(run.perception, FramePerception):
        figures = run.perception.figures(truth, truth.agent.holding)
        if figures is not None:
            record["perception"] = figures.to_dict()
    if keep_trace:
        record["trace"] = run.trace.events
    return record


def failure_reason(run: EpisodeRun, predicted: tuple[Subgoal, ...], gold: tuple[Subgoal, ...], settings: AgentSettings,
                   truth: WorldState) -> str:
    """DANLI's failure categories for a failed episode: wrong subgoals first, then the first subgoal given
    up, then beliefs that disagree with the true world (grounding), else other."""
    if settings.subgoals != "oracle" and tuple(predicted) != tuple(gold):
        return "subgoal prediction"
    for outcome in run.outcomes:
        if not outcome.achieved:
            return outcome.category or "other"
    if isinstance(run.perception, FramePerception):  # its ids are its own: compare through its figures
        figures = run.perception.figures(truth, truth.agent.holding)
        if figures is not None and (figures.relation_accuracy < 1 or figures.state_accuracy < 1):
            return "grounding"
    elif run.memory_world is not None and _beliefs_wrong(run.memory_world, truth):
        return "grounding"
    return "other"


def _beliefs_wrong(belief: WorldState, truth: WorldState) -> bool:
    real = truth.by_id
    for instance in belief.instances:
        other = real.get(instance.id)
        if other is None:
            return True
        if any(instance.state(s) != other.state(s) for s in NOISY_STATES) or set(instance.parents) != set(other.parents):
            return True
    return False


def evaluate(paths: list[Path], settings: AgentSettings, out: Path, workers: int = 1, backend: str = "local",
             progress: bool = True, html_dir: Path | None = None) -> list[Record]:
    """Evaluate every episode not yet in `out` with these settings; the records of these settings, old and new.
    With `html_dir`, each failed episode run now gets its viewer page there (`<episode file>.html`)."""
    from danli_plan.viewer import ViewerOutput
    from danli_plan.viewer.episode import html_name

    settings.check()
    check_backend(backend)
    if settings.subgoals == "learned":
        _subgoal_source(settings.subgoals, settings.model)  # a missing model or package is one clear error, before any work
    jobs = [((str(p), settings.label), (str(p), settings, False, ViewerOutput(html_dir / html_name(p), failed_only=True) if html_dir else None))
            for p in paths]
    bar = BatchProgress("episodes", lambda r: not r.get("success"), "failed", enabled=progress)
    records = run_resumable(jobs, evaluate_episode, out, lambda r: (r.get("file"), r.get("settings")), workers, backend, bar,
                            crashed=crashed_episode)
    wanted = {str(p) for p in paths}
    return [r for r in records if r.get("settings") == settings.label and r.get("file") in wanted]


def crashed_episode(args: tuple[Any, ...], reason: str) -> Record:
    """The record of an episode whose worker died (on Ray, after its retry): an error, like a broken episode's."""
    path, settings = args[0], args[1]
    return {"file": path, "settings": settings.label, "error": f"crashed: {reason}"}


def find_episodes(sources: list[Path]) -> tuple[list[Path], list[str]]:
    """Episode files (generated episodes, EDH instances, `danli-teach-episode` files): the `*.json` files of
    each folder (sorted), or the files named. Each is read and checked first: a file named that is missing
    or bad is one clear error before any work; bad files in a folder are left out and returned, one line each."""
    paths: list[Path] = []
    bad: list[str] = []
    for source in sources:
        if source.is_dir():
            found = json_files([source], EvaluationError, "episode files or a folder of them")
            if not found:
                raise EvaluationError(f"{source}: no episode files (*.json) in this folder; make some with `danli sim generate`")
            for path in found:
                try:
                    check_file(path)
                except DanliError as error:
                    bad.append(str(error))
                    continue
                paths.append(path)
        elif source.is_file():
            check_file(source)
            paths.append(source)
        else:
            raise EvaluationError(f"{source}: no such file or folder; expected episode files or a folder of them")
    if not paths:
        raise EvaluationError(f"no episode could be read; the first problem: {bad[0]}" if bad else "no episode files")
    return paths, bad
