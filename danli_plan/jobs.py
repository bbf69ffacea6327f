"""Resumable batch work: run independent jobs in local worker processes or on Ray, append each record to a
JSONL file (or write it to a file of its own) as it comes, and on a rerun skip the jobs whose records are there
already.

Used by `danli compare` (planner comparisons), `danli eval` (agent evaluation) and `danli teach plan`; an interrupted run loses at
most the records in flight, and a line cut off by the interruption is dropped before new ones are appended.

Local workers are started by a fork server, never forked from the caller: a caller that has loaded a model has
torch's thread pool running, and a child forked from it can wait forever on a lock one of those threads held.
Each worker dies with the fork server, which dies with the caller, whatever the signal. SIGINT or SIGTERM ends
a run cleanly: the workers are killed and reaped, their temporary files removed, the records so far are kept,
and `RunInterrupted` says how to resume.
"""

from __future__ import annotations

import contextlib
import functools
import json
import logging
import multiprocessing
import os
import signal
import threading
from collections.abc import Callable, Hashable, Iterator, Mapping, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from pathlib import Path
from types import FrameType
from typing import Any, Protocol

from danli_plan.errors import BackendError, DanliError, RunInterrupted, did_you_mean
from danli_plan.files import atomic_write, read_json
from danli_plan.progress_bar import ProgressBar
from danli_plan.sandbox import arm_parent_death_signal, die_with
from danli_plan.sandbox.scratch import owned_scratch, use_scratch

Record = dict[str, Any]
log = logging.getLogger(__name__)
BACKENDS = ("local", "ray")


def check_backend(backend: str) -> None:
    """A BackendError unless `backend` is a known one and, for Ray, installed."""
    if backend not in BACKENDS:
        raise BackendError(f"unknown backend `{backend}`; known: {', '.join(BACKENDS)}{did_you_mean(backend, BACKENDS)}")
    if backend == "ray":
        try:
            import ray  # noqa: F401
        except ImportError:
            raise BackendError("backend `ray` needs Ray: pip install 'danli[ray]' (or pip install ray)") from None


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


class RecordStore(Protocol):
    """Where `run_resumable` keeps records: those of earlier runs, and each new one as it comes."""

    def earlier(self) -> list[Record]: ...

    def add(self, record: Record) -> None: ...


class JsonlRecords:
    """One JSONL file, a line per record appended as it comes; a line cut off by an interruption is dropped."""

    def __init__(self, path: Path) -> None:
        self.path = path

    def earlier(self) -> list[Record]:
        self.path.parent.mkdir(parents=True, exist_ok=True)
        records = done_records(self.path)
        if not records:
            self.path.write_text("")
        elif not self.path.read_text().endswith("\n"):
            atomic_write(self.path, "".join(json.dumps(r) + "\n" for r in records))
        return records

    def __str__(self) -> str:
        return str(self.path)

    def add(self, record: Record) -> None:
        with self.path.open("a") as sink:
            sink.write(json.dumps(record) + "\n")


class RecordFiles:
    """One JSON file per record, at `paths[key(record)]`, each written whole; a record whose key has no path
    is not kept (with no paths at all, nothing is written and nothing resumed)."""

    def __init__(self, paths: Mapping[Hashable, Path], key: Callable[[Record], Hashable]) -> None:
        self.paths, self.key = paths, key

    def __str__(self) -> str:
        folders = sorted({str(path.parent) for path in self.paths.values()})
        return ", ".join(folders) or "no files"

    def earlier(self) -> list[Record]:
        records = []
        for path in (p for p in dict.fromkeys(self.paths.values()) if p.is_file()):
            try:
                records.append(read_json(path, DanliError, "record"))
            except DanliError as error:  # a record file broken since: its job runs again and rewrites it
                log.warning("%s", error)
        return records

    def add(self, record: Record) -> None:
        path = self.paths.get(self.key(record))
        if path is not None:
            atomic_write(path, json.dumps(record, indent=1) + "\n")


def run_resumable(jobs: Sequence[tuple[Hashable, tuple[Any, ...]]], work: Callable[..., Record],
                  results: Path | RecordStore, record_key: Callable[[Record], Hashable], workers: int = 1,
                  backend: str = "local", progress: BatchProgress | None = None,
                  crashed: Callable[[tuple[Any, ...], str], Record] | None = None) -> list[Record]:
    """Run `work(*args)` for each (key, args) job whose key no record in `results` (a JSONL file, or another
    store) has; return every record, earlier ones first.

    `work` must be a module-level function (it is pickled to the workers) that never raises. On Ray, a job
    whose worker dies is retried once, then recorded as `crashed(args, reason)` (without `crashed`, the run
    stops with a BackendError).
    """
    check_backend(backend)
    store = JsonlRecords(results) if isinstance(results, Path) else results
    records = store.earlier()
    done = {record_key(r) for r in records}
    pending = [args for key, args in jobs if key not in done]
    run = functools.partial(_run_ray, crashed=crashed) if backend == "ray" else _run_local
    if progress is not None:
        progress.begin(len(pending) + len(done), len(done))
    try:
        with termination_as_interrupt():
            for record in run(work, pending, workers):
                store.add(record)
                records.append(record)
                if progress is not None:
                    progress.step(record)
    except KeyboardInterrupt as stop:
        raise interrupted(stop, f"{len(records)} records kept in {store}; run the same command again to resume") from None
    finally:
        if progress is not None:
            progress.close()
    return records


class Terminated(KeyboardInterrupt):
    """SIGTERM, raised in the main thread as a KeyboardInterrupt so that the run unwinds and cleans up."""

    def __init__(self, signum: int) -> None:
        super().__init__(signum)
        self.signum = signum


def interrupted(stop: KeyboardInterrupt, kept: str) -> RunInterrupted:
    """The error that ends a run stopped by SIGINT or SIGTERM: which signal, what was kept (and how to resume)."""
    signum = stop.signum if isinstance(stop, Terminated) else signal.SIGINT
    return RunInterrupted(f"interrupted by {signal.Signals(signum).name}: {kept}", 128 + signum)


@contextlib.contextmanager
def termination_as_interrupt() -> Iterator[None]:
    """Within it, SIGTERM (in the main thread) raises `Terminated`, a KeyboardInterrupt, as SIGINT does."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def terminate(signum: int, frame: FrameType | None) -> None:
        raise Terminated(signum)

    previous = signal.signal(signal.SIGTERM, terminate)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


def _run_local(work: Callable[..., Record], jobs: list[tuple[Any, ...]], workers: int) -> Iterator[Record]:
    if not jobs:
        return
    if workers <= 1:
        for args in jobs:
            yield work(*args)
        return
    with (owned_scratch("danli-workers-") as scratch,
          ProcessPoolExecutor(max_workers=workers, mp_context=_worker_context(), initializer=_arm_worker,
                              initargs=(os.getpid(), scratch)) as pool):
        pending: set[Future[Record]] = {pool.submit(work, *args) for args in jobs}
        try:
            while pending:
                finished, pending = wait(pending, return_when=FIRST_COMPLETED)
                for future in finished:
                    yield future.result()
        except BaseException:
            # No cancel() first: the pool's own thread then fails the queued futures when it sees the workers die
            # (a cancelled one would make it raise InvalidStateError and print a traceback).
            _kill_workers(pool)
            raise


def _kill_workers(pool: ProcessPoolExecutor) -> None:
    """Kill and reap the pool's workers now, rather than wait for the jobs they are running."""
    workers = list((getattr(pool, "_processes", None) or {}).values())
    for process in workers:
        process.kill()
    for process in workers:
        process.join()


def _worker_context() -> multiprocessing.context.BaseContext:
    """A start method whose workers do not inherit the caller's threads: the fork server where there is one."""
    methods = multiprocessing.get_all_start_methods()
    return multiprocessing.get_context("forkserver" if "forkserver" in methods else "spawn")


def _arm_worker(caller: int, scratch: str) -> None:
    """Run in each worker as it starts: die when the process that started it (the fork server) or the caller
    dies, leave SIGINT and SIGTERM (a Ctrl-C or a scheduler's signal reaches the whole process group) to the
    caller, which kills the workers, and make temporary files in the caller's `scratch`, which the caller removes
    (a killed worker's planner files with it)."""
    arm_parent_death_signal()()
    use_scratch(scratch)
    die_with(caller)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_IGN)


def _run_ray(work: Callable[..., Record], jobs: list[tuple[Any, ...]], workers: int,
             crashed: Callable[[tuple[Any, ...], str], Record] | None = None) -> Iterator[Record]:
    import ray

    if not jobs:
        return
    started = not ray.is_initialized()
    if started and os.environ.get("RAY_ADDRESS"):
        # Joining a cluster: its resources are the cluster's, and Ray refuses num_cpus here.
        ray.init(log_to_driver=False)
    elif started:
        ray.init(num_cpus=max(1, workers), include_dashboard=False, log_to_driver=False)
    try:
        remote: Any = ray.remote(max_retries=1)(work)
        pending = {remote.remote(*args): args for args in jobs}
        while pending:
            finished, _ = ray.wait(list(pending), num_returns=1)
            args = pending.pop(finished[0])
            try:
                yield ray.get(finished[0])
            except ray.exceptions.RayError as error:
                reason = f"the worker died twice ({type(error).__name__})"
                if crashed is None:
                    raise BackendError(f"backend `ray`: {reason}; see the Ray logs of the cluster") from None
                yield crashed(args, reason)
    finally:
        if started:
            ray.shutdown()


class BatchProgress:
    """The progress bar of a batch: records done of all, and how many of them count as failed."""

    def __init__(self, unit: str, failed: Callable[[Record], bool], failed_label: str, enabled: bool = True) -> None:
        self.unit, self.failed_of, self.failed_label, self.enabled = unit, failed, failed_label, enabled
        self.bar: ProgressBar | None = None

    def begin(self, total: int, done: int) -> None:
        self.bar = ProgressBar(total, done, self.enabled, self.unit, self.failed_label)

    def step(self, record: Record) -> None:
        if self.bar is not None:
            self.bar.step(failed=bool(self.failed_of(record)))

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
