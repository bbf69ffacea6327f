"""The two ways in: a PDDL task (translate, then search) or a SAS+ task (search only), under one deadline."""

from __future__ import annotations

import errno
import math
import shutil
import tempfile
import time
from pathlib import Path

from danli_plan.planners.fast_downward import search as search_binary
from danli_plan.planners.fast_downward.exit_codes import (
    ANYTIME_ENDS,
    PLAN_FOUND_PARTIAL,
    SUCCESS,
    describe,
    status_of,
)
from danli_plan.planners.fast_downward.results import (
    FastDownwardResult,
    failure,
    read_plan,
    tail,
)
from danli_plan.planners.fast_downward.translator import translate, translator_modules


def run_fast_downward(
    domain_pddl: str,
    problem_pddl: str,
    search: str,
    *,
    timeout_s: float = 60.0,
    memory_mb: int = 4096,
    translate_options: tuple[str, ...] = (),
) -> FastDownwardResult:
    """Translate and solve a PDDL task with Fast Downward.

    Args:
        domain_pddl: the domain's PDDL text.
        problem_pddl: the problem's PDDL text.
        search: the search string given to ``downward --search``, e.g. :data:`LAMA_FIRST`,
            :data:`ASTAR_HMAX` or :data:`ASTAR_BLIND`.
        timeout_s: wall-clock limit in seconds over translation and search together.
        memory_mb: address-space limit of the search in MiB; the translation child may grow
            by as much beyond the address space it inherits from this process.
        translate_options: extra command-line options for the translator, e.g.
            ``("--keep-unimportant-variables",)``.

    Returns:
        The result; failures of the planner (bad PDDL, bad search string, limits) are reported
        in it, never raised.

    Raises:
        FileNotFoundError: Fast Downward (package ``up-fast-downward``) is not installed.
        ValueError: ``timeout_s`` or ``memory_mb`` is not positive.
    """
    if not timeout_s > 0:
        raise ValueError(f"timeout_s must be positive, got {timeout_s!r}")
    if memory_mb <= 0:
        raise ValueError(f"memory_mb must be positive, got {memory_mb!r}")
    binary = search_binary.downward_binary()
    translator = translator_modules()
    start = time.monotonic()
    deadline = start + timeout_s
    memory_bytes = int(memory_mb) * 1024 * 1024
    cpu_limit_s = math.ceil(timeout_s) + 1  # backstop only; the wall-clock deadline rules
    workdir = Path(tempfile.mkdtemp(prefix="danli-fd-"))
    try:
        domain_path = workdir / "domain.pddl"
        problem_path = workdir / "problem.pddl"
        sas_path = workdir / "output.sas"
        translate_log = workdir / "translate.log"
        domain_path.write_text(domain_pddl, encoding="utf-8")
        problem_path.write_text(problem_pddl, encoding="utf-8")
        arguments = [
            str(domain_path), str(problem_path), "--sas-file", str(sas_path), *translate_options
        ]

        code, signum, timed_out = translate(
            translator, arguments, translate_log, memory_bytes, cpu_limit_s, deadline
        )
        translate_s = time.monotonic() - start
        if timed_out:
            return failure(
                "timeout", translate_s, 0.0,
                f"timeout: the translator was still running after {timeout_s:g} s",
            )
        if code != SUCCESS or signum is not None:
            return failure(
                status_of(code, signum), translate_s, 0.0,
                describe("translator", code, signum, tail(translate_log)),
            )
        if not sas_path.is_file():
            return failure(
                "error", translate_s, 0.0,
                describe("translator", code, None, "wrote no SAS file; " + tail(translate_log)),
            )

        return RunningSearch(binary, search, workdir, sas_path, memory_bytes, deadline, timeout_s, translate_s).result()
    finally:
        shutil.rmtree(workdir, ignore_errors=True)


def run_search(sas: str, search: str, *, timeout_s: float = 60.0, memory_mb: int = 4096) -> FastDownwardResult:
    """Run only the search on a SAS+ task given as text (for tasks danli grounds itself)."""
    return start_search(sas, search, timeout_s=timeout_s, memory_mb=memory_mb).result()


def start_search(sas: str, search: str, *, timeout_s: float = 60.0, memory_mb: int = 4096) -> RunningSearch:
    """Start the search on a SAS+ task given as text and return at once: this process may work meanwhile (the
    in-process search races it) and then take the result or cancel it."""
    if not timeout_s > 0:
        raise ValueError(f"timeout_s must be positive, got {timeout_s!r}")
    start = time.monotonic()
    workdir = Path(tempfile.mkdtemp(prefix="danli-fd-"))
    try:
        sas_path = workdir / "output.sas"
        sas_path.write_text(sas, encoding="utf-8")
        return RunningSearch(search_binary.downward_binary(), search, workdir, sas_path, int(memory_mb) * 1024 * 1024,
                             start + timeout_s, timeout_s, 0.0)
    except BaseException:
        shutil.rmtree(workdir, ignore_errors=True)
        raise


class RunningSearch:
    """A search started on a SAS file in `workdir` (which it removes when done): `result` waits for it and reads
    its plan (asked again, it gives the same result), `cancel` stops it; `ended` says, without waiting, whether it
    has exited."""

    def __init__(self, binary: Path, search: str, workdir: Path, sas_path: Path, memory_bytes: int, deadline: float,
                 timeout_s: float, translate_s: float) -> None:
        self.binary, self.workdir, self.deadline, self.timeout_s, self.translate_s = binary, workdir, deadline, timeout_s, translate_s
        self.log_path = workdir / "search.log"
        self.plan_path = workdir / "sas_plan"
        self.started = time.monotonic()
        self._result: FastDownwardResult | None = None
        self.process = search_binary.start(binary, search, sas_path, self.plan_path, self.log_path, workdir, memory_bytes,
                                           math.ceil(timeout_s) + 1)

    def ended(self) -> bool:
        return not isinstance(self.process, search_binary.SearchProcess) or self.process.ended()

    def cancel(self) -> None:
        if isinstance(self.process, search_binary.SearchProcess):
            self.process.kill()
        shutil.rmtree(self.workdir, ignore_errors=True)

    def result(self) -> FastDownwardResult:
        if self._result is None:
            try:
                self._result = self._finish()
            finally:
                self.cancel()
        return self._result

    def _finish(self) -> FastDownwardResult:
        translate_s, timeout_s = self.translate_s, self.timeout_s
        if not isinstance(self.process, search_binary.SearchProcess):
            start_error = self.process
            out_of_memory = isinstance(start_error, OSError) and start_error.errno == errno.ENOMEM
            return failure(
                "memout" if out_of_memory else "error", translate_s, time.monotonic() - self.started,
                f"cannot start {self.binary}: {type(start_error).__name__}: {start_error}",
            )
        code, signum, timed_out = self.process.finish(self.deadline)
        search_s = time.monotonic() - self.started
        plan_path, search_log = self.plan_path, self.log_path
        anytime = read_plan(plan_path) if timed_out or code in ANYTIME_ENDS else None
        if anytime is not None:  # an anytime search's best plan so far: it ended on its bound, or the deadline stopped it
            plan, cost = anytime
            return FastDownwardResult("solved", plan, cost, translate_s, search_s, "")
        if timed_out:
            return failure(
                "timeout", translate_s, search_s,
                f"timeout: the search was still running when the {timeout_s:g} s limit ran out",
            )
        if code == SUCCESS or code in PLAN_FOUND_PARTIAL:
            found = read_plan(plan_path)
            if found is not None:
                plan, cost = found
                return FastDownwardResult("solved", plan, cost, translate_s, search_s, "")
            return failure(
                "error", translate_s, search_s,
                describe("search", code, None, "but no plan file; " + tail(search_log)),
            )
        return failure(
            status_of(code, signum), translate_s, search_s,
            describe("search", code, signum, tail(search_log)),
        )
