"""Run Fast Downward on PDDL given as strings, with as little overhead as the platform allows.

The Fast Downward driver (``fast-downward.py``) costs about a quarter of a second even on a tiny
task, most of it starting a fresh Python interpreter for the translator and importing it.  This
module avoids that:

* the translator (``fast_downward.translate``, shipped by the ``up-fast-downward`` package) is
  imported into *this* process once, on first use, and kept, together with its argument parser
  (building that costs ~2 ms);
* every translation runs in a child process **forked** from this process, so it starts with the
  translator already imported and with pristine translator module state (the translator keeps a
  few module-level globals: ``options.options``, two counters in ``translate.main`` and the set
  of printed warnings in ``pddl_parser.warning``; the parent never translates, and each child
  resets them again before translating);
* the child writes the SAS+ task to a file in a private temporary directory; the ``downward``
  search binary is then started in its own session (process group) with that file on its stdin
  and ``--internal-plan-file`` pointing into the same directory.

One wall-clock deadline covers translation and search together.  When it passes, the translation
child is killed (``SIGKILL``) or the search's whole process group is killed (``os.killpg``), and
reaped, so no process is left behind.  Both processes also get an ``RLIMIT_CPU`` backstop a
second past the deadline (so they die even if this process is killed before it can clean up) and,
on Linux, a parent-death signal.  Memory is limited with ``RLIMIT_AS``: the search gets
``memory_mb`` of address space; the translation child may grow by ``memory_mb`` beyond the
address space it inherits from this process (an absolute limit would make every translation fail
in a parent that has, say, a GPU library mapped with many GiB of virtual memory).

Waiting uses a pidfd (Linux >= 5.3) with ``select`` so a process's exit is noticed at once rather
than on the next tick of a polling loop (``Popen.wait(timeout=...)`` polls with a back-off of up
to 50 ms, which would dominate a 10 ms search).  Other platforms fall back to short polling.

Exit codes (driver/returncodes.py of the bundled Fast Downward 26.6): 0 solved; 1-3 (plan found,
then out of memory/time, anytime searches) solved if a plan file exists; 10-13 unsolvable (12,
"search ended without a plan", is reported as unsolvable even for incomplete searches); 20/22/24
memout; 21/23 timeout; anything else, or death by a signal, error (SIGXCPU from the CPU backstop:
timeout).  This version has no exit code 25.

Caveats: ``os.fork`` (and the ``preexec_fn`` that sets the search's limits) in a process with
other threads running is only safe because the child does nothing but set limits and run the
pure-Python translator or ``exec``; it never logs or takes locks that another thread may have
held at the moment of the fork.  POSIX only (uses ``fork``, ``resource``, process groups).
"""

from __future__ import annotations

import argparse
import ctypes
import ctypes.util
import errno
import gc
import importlib
import importlib.util
import logging
import math
import os
import resource
import select
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
import traceback
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType
from typing import NamedTuple, NoReturn

__all__ = [
    "ASTAR_BLIND",
    "ASTAR_HMAX",
    "LAMA_FIRST",
    "FastDownwardResult",
    "downward_binary",
    "run_fast_downward",
    "run_search",
]

_LOG = logging.getLogger(__name__)

# The driver's "lama-first" alias (driver/aliases.py of the bundled Fast Downward 26.6):
#   let(hlm, eval_modify_costs(landmark_sum(
#           lm_factory=lm_reasonable_orders_hps(lm_rhw()),pref=false),
#           cost_type=one),
#   let(hff, eval_modify_costs(ff(),cost_type=one),
#   lazy_greedy([hff,hlm],preferred=[hff,hlm],cost_type=one,reopen_closed=false)))
# mirrored with axioms=approximate_negative on each heuristic.  This version has no
# ``transform=adapt_costs(one)`` keyword on heuristics (the binary answers "Unknown keyword
# argument: transform", exit code 33); unit costs for the heuristics come from wrapping them in
# ``eval_modify_costs(..., cost_type=one)`` as the alias does.
LAMA_FIRST = (
    "let(hlm, eval_modify_costs(landmark_sum(lm_factory=lm_reasonable_orders_hps(lm_rhw()), "
    "pref=false, axioms=approximate_negative), cost_type=one), "
    "let(hff, eval_modify_costs(ff(axioms=approximate_negative), cost_type=one), "
    "lazy_greedy([hff, hlm], preferred=[hff, hlm], cost_type=one, reopen_closed=false)))"
)
"""Greedy LAMA (first iteration of LAMA 2011) with approximate negative axioms; not optimal."""

ASTAR_HMAX = "astar(hmax(axioms=approximate_negative))"
"""A* with h^max (admissible; optimal plans)."""

ASTAR_BLIND = "astar(blind())"
"""A* with the blind heuristic (optimal plans; for tiny tasks and testing)."""

# Exit codes of driver/returncodes.py (Fast Downward 26.6).
_SUCCESS = 0
_PLAN_FOUND_PARTIAL = {1, 2, 3}  # plan found, then out of memory and/or time (anytime search)
_UNSOLVABLE = {10, 11, 12, 13}
_MEMOUT = {20, 22, 24}
_TIMEOUT = {21, 23}
_TRANSLATE_OUT_OF_MEMORY = 20
_TRANSLATE_CRITICAL_ERROR = 30
_TRANSLATE_INPUT_ERROR = 31
_TRANSLATE_EXIT_CODE_MEANINGS = {
    0: "success",
    1: "error",
    2: "bad translator options",
    10: "translator proved the task unsolvable",
    20: "translator ran out of memory",
    21: "translator ran out of time",
    30: "translator critical error",
    31: "translator input error",
}
_SEARCH_EXIT_CODE_MEANINGS = {
    0: "success",
    1: "plan found, then out of memory",
    2: "plan found, then out of time",
    3: "plan found, then out of memory and time",
    11: "search proved the task unsolvable",
    12: "search ended without a plan (unsolvable or incomplete search)",
    13: "search proved the task unsolvable within the cost bound",
    22: "search ran out of memory",
    23: "search ran out of time",
    24: "search ran out of memory and time",
    32: "search critical error",
    33: "search input error (bad search string or SAS file)",
    34: "search configuration unsupported",
    35: "driver critical error",
    36: "driver input error",
    37: "driver unsupported",
}
_LOG_TAIL_LINES = 12

_translator_lock = threading.Lock()
_translator: _Translator | None = None
_binary: Path | None = None


@dataclass(frozen=True)
class FastDownwardResult:
    """The outcome of one Fast Downward run.

    Attributes:
        status: ``"solved"``, ``"unsolvable"``, ``"timeout"``, ``"memout"`` or ``"error"``.
        plan: the plan's actions as the plan file has them, without parentheses and lowercased
            by Fast Downward, e.g. ``"goto start mug_0"``; empty unless solved.
        cost: the cost from the plan file's ``; cost = N`` line; ``None`` unless solved.
        translate_s: wall-clock seconds from the call to the end of translation (writing the
            inputs, forking, translating, reaping the child).
        search_s: wall-clock seconds spent in the search binary (0.0 if it never ran).
        message: empty when solved; otherwise why not: the exit code's meaning and the last
            lines of the translator's or the search's log.
    """

    status: str
    plan: tuple[str, ...]
    cost: float | None
    translate_s: float
    search_s: float
    message: str

    @property
    def solved(self) -> bool:
        """Whether a plan was found."""
        return self.status == "solved"


def downward_binary() -> Path:
    """Locate the Fast Downward search binary shipped by the ``up-fast-downward`` package.

    The package is located with :func:`importlib.util.find_spec`, so its (heavy) ``__init__``,
    which imports unified-planning, is not executed.

    Raises:
        FileNotFoundError: the package ``up-fast-downward`` is not installed, or it holds no
            executable ``downward/builds/release/bin/downward``.
    """
    global _binary
    if _binary is not None:
        return _binary
    try:
        spec = importlib.util.find_spec("up_fast_downward")
    except (ImportError, ValueError):
        spec = None
    if spec is None or not spec.submodule_search_locations:
        raise FileNotFoundError(
            "Fast Downward is not installed: the Python package up-fast-downward is missing "
            "(pip install up-fast-downward)"
        )
    for location in spec.submodule_search_locations:
        candidate = Path(location) / "downward" / "builds" / "release" / "bin" / "downward"
        if candidate.is_file() and os.access(candidate, os.X_OK):
            _binary = candidate
            return candidate
    raise FileNotFoundError(
        "the package up-fast-downward is installed but holds no executable search binary at "
        f"downward/builds/release/bin/downward under {list(spec.submodule_search_locations)}; "
        "reinstall up-fast-downward"
    )


class _Translator(NamedTuple):
    """The translator modules this module drives (imported once, kept)."""

    main: ModuleType
    options: ModuleType
    pddl_parser: ModuleType
    warning: ModuleType
    # The translator's argument parser, built once: building it costs ~2 ms, parsing with it
    # ~0.1 ms.  Parsing happens in the child, where argparse's errors (usage text, exit 2)
    # end up in the translation log.
    arg_parser: argparse.ArgumentParser


def _translator_arg_parser(options: ModuleType) -> argparse.ArgumentParser:
    saved_argv = sys.argv
    try:
        # argparse (via options.infer_prog) names the program after sys.argv[0]; embedded
        # interpreters may have an empty sys.argv.
        sys.argv = ["translate.py"]
        parser: argparse.ArgumentParser = options.get_arg_parser()
    finally:
        sys.argv = saved_argv
    parser.prog = "translate.py"
    return parser


def _translator_modules() -> _Translator:
    """The translator modules, imported on first use and kept."""
    global _translator
    if _translator is None:
        with _translator_lock:
            if _translator is None:
                try:
                    # import_module, not attribute access: the package's __init__ rebinds the
                    # name ``main`` to the function ``main.main``.
                    options = importlib.import_module("fast_downward.translate.options")
                    translator = _Translator(
                        importlib.import_module("fast_downward.translate.main"),
                        options,
                        importlib.import_module("fast_downward.translate.pddl_parser"),
                        importlib.import_module("fast_downward.translate.pddl_parser.warning"),
                        _translator_arg_parser(options),
                    )
                except ImportError as error:
                    raise FileNotFoundError(
                        "the Fast Downward translator (fast_downward.translate) cannot be "
                        f"imported: {error}; install the package up-fast-downward"
                    ) from error
                _translator = translator
    return _translator


def _reset_translator_state(translator: _Translator) -> None:
    """Put back the translator's module-level state that a translation changes."""
    translator.main.simplified_effect_condition_counter = 0
    translator.main.added_implied_precondition_counter = 0
    translator.warning.printed_warnings.clear()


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
    binary = downward_binary()
    translator = _translator_modules()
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

        code, signum, timed_out = _translate(
            translator, arguments, translate_log, memory_bytes, cpu_limit_s, deadline
        )
        translate_s = time.monotonic() - start
        if timed_out:
            return _failure(
                "timeout", translate_s, 0.0,
                f"timeout: the translator was still running after {timeout_s:g} s",
            )
        if code != _SUCCESS or signum is not None:
            return _failure(
                _status(code, signum), translate_s, 0.0,
                _describe("translator", code, signum, _tail(translate_log)),
            )
        if not sas_path.is_file():
            return _failure(
                "error", translate_s, 0.0,
                _describe("translator", code, None, "wrote no SAS file; " + _tail(translate_log)),
            )

        return _run_search(binary, search, workdir, sas_path, memory_bytes, cpu_limit_s, deadline, timeout_s, translate_s)
    finally:
        shutil.rmtree(workdir, ignore_errors=True)


def run_search(sas: str, search: str, *, timeout_s: float = 60.0, memory_mb: int = 4096) -> FastDownwardResult:
    """Run only the search on a SAS+ task given as text (for tasks danli grounds itself)."""
    if not timeout_s > 0:
        raise ValueError(f"timeout_s must be positive, got {timeout_s!r}")
    binary = downward_binary()
    start = time.monotonic()
    workdir = Path(tempfile.mkdtemp(prefix="danli-fd-"))
    try:
        sas_path = workdir / "output.sas"
        sas_path.write_text(sas, encoding="utf-8")
        return _run_search(binary, search, workdir, sas_path, int(memory_mb) * 1024 * 1024,
                           math.ceil(timeout_s) + 1, start + timeout_s, timeout_s, 0.0)
    finally:
        shutil.rmtree(workdir, ignore_errors=True)


def _run_search(binary: Path, search: str, workdir: Path, sas_path: Path, memory_bytes: int, cpu_limit_s: int,
                deadline: float, timeout_s: float, translate_s: float) -> FastDownwardResult:
    """Search a SAS file in `workdir` and read the plan it writes."""
    search_log = workdir / "search.log"
    plan_path = workdir / "sas_plan"
    search_start = time.monotonic()
    code, signum, timed_out, start_error = _search(
        binary, search, sas_path, plan_path, search_log, workdir,
        memory_bytes, cpu_limit_s, deadline,
    )
    search_s = time.monotonic() - search_start
    if start_error is not None:
        out_of_memory = isinstance(start_error, OSError) and start_error.errno == errno.ENOMEM
        return _failure(
            "memout" if out_of_memory else "error", translate_s, search_s,
            f"cannot start {binary}: {type(start_error).__name__}: {start_error}",
        )
    if timed_out:
        return _failure(
            "timeout", translate_s, search_s,
            f"timeout: the search was still running when the {timeout_s:g} s limit ran out",
        )
    if code == _SUCCESS or code in _PLAN_FOUND_PARTIAL:
        found = _read_plan(plan_path)
        if found is not None:
            plan, cost = found
            return FastDownwardResult("solved", plan, cost, translate_s, search_s, "")
        return _failure(
            "error", translate_s, search_s,
            _describe("search", code, None, "but no plan file; " + _tail(search_log)),
        )
    return _failure(
        _status(code, signum), translate_s, search_s,
        _describe("search", code, signum, _tail(search_log)),
    )


def _status(code: int | None, signum: int | None) -> str:
    """The result status for a failed translator or search process."""
    if signum == signal.SIGXCPU:  # the CPU-time backstop
        return "timeout"
    if signum is not None:
        return "error"
    if code in _UNSOLVABLE:
        return "unsolvable"
    if code in _MEMOUT:
        return "memout"
    if code in _TIMEOUT:
        return "timeout"
    return "error"


def _failure(status: str, translate_s: float, search_s: float, message: str) -> FastDownwardResult:
    _LOG.debug("Fast Downward: %s: %s", status, message)
    return FastDownwardResult(status, (), None, translate_s, search_s, message)


def _describe(component: str, code: int | None, signum: int | None, tail: str) -> str:
    if signum is not None:
        try:
            name = signal.Signals(signum).name
        except ValueError:
            name = str(signum)
        head = f"{component} killed by signal {name}"
    else:
        meanings = (
            _TRANSLATE_EXIT_CODE_MEANINGS if component == "translator"
            else _SEARCH_EXIT_CODE_MEANINGS
        )
        meaning = meanings.get(code if code is not None else -1, "unknown exit code")
        head = f"{component} exit code {code} ({meaning})"
    return f"{head}: {tail}" if tail else head


def _tail(log_path: Path, lines: int = _LOG_TAIL_LINES) -> str:
    try:
        text = log_path.read_text(encoding="utf-8", errors="replace")
    except OSError:
        return ""
    kept = [line.rstrip() for line in text.splitlines() if line.strip()]
    return "\n".join(kept[-lines:])


def _read_plan(plan_path: Path) -> tuple[tuple[str, ...], float | None] | None:
    """Parse the plan file; an anytime search writes ``sas_plan.1``, ``sas_plan.2``, ... and the
    last one is the best."""
    path = plan_path
    if not path.is_file():
        numbered = sorted(
            (p for p in plan_path.parent.glob(plan_path.name + ".*") if p.suffix[1:].isdigit()),
            key=lambda p: int(p.suffix[1:]),
        )
        if not numbered:
            return None
        path = numbered[-1]
    try:
        text = path.read_text(encoding="utf-8", errors="replace")
    except OSError:
        return None
    actions: list[str] = []
    cost: float | None = None
    for raw in text.splitlines():
        line = raw.strip()
        if line.startswith("("):
            actions.append(line.strip("()").strip())
        elif line.startswith(";") and "cost" in line and "=" in line:
            value = line.split("=", 1)[1].split()
            if value:
                try:
                    cost = float(value[0])
                except ValueError:
                    cost = None
    return tuple(actions), cost


# ----------------------------------------------------------------------------------------------
# Process handling


def _wait(pid: int, deadline: float) -> tuple[int | None, int | None, bool]:
    """Wait for the child ``pid`` until ``deadline`` (``time.monotonic``); reap it.

    Returns ``(exit_code, signal, timed_out)``; on timeout the child is still running and not
    reaped.
    """
    pidfd: int | None = None
    if hasattr(os, "pidfd_open"):
        try:
            pidfd = os.pidfd_open(pid)
        except OSError:
            pidfd = None
    try:
        delay = 0.0005
        while True:
            waited_pid, status = os.waitpid(pid, os.WNOHANG)
            if waited_pid == pid:
                if os.WIFSIGNALED(status):
                    return None, os.WTERMSIG(status), False
                return os.waitstatus_to_exitcode(status), None, False
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                return None, None, True
            if pidfd is not None:
                select.select([pidfd], [], [], remaining)
            else:
                time.sleep(min(delay, remaining))
                delay = min(delay * 2, 0.005)
    finally:
        if pidfd is not None:
            os.close(pidfd)


def _kill_and_reap(pid: int, *, group: bool) -> None:
    try:
        if group:
            os.killpg(pid, signal.SIGKILL)
        else:
            os.kill(pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    try:
        os.waitpid(pid, 0)
    except ChildProcessError:
        pass


def _address_space_limit(extra_bytes: int, inherited_bytes: int) -> tuple[int, int]:
    soft, hard = resource.getrlimit(resource.RLIMIT_AS)
    limit = inherited_bytes + extra_bytes
    if hard != resource.RLIM_INFINITY:
        limit = min(limit, hard)
    return limit, hard


def _cpu_limit(seconds: int) -> tuple[int, int]:
    soft, hard = resource.getrlimit(resource.RLIMIT_CPU)
    if hard != resource.RLIM_INFINITY:
        return min(seconds, hard), hard
    return seconds, seconds + 1


_PR_SET_PDEATHSIG = 1


def _parent_death_signal_setter() -> Callable[[], None]:
    """A function that asks Linux to SIGKILL the calling process when its parent dies (no-op
    elsewhere).  Resolved in the parent so the child does no lookup."""
    if not sys.platform.startswith("linux"):
        return lambda: None
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6", use_errno=True)
        prctl = libc.prctl
    except (OSError, AttributeError):
        return lambda: None

    def set_pdeathsig() -> None:
        prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)

    return set_pdeathsig


_set_pdeathsig: Callable[[], None] | None = None


def _pdeathsig() -> Callable[[], None]:
    global _set_pdeathsig
    if _set_pdeathsig is None:
        _set_pdeathsig = _parent_death_signal_setter()
    return _set_pdeathsig


def _translate(
    translator: _Translator,
    arguments: list[str],
    log_path: Path,
    memory_bytes: int,
    cpu_limit_s: int,
    deadline: float,
) -> tuple[int | None, int | None, bool]:
    """Run the translator in a forked child; return ``(exit_code, signal, timed_out)``."""
    set_pdeathsig = _pdeathsig()
    parent_pid = os.getpid()
    log_fd = os.open(log_path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
    try:
        for stream in (sys.stdout, sys.stderr):
            try:
                stream.flush()  # or the child could write out this process's pending output
            except (AttributeError, OSError, ValueError):
                pass
        pid = os.fork()
        if pid == 0:  # pragma: no cover - the child never returns
            _translator_child(
                translator, arguments, log_fd, memory_bytes, cpu_limit_s, set_pdeathsig,
                parent_pid,
            )
    finally:
        os.close(log_fd)
    try:
        code, signum, timed_out = _wait(pid, deadline)
    except BaseException:
        _kill_and_reap(pid, group=False)
        raise
    if timed_out:
        _kill_and_reap(pid, group=False)
    return code, signum, timed_out


def _translator_child(
    translator: _Translator,
    arguments: list[str],
    log_fd: int,
    memory_bytes: int,
    cpu_limit_s: int,
    set_pdeathsig: Callable[[], None],
    parent_pid: int,
) -> NoReturn:  # pragma: no cover - runs in the forked child
    """Body of the forked translation child: never returns, always ends in ``os._exit``
    (never in ``sys.exit``, which would run the parent's ``atexit`` handlers and flush its
    buffers)."""
    code = _TRANSLATE_CRITICAL_ERROR
    try:
        code = _run_translator(
            translator, arguments, log_fd, memory_bytes, cpu_limit_s, set_pdeathsig, parent_pid
        )
    except MemoryError:
        code = _TRANSLATE_OUT_OF_MEMORY
        _write_fd(log_fd, b"\nTranslator ran out of memory\n")
    except BaseException:  # noqa: BLE001 - report everything, the child must not unwind
        code = _TRANSLATE_CRITICAL_ERROR
        try:
            _write_fd(log_fd, traceback.format_exc().encode("utf-8", "replace"))
        except BaseException:  # noqa: BLE001
            pass
    finally:
        try:
            sys.stdout.flush()
        except BaseException:  # noqa: BLE001
            pass
        os._exit(code)


def _write_fd(fd: int, data: bytes) -> None:
    try:
        os.write(fd, data)
    except OSError:
        pass


def _run_translator(
    translator: _Translator,
    arguments: list[str],
    log_fd: int,
    memory_bytes: int,
    cpu_limit_s: int,
    set_pdeathsig: Callable[[], None],
    parent_pid: int,
) -> int:  # pragma: no cover - runs in the forked child
    """Set the child up and translate; return the exit code the translator would have."""
    set_pdeathsig()
    if os.getppid() != parent_pid:  # the parent died before the death signal was armed
        return _TRANSLATE_CRITICAL_ERROR
    # Terminal signals are for the parent, which kills this child when it needs to; the CPU
    # limit's SIGXCPU kills it (the parent reports a timeout).
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    for signum in (signal.SIGTERM, signal.SIGXCPU, signal.SIGPIPE):
        signal.signal(signum, signal.SIG_DFL)
    os.dup2(log_fd, 1)
    os.dup2(log_fd, 2)
    out = open(log_fd, "w", encoding="utf-8", errors="replace", closefd=False)
    sys.stdout = sys.stderr = out
    # The parent's objects never become garbage here: keep the collector off them (cheaper
    # collections, fewer copy-on-write faults) and collect the translator's garbage rarely.
    gc.freeze()
    gc.set_threshold(100_000, 50, 100)
    resource.setrlimit(resource.RLIMIT_CPU, _cpu_limit(cpu_limit_s))
    resource.setrlimit(
        resource.RLIMIT_AS, _address_space_limit(memory_bytes, _virtual_memory_bytes())
    )
    # Module state as after import (the parent never translates; be safe anyway).
    _reset_translator_state(translator)
    sys.argv = ["translate.py", *arguments]
    try:
        translator.options.options = translator.arg_parser.parse_args(arguments)
        translator.main.main()
    except translator.pddl_parser.ParseError as error:
        print(error)
        return _TRANSLATE_INPUT_ERROR
    except SystemExit as exit_:  # argparse (code 2) and the translator's input checks (text)
        if exit_.code is None:
            return _SUCCESS
        if isinstance(exit_.code, int):
            return exit_.code
        print(exit_.code)
        return _TRANSLATE_INPUT_ERROR
    return _SUCCESS


def _virtual_memory_bytes() -> int:
    try:
        with open("/proc/self/statm", "rb") as statm:
            return int(statm.read().split()[0]) * resource.getpagesize()
    except (OSError, ValueError, IndexError):
        return 0


def _search(
    binary: Path,
    search: str,
    sas_path: Path,
    plan_path: Path,
    log_path: Path,
    workdir: Path,
    memory_bytes: int,
    cpu_limit_s: int,
    deadline: float,
) -> tuple[int | None, int | None, bool, Exception | None]:
    """Run the search binary in its own session.

    Returns ``(exit_code, signal, timed_out, start_error)``; ``start_error`` is the exception
    when the binary could not be started (exit code and signal are then ``None``).
    """
    set_pdeathsig = _pdeathsig()
    as_limit = _address_space_limit(memory_bytes, 0)
    cpu_limit = _cpu_limit(cpu_limit_s)

    def limit() -> None:  # runs in the child between fork and exec
        set_pdeathsig()
        resource.setrlimit(resource.RLIMIT_AS, as_limit)
        resource.setrlimit(resource.RLIMIT_CPU, cpu_limit)

    command = [str(binary), "--search", search, "--internal-plan-file", str(plan_path)]
    try:
        with open(sas_path, "rb") as sas, open(log_path, "wb") as log:
            process = subprocess.Popen(
                command,
                stdin=sas,
                stdout=log,
                stderr=subprocess.STDOUT,
                cwd=workdir,
                start_new_session=True,
                preexec_fn=limit,
            )
    except (OSError, subprocess.SubprocessError) as error:
        return None, None, False, error
    try:
        code, signum, timed_out = _wait(process.pid, deadline)
    except BaseException:
        _kill_and_reap(process.pid, group=True)
        process.returncode = -signal.SIGKILL
        raise
    if timed_out:
        _kill_and_reap(process.pid, group=True)
        process.returncode = -signal.SIGKILL
    else:
        # Reaped by _wait; tell the Popen object so it does not wait again.
        process.returncode = code if code is not None else -(signum or 0)
    return code, signum, timed_out, None
