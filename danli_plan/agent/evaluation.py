"""Evaluate an agent on episodes with TEACh's metrics: run each episode in the simulator, count the goal
conditions on the simulator's true world at the end (the episode's task, `check_goal`), and score it
(danli_plan.metrics). Records go to a JSONL file one episode at a time (danli_plan.jobs), so an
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
from typing import Any

from danli_plan.agent.actor import Limits
from danli_plan.agent.agents import AGENTS
from danli_plan.agent.environments import ENVIRONMENTS, GROUNDED_FRAME_SIZE
from danli_plan.agent.executor import AgentConfig, EpisodeRun, Executor
from danli_plan.agent.perception import NOISY_STATES, PERCEPTIONS, FramePerception, FrameSettings, make_perception
from danli_plan.agent.subgoals import SOURCES, make_subgoal_source
from danli_plan.domain import DomainSpec, load_domain
from danli_plan.errors import DanliError
from danli_plan.jobs import BatchProgress, Record, check_backend, run_resumable
from danli_plan.metrics import EpisodeScore
from danli_plan.planners import DEFAULT_PLANNER
from danli_plan.subgoal import Subgoal
from danli_plan.world import WorldState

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
    planner: str = DEFAULT_PLANNER
    plan_timeout_s: float = 10.0
    seed: int = 0
    environment: str = "sim"
    detector: str = "simulator"
    """For `--perception grounded`: the detector (a DETECTORS name or package.module:Class)."""
    detector_noise: str = "default"
    """For the built-in detector: a noise preset with optional field=value settings (`danli,confusion=0.2`)."""

    def check(self) -> None:
        """The registry's error for a name it does not know or a `package.module:NAME` that does not import."""
        from danli_plan.detection import DETECTORS

        for value, registry in ((self.agent, AGENTS), (self.perception, PERCEPTIONS), (self.subgoals, SOURCES),
                                (self.environment, ENVIRONMENTS), (self.detector, DETECTORS)):
            registry.check(value)
        if self.detector == "simulator":
            from danli_plan.sim.detector_noise import parse_noise

            parse_noise(self.detector_noise)
        if self.plan_timeout_s <= 0:
            raise EvaluationError(f"the planning time limit must be positive, found {self.plan_timeout_s:g}")

    @property
    def label(self) -> str:
        """A short name of the settings (`danli/oracle/oracle`, `danli/oracle/oracle/no-prune`)."""
        flags = [f for f, on in (("no-prune", not self.prune), ("no-replan", not self.replan),
                                 ("last-subgoal-only", self.last_subgoal_only)) if on]
        extra = [f"model={self.model}"] if self.subgoals == "learned" and self.model else []
        extra += [f"planner={self.planner}"] if self.planner != DEFAULT_PLANNER else []
        extra += [f"seed={self.seed}"] if self.seed else []
        extra += [f"environment={self.environment}"] if self.environment != "sim" else []
        if self.perception == "grounded":
            extra += [f"detector={self.detector}"] if self.detector != "simulator" else []
            extra += [f"noise={self.detector_noise}"] if self.detector_noise != "default" else []
        return "/".join([self.agent, self.perception, self.subgoals, *flags, *extra])


@lru_cache(maxsize=4)
def _subgoal_source(name: str, model: str | None) -> Any:
    return make_subgoal_source(name, Path(model) if model else None)


def run_episode(episode: Any, settings: AgentSettings, domain: DomainSpec | None = None) -> tuple[EpisodeRun, Any, tuple[Subgoal, ...]]:
    """Run the agent on one episode in a fresh environment (the settings' `environment`, the built-in simulator
    by default); the run, the environment, and the predicted subgoals."""
    from danli_plan.agent.navigator import Navigator
    from danli_plan.episode import episode_to_dict

    domain = domain or load_domain("teach")
    instance = episode_to_dict(episode)
    prediction = _subgoal_source(settings.subgoals, settings.model).predict(instance)
    seed = zlib.crc32(f"{episode.instance_id}/{settings.seed}".encode())  # the same in every process, unlike hash()
    if settings.environment == "sim" and settings.perception == "grounded":
        simulator = ENVIRONMENTS.create(settings.environment, episode, domain, frame_size=GROUNDED_FRAME_SIZE)
    else:
        simulator = ENVIRONMENTS.create(settings.environment, episode, domain)
    perception = make_perception(settings.perception, seed, FrameSettings(settings.detector, settings.detector_noise), domain)
    executor = Executor(simulator, domain, AGENTS.create(settings.agent, domain, settings), perception,
                        Navigator(domain.ontology),
                        AgentConfig(replan=settings.replan, last_subgoal_only=settings.last_subgoal_only, limits=Limits(), seed=seed),
                        landmarks=dialog_landmarks(episode.dialog_history, domain))
    touched = tuple(dict.fromkeys(a.oid for a in reversed(episode.driver_action_history) if a.oid))[::-1]
    return executor.run(prediction.future, prediction.completed, touched), simulator, prediction.future


def dialog_landmarks(dialog: Any, domain: DomainSpec) -> tuple[str, ...]:
    """Receptacle classes the dialog names (`the mug is in the fridge`): searched first."""
    text = " ".join(u.lower() for _, u in dialog)
    found = []
    for name, cls in domain.ontology.classes.items():
        if "receptacle" in cls.affordances and cls.words and f" {cls.words}" in f" {text}":
            found.append((text.find(cls.words), name))
    return tuple(name for _, name in sorted(found))


def evaluate_episode(path: str, settings: AgentSettings, keep_trace: bool = False) -> Record:
    """One episode's record: scores, failure reason, subgoal outcomes, exceptions (and the whole trace when
    asked for). Never raises: an episode that cannot run is a record with its `error`."""
    from danli_plan.episode import load_episode

    start = time.perf_counter()
    record: Record = {"file": path, "settings": settings.label}
    try:
        domain = load_domain("teach")
        episode = load_episode(Path(path))
        record.update(episode=episode.instance_id, task=episode.task.name)
        record.update(episode_record(episode, settings, domain, keep_trace))
    except DanliError as error:
        record.update(error=str(error))
        if keep_trace:
            raise
    except Exception as error:  # noqa: BLE001 - one broken episode is recorded, the evaluation goes on
        log.debug("episode %s crashed:\n%s", path, traceback.format_exc())
        record.update(error=f"{type(error).__name__}: {error}")
    record["time_s"] = round(time.perf_counter() - start, 4)
    return record


def episode_record(episode: Any, settings: AgentSettings, domain: DomainSpec, keep_trace: bool = False) -> Record:
    """Run the agent on a loaded episode and score the simulator's true world at the end as TEACh does."""
    from danli_plan.tasks.families import check_goal

    record: Record = {"episode": episode.instance_id, "task": episode.task.name}
    run, simulator, predicted = run_episode(episode, settings, domain)
    truth = simulator.world()
    final = check_goal(episode.task, truth, domain)
    score = EpisodeScore(final.success, episode.init_goal_conditions_total, episode.init_goal_conditions_satisfied,
                         final.total, final.satisfied, len(episode.driver_actions_future), run.steps)
    record.update(
        success=score.success, init_total=score.init_total, init_satisfied=score.init_satisfied,
        final_total=score.final_total, final_satisfied=score.final_satisfied,
        reference_length=score.reference_length, agent_length=score.agent_length,
        failed_actions=run.failed_actions, ended_by=run.ended_by,
        failure=None if score.success else failure_reason(run, predicted, episode.future_subgoals, settings, truth),
        unsatisfied=list(final.unsatisfied)[:5],
        subgoals=[o.to_dict() for o in run.outcomes],
        exceptions=dict(run.exceptions), handled=dict(run.handled))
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
             progress: bool = True) -> list[Record]:
    """Evaluate every episode not yet in `out` with these settings; the records of these settings, old and new."""
    settings.check()
    check_backend(backend)
    if settings.subgoals == "learned":
        _subgoal_source(settings.subgoals, settings.model)  # a missing model or package is one clear error, before any work
    jobs = [((str(p), settings.label), (str(p), settings)) for p in paths]
    bar = BatchProgress("episodes", lambda r: not r.get("success"), "failed", enabled=progress)
    records = run_resumable(jobs, evaluate_episode, out, lambda r: (r.get("file"), r.get("settings")), workers, backend, bar)
    wanted = {str(p) for p in paths}
    return [r for r in records if r.get("settings") == settings.label and r.get("file") in wanted]


def find_episodes(sources: list[Path]) -> list[Path]:
    """Episode files: the `*.json` files of each folder (sorted), or the files named; each is read and
    checked first, so that a missing or corrupt one is one clear error before any work."""
    from danli_plan.episode import load_episode

    paths: list[Path] = []
    for source in sources:
        if source.is_dir():
            found = sorted(source.glob("*.json"))
            if not found:
                raise EvaluationError(f"{source}: no episode files (*.json) in this folder; make some with `danli sim generate`")
            paths += found
        elif source.is_file():
            paths.append(source)
        else:
            raise EvaluationError(f"{source}: no such file or folder; expected episode files or a folder of them")
    for path in paths:
        load_episode(path)
    return paths
