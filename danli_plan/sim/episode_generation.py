"""Generated episodes: a seeded scene, a task that fits it, its gold subgoals, an optional EDH-style history
done by the oracle, the oracle's reference actions for the rest, and a Commander-Driver dialog.

Episode `index` of a run with `seed` draws everything from `random.Random("danli-episode-<split>-<seed>-
<index>-<attempt>")`, so it does not depend on the other episodes (a run can resume, or be split). An
attempt whose oracle cannot reach the goal (no plan, an action that keeps failing, the goal not met at the
end) is logged and regenerated with the next attempt number.

With `incidental` P > 0, before each gold step the oracle makes an incidental move with probability P
(danli_plan.sim.incidental), drawn from a seed of its own (`danli-incidental-<split>-<seed>-<index>-<attempt>`),
so the scene, task and dialog are those of the episode without them; `extras.incidental` lists the moves and
their actions. With P = 0 (the default) nothing is drawn and the files are those of before.
"""

from __future__ import annotations

import logging
import random
import time
from collections import Counter
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path

from danli_plan.domain import DomainSpec, load_domain
from danli_plan.episode import Episode, EpisodeError, load_episode, save_episode
from danli_plan.errors import DanliError
from danli_plan.jobs import Record, run_resumable
from danli_plan.planners import REFERENCE_PLANNER
from danli_plan.progress_bar import ProgressBar
from danli_plan.sim.dialog import make_dialog
from danli_plan.sim.gold_subgoals import GoldStep, gold_steps
from danli_plan.sim.incidental import Incidentals
from danli_plan.sim.oracle_driver import OracleError, OracleRun, run_oracle, unreachable
from danli_plan.sim.scene import Scene
from danli_plan.sim.scene_generation import generate_scene
from danli_plan.sim.simulator import Simulator
from danli_plan.sim.task_sampling import check_families, sample_task
from danli_plan.tasks.families import FAMILIES, Task, TaskError, check_goal
from danli_plan.world_io import world_from_dict, world_to_dict

log = logging.getLogger(__name__)

MAX_ATTEMPTS = 12
HISTORY_SHARE = 0.5  # episodes that start after an EDH-style history
REACH_LIMIT = 1.5  # the simulator's reach: objects farther than this from every free cell are left alone


class GenerationError(DanliError):
    """An episode could not be generated in MAX_ATTEMPTS attempts; the message gives the last reason."""


@dataclass(frozen=True)
class Generated:
    """An episode and how it came about: attempts (1 when the first worked) and why the others failed."""

    episode: Episode
    attempts: int = 1
    failures: tuple[str, ...] = ()


@dataclass
class GenerationSummary:
    """What a run did: episodes written and resumed, regenerations and their reasons, lengths per family."""

    written: int = 0
    resumed: int = 0
    regenerated: int = 0
    extra_attempts: int = 0
    seconds: float = 0.0
    reasons: Counter[str] = field(default_factory=Counter)
    lengths: dict[str, list[int]] = field(default_factory=dict)

    def add(self, task: str, length: int, attempts: int) -> None:
        self.lengths.setdefault(task, []).append(length)
        self.regenerated += attempts > 1
        self.extra_attempts += attempts - 1

    def to_dict(self) -> dict[str, object]:
        return {"written": self.written, "resumed": self.resumed, "regenerated_episodes": self.regenerated,
                "extra_attempts": self.extra_attempts, "seconds": round(self.seconds, 1),
                "regeneration_reasons": dict(self.reasons.most_common()),
                "reference_lengths": {name: {"episodes": len(v), "mean": round(sum(v) / len(v), 1), "min": min(v), "max": max(v)}
                                      for name, v in sorted(self.lengths.items())}}


def _reason(text: str) -> str:
    """A short class of failure for the summary (the message without instance names)."""
    for marker in ("no plan for", "could not carry out", "does not reach the goal", "history completed", "no task of",
                   "nothing to do"):
        if marker in text:
            return marker
    return text


def _as_saved(scene: Scene, domain: DomainSpec) -> Scene:
    """The scene with its world as an episode file holds it (positions rounded to the millimetre), so that
    the oracle acts on exactly what a replay of the file starts from."""
    return replace(scene, world=world_from_dict(world_to_dict(scene.world), domain.ontology, scene.name))


def _attempt(rng: random.Random, seed: int, index: int, split: str, families: Sequence[str], domain: DomainSpec,
             planner: str, incidental: float = 0.0, attempt: int = 0) -> Episode:
    scene = _as_saved(generate_scene(rng.randrange(1_000_000), "kitchen", split), domain)
    avoid = unreachable(scene.floor_plan, scene.world, domain, REACH_LIMIT)
    task = sample_task(scene.world, rng, families, domain, avoid=avoid)
    steps = gold_steps(task, scene.world, rng, domain, avoid)
    if not steps:
        raise TaskError(f"`{task}`: nothing to do on this scene")
    incidentals = None if incidental <= 0 else Incidentals(
        incidental, random.Random(f"danli-incidental-{split}-{seed}-{index}-{attempt}"), lambda world: check_goal(task, world, domain))
    done = rng.randrange(1, len(steps)) if len(steps) > 1 and rng.random() < HISTORY_SHARE else 0
    history = OracleRun((), 0, 0)
    start = scene
    if done:
        sim = Simulator(scene, None, domain=domain)
        history = run_oracle(sim, scene.floor_plan, domain, [s.oracle for s in steps[:done]], planner, True, avoid, incidentals)
        start = _as_saved(Scene(scene.floor_plan, sim.world(), scene.name, split, scene.seed), domain)
    initial = check_goal(task, start.world, domain)
    if initial.success:
        raise OracleError(f"`{task}`: the history completed the task")
    sim = Simulator(start, None, domain=domain)
    future = run_oracle(sim, scene.floor_plan, domain, [s.oracle for s in steps[done:]], planner, avoid=avoid,
                        incidentals=incidentals)
    final = check_goal(task, sim.world(), domain)
    if not final.success:
        raise OracleError(f"`{task}`: the oracle's actions do not reach the goal ({'; '.join(final.unsatisfied[:3])})")
    name = f"{split}_{index:04d}"
    return Episode(
        instance_id=name, game_id=f"{split}_{seed}_{index:04d}", split=split, seed=seed, task=task,
        floor_plan=scene.floor_plan, world=start.world,
        dialog_history=make_dialog(task, steps, scene.world, domain, rng, done),
        driver_action_history=history.actions, driver_actions_future=future.actions,
        completed_subgoals=tuple(s.subgoal for s in steps[:done]), future_subgoals=tuple(s.subgoal for s in steps[done:]),
        init_goal_conditions_total=initial.total, init_goal_conditions_satisfied=initial.satisfied,
        extras={"scene": scene.name,
                "oracle_subgoals": {"completed": [[s.oracle.patient, s.oracle.predicate, s.oracle.destination] for s in steps[:done]],
                                    "future": [[s.oracle.patient, s.oracle.predicate, s.oracle.destination] for s in steps[done:]]},
                "oracle_failed_actions": future.failed_actions, "initial_world": world_to_dict(scene.world) if done else None,
                "step_ends": {"history": list(history.step_ends), "future": list(future.step_ends)},
                **({"tfd_dialog": [list(t) for t in _tfd_dialog(task, steps, scene, domain, name)]} if done else {}),
                **({} if incidentals is None else {"incidental": {
                    "probability": incidentals.probability, "history": [m.to_dict() for m in history.incidental],
                    "future": [m.to_dict() for m in future.incidental]}})},
    )


def _tfd_dialog(task: Task, steps: Sequence[GoldStep], scene: Scene, domain: DomainSpec, name: str) -> tuple[tuple[str, str], ...]:
    """The dialog of the whole game for TfD (nothing done yet), from its own seed so that the episode's own
    draws stay as they were."""
    return make_dialog(task, steps, scene.world, domain, random.Random(f"danli-tfd-dialog-{scene.name}-{name}"), 0)


def generate_episode(index: int, seed: int = 0, split: str = "seen", families: Sequence[str] = FAMILIES,
                     planner: str = REFERENCE_PLANNER, domain: DomainSpec | None = None, incidental: float = 0.0) -> Generated:
    """Episode `index` of the run `seed`; regenerated (next attempt) until its oracle reaches the goal.
    `incidental`: the probability of an incidental move before each gold step (0: none)."""
    spec = domain or load_domain("teach")
    check_families(families)
    check_probability(incidental)
    failures: list[str] = []
    for attempt in range(MAX_ATTEMPTS):
        rng = random.Random(f"danli-episode-{split}-{seed}-{index}-{attempt}")
        try:
            episode = _attempt(rng, seed, index, split, families, spec, planner, incidental, attempt)
        except (TaskError, OracleError) as error:
            log.info("episode %s_%04d attempt %d regenerated: %s", split, index, attempt, error)
            failures.append(str(error))
            continue
        extras = {**episode.extras, "attempts": attempt + 1, "regenerated_because": failures}
        return Generated(replace(episode, extras=extras), attempt + 1, tuple(failures))
    raise GenerationError(f"episode {split}_{index:04d} (seed {seed}): no attempt of {MAX_ATTEMPTS} reached its goal; "
                          f"last: {failures[-1]}")


def check_probability(incidental: float) -> None:
    """An incidental probability must lie in [0, 1]."""
    if not 0.0 <= incidental <= 1.0:
        raise GenerationError(f"incidental: expected a probability per gold step in [0, 1], found {incidental}; "
                              "0 (the default) makes no incidental moves")


def episode_path(out: Path, split: str, index: int) -> Path:
    return out / f"{split}_{index:04d}.json"


def _write(index: int, seed: int, split: str, families: Sequence[str], planner: str, out: Path,
           incidental: float = 0.0) -> Record:
    """Generate and write one episode: its index, task name, reference length, attempts and failures; run in workers."""
    made = generate_episode(index, seed, split, families, planner, incidental=incidental)
    save_episode(made.episode, episode_path(out, split, index))
    return {"index": index, "task": made.episode.task.name, "length": len(made.episode.driver_actions_future),
            "attempts": made.attempts, "failures": list(made.failures)}


class _Episodes:
    """The record store of a generation run: the episode files are the records (written by the workers), so
    this only counts them: those there before, and each new one as it comes."""

    def __init__(self, out: Path, kept: list[int], count: Callable[[Record], None]) -> None:
        self.out, self.kept, self.count = out, kept, count

    def __str__(self) -> str:
        return str(self.out)

    def earlier(self) -> list[Record]:
        return [{"index": index} for index in self.kept]

    def add(self, record: Record) -> None:
        self.count(record)


def generate_episodes(out: Path, n: int, seed: int = 0, split: str = "seen", families: Sequence[str] = FAMILIES,
                      planner: str = REFERENCE_PLANNER, progress: bool = True, workers: int = 1,
                      incidental: float = 0.0) -> GenerationSummary:
    """Write episodes 0..n-1 of the run into `out` (one file each, atomically), in `workers` processes;
    episodes already there and valid are kept, so an interrupted run resumes. Each episode depends only on
    its index, so the files are the same for any number of workers. `incidental`: see generate_episode."""
    check_families(families)
    check_probability(incidental)
    summary = GenerationSummary()
    start = time.perf_counter()
    todo, kept = [], []
    for index in range(n):
        path = episode_path(out, split, index)
        if path.is_file():
            try:
                episode = load_episode(path)
            except EpisodeError as error:
                log.warning("%s is not a valid episode, writing it again: %s", path, error)
            else:
                summary.resumed += 1
                kept.append(index)
                summary.add(episode.task.name, len(episode.driver_actions_future), 1)
                continue
        todo.append(index)
    bar = ProgressBar(n, n - len(todo), progress, unit="episodes", failure="regenerated")

    def record(made: Record) -> None:
        summary.written += 1
        summary.add(made["task"], made["length"], made["attempts"])
        summary.reasons.update(_reason(f) for f in made["failures"])
        bar.step(made["attempts"] > 1)

    jobs = [(index, (index, seed, split, families, planner, out, incidental)) for index in todo]
    try:
        run_resumable(jobs, _write, _Episodes(out, kept, record), lambda r: r["index"], workers)
    finally:
        bar.close()
        summary.seconds = time.perf_counter() - start
    return summary
