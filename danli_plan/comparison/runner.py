"""Run every planner on every task, in worker processes (or on Ray), appending each result as it
comes to `results.jsonl` so that an interrupted comparison resumes where it stopped (danli_plan.jobs)."""

from __future__ import annotations

import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from danli_plan.comparison.problems import SubgoalTask, Task
from danli_plan.errors import DanliError
from danli_plan.jobs import BACKENDS, BatchProgress, Record, run_resumable

__all__ = ["BACKENDS", "run_comparison", "run_job"]


def run_job(task: Task, planner: str, timeout_s: float) -> Record:
    """Plan one task with one planner; never raises: a failure is a record with its reason. Every job grounds
    afresh: the planners of one task run one after the other in a worker, and the first must not pay the
    grounding that the others reuse (`pddl/static_cache.py`)."""
    from danli_plan.domain import load_domain
    from danli_plan.pddl.grounder import STATIC_GROUNDINGS
    from danli_plan.planners import get_planner
    from danli_plan.planning import plan_pddl, plan_subgoals
    from danli_plan.subgoal import parse_subgoal
    from danli_plan.world_io import world_from_dict

    STATIC_GROUNDINGS.clear()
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
                      kept=result.kept_objects, total=result.total_objects, message=one_line(result.message),
                      details=result.details)
    except DanliError as error:
        record.update(status="error", cost=None, length=None, message=str(error))
    except Exception as error:  # noqa: BLE001 - a crashing planner is a recorded failure, not the end of the comparison
        record.update(status="error", cost=None, length=None, message=f"{type(error).__name__}: {error}")
    record["time_s"] = time.perf_counter() - start
    return record


MESSAGE_LIMIT = 600
"""The most characters of a planner's message a record keeps (an engine's log tail is enough to say why)."""


def one_line(message: str) -> str:
    """A planner's message on one line for the record: its lines joined with " | ", at most `MESSAGE_LIMIT`
    characters (a multi-line error keeps its details rather than its first line only)."""
    text = " | ".join(line.strip() for line in message.splitlines() if line.strip())
    return text if len(text) <= MESSAGE_LIMIT else text[:MESSAGE_LIMIT - 1] + "…"


def run_comparison(tasks: Sequence[Task], planners: Sequence[str], out: Path, timeout_s: float = 60.0, workers: int = 1,
                   backend: str = "local", progress: bool = True) -> list[Record]:
    """All (task, planner) pairs not yet in `out/results.jsonl`; returns every record, old and new."""
    jobs = [((t.name, p), (t, p, timeout_s)) for t in tasks for p in planners]
    bar = BatchProgress("jobs", lambda r: r["status"] != "solved", "without a plan", enabled=progress)
    return run_resumable(jobs, run_job, out / "results.jsonl", lambda r: (r["problem"], r["planner"]), workers, backend, bar,
                         crashed=crashed_job)


def crashed_job(args: tuple[Any, ...], reason: str) -> Record:
    """The record of a job whose worker died (on Ray, after its retry): an error, timed at 0 s."""
    task, planner = args[0], args[1]
    return {"problem": task.name, "planner": planner, "status": "error", "cost": None, "length": None,
            "message": reason, "time_s": 0.0}
