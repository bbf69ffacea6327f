"""Run every planner on every task, in worker processes (or on Ray), appending each result as it
comes to `results.jsonl` so that an interrupted comparison resumes where it stopped."""

from __future__ import annotations

import json
import multiprocessing
import sys
import time
from collections.abc import Callable, Iterator
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from pathlib import Path
from typing import Any

from danli_plan.comparison.problems import SubgoalTask, Task
from danli_plan.errors import DanliError, PlannerError
from danli_plan.files import atomic_write

Record = dict[str, Any]
BACKENDS = ("local", "ray")


def run_job(task: Task, planner: str, timeout_s: float) -> Record:
    """Plan one task with one planner; never raises: a failure is a record with its reason."""
    from danli_plan.domain import load_domain
    from danli_plan.planners import get_planner
    from danli_plan.planning import plan_pddl, plan_subgoals
    from danli_plan.subgoal import parse_subgoal
    from danli_plan.world_io import world_from_dict

    start = time.perf_counter()
    record: Record = {"problem": task.name, "planner": planner}
    try:
        engine = get_planner(planner)
        if isinstance(task, SubgoalTask):
            domain = load_domain(task.domain)
            world = world_from_dict(task.world, domain.ontology, task.name)
            subgoals = [s for text in task.subgoals for s in parse_subgoal(text)]
            result, _ = plan_subgoals(domain, world, subgoals, engine, prune=task.prune, timeout_s=timeout_s)
        else:
            result = plan_pddl(task.domain_path, task.problem_path, engine, timeout_s=timeout_s)
        record.update(status=result.status, cost=result.cost, length=len(result.plan) if result.solved else None,
                      kept=result.kept_objects, total=result.total_objects, message=result.message.splitlines()[0] if result.message else "")
    except DanliError as error:
        record.update(status="error", cost=None, length=None, message=str(error))
    except Exception as error:  # noqa: BLE001 - a crashing planner is a recorded failure, not the end of the comparison
        record.update(status="error", cost=None, length=None, message=f"{type(error).__name__}: {error}")
    record["time_s"] = time.perf_counter() - start
    return record


def done_records(results: Path) -> list[Record]:
    """The records of an earlier run (a truncated last line, from an interruption, is skipped)."""
    if not results.is_file():
        return []
    records = []
    for line in results.read_text().splitlines():
        try:
            records.append(json.loads(line))
        except json.JSONDecodeError:
            continue
    return records


def run_comparison(tasks: list[Task], planners: list[str], out: Path, timeout_s: float = 60.0, workers: int = 1,
                   backend: str = "local", progress: bool = True) -> list[Record]:
    """All (task, planner) pairs not yet in `out/results.jsonl`; returns every record, old and new."""
    if backend not in BACKENDS:
        raise PlannerError(f"unknown backend `{backend}`; known: {', '.join(BACKENDS)}")
    out.mkdir(parents=True, exist_ok=True)
    results = out / "results.jsonl"
    records = done_records(results)
    if results.is_file() and not results.read_text().endswith("\n"):
        atomic_write(results, "".join(json.dumps(r) + "\n" for r in records))  # drop a line cut off by an interruption
    done = {(r["problem"], r["planner"]) for r in records}
    jobs = [(t, p) for t in tasks for p in planners if (t.name, p) not in done]
    run = _run_ray if backend == "ray" else _run_local
    with results.open("a") as sink:
        bar = _Progress(len(jobs) + len(done), len(done), progress)
        for record in run(jobs, timeout_s, workers):
            sink.write(json.dumps(record) + "\n")
            sink.flush()
            records.append(record)
            bar.step(record)
        bar.close()
    return records


def _run_local(jobs: list[tuple[Task, str]], timeout_s: float, workers: int) -> Iterator[Record]:
    if not jobs:
        return
    with ProcessPoolExecutor(max_workers=max(1, workers), mp_context=multiprocessing.get_context("fork")) as pool:
        pending: set[Future[Record]] = {pool.submit(run_job, task, planner, timeout_s) for task, planner in jobs}
        try:
            while pending:
                finished, pending = wait(pending, return_when=FIRST_COMPLETED)
                for future in finished:
                    yield future.result()
        except BaseException:
            for future in pending:
                future.cancel()
            raise


def _run_ray(jobs: list[tuple[Task, str]], timeout_s: float, workers: int) -> Iterator[Record]:
    try:
        import ray
    except ImportError:
        raise PlannerError("backend `ray` needs Ray: pip install 'danli[ray]' (or pip install ray)") from None
    started = not ray.is_initialized()
    if started:  # a local instance; an address in RAY_ADDRESS makes it join that cluster instead
        ray.init(num_cpus=max(1, workers), include_dashboard=False, log_to_driver=False)
    try:
        remote: Callable[..., Any] = ray.remote(run_job)
        pending = [remote.remote(task, planner, timeout_s) for task, planner in jobs]  # type: ignore[attr-defined]
        while pending:
            finished, pending = ray.wait(pending, num_returns=1)
            yield ray.get(finished[0])
    finally:
        if started:
            ray.shutdown()


class _Progress:
    """A one-line progress bar on stderr: jobs done of all, and how many failed."""

    def __init__(self, total: int, done: int, enabled: bool) -> None:
        self.total, self.done, self.failed = total, done, 0
        self.enabled = enabled and total > 0
        self.start = time.perf_counter()
        self._draw()

    def step(self, record: Record) -> None:
        self.done += 1
        self.failed += record["status"] != "solved"
        self._draw()

    def _draw(self) -> None:
        if not self.enabled:
            return
        width = 30
        filled = int(width * self.done / self.total)
        elapsed = time.perf_counter() - self.start
        sys.stderr.write(f"\r[{'#' * filled}{'.' * (width - filled)}] {self.done}/{self.total} jobs, "
                         f"{self.failed} without a plan, {elapsed:.0f} s")
        sys.stderr.flush()

    def close(self) -> None:
        if self.enabled:
            sys.stderr.write("\n")
