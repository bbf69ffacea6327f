"""Fast Downward's translator, imported into this process once and run in a forked child per task.

The child starts with the translator already imported and with pristine module state (the translator
keeps a few module-level globals: ``options.options``, two counters in ``translate.main`` and the set of
printed warnings in ``pddl_parser.warning``; the parent never translates, and each child resets them
again before translating).  ``os.fork`` in a process with other threads running is only safe because
the child does nothing but set limits and run the pure-Python translator; it never logs or takes locks
that another thread may have held at the moment of the fork.
"""

from __future__ import annotations

import argparse
import contextlib
import gc
import importlib
import os
import resource
import signal
import sys
import threading
import traceback
from collections.abc import Callable
from pathlib import Path
from types import ModuleType
from typing import NamedTuple, NoReturn

from danli_plan.planners.fast_downward.exit_codes import (
    SUCCESS,
    TRANSLATE_CRITICAL_ERROR,
    TRANSLATE_INPUT_ERROR,
    TRANSLATE_OUT_OF_MEMORY,
)
from danli_plan.sandbox import (
    HeldSignals,
    address_space_limit,
    arm_parent_death_signal,
    cpu_limit,
    kill_and_reap,
    virtual_memory_bytes,
    wait_for,
)

_translator_lock = threading.Lock()
_translator: Translator | None = None


class Translator(NamedTuple):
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


def translator_modules() -> Translator:
    """The translator modules, imported on first use and kept."""
    global _translator
    if _translator is None:
        with _translator_lock:
            if _translator is None:
                try:
                    # import_module, not attribute access: the package's __init__ rebinds the
                    # name ``main`` to the function ``main.main``.
                    options = importlib.import_module("fast_downward.translate.options")
                    translator = Translator(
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


def _reset_translator_state(translator: Translator) -> None:
    """Put back the translator's module-level state that a translation changes."""
    translator.main.simplified_effect_condition_counter = 0  # type: ignore[attr-defined]
    translator.main.added_implied_precondition_counter = 0  # type: ignore[attr-defined]
    translator.warning.printed_warnings.clear()


def translate(
    translator: Translator,
    arguments: list[str],
    log_path: Path,
    memory_bytes: int,
    cpu_limit_s: int,
    deadline: float,
) -> tuple[int | None, int | None, bool]:
    """Run the translator in a forked child; return ``(exit_code, signal, timed_out)``."""
    set_pdeathsig = arm_parent_death_signal()
    parent_pid = os.getpid()
    log_fd = os.open(log_path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
    with HeldSignals() as held:
        try:
            for stream in (sys.stdout, sys.stderr):
                try:
                    stream.flush()  # or the child could write out this process's pending output
                except (AttributeError, OSError, ValueError):
                    pass
            pid = os.fork()
            if pid == 0:  # pragma: no cover - the child never returns
                held.release(deliver=False)
                _translator_child(
                    translator, arguments, log_fd, memory_bytes, cpu_limit_s, set_pdeathsig,
                    parent_pid,
                )
        finally:
            os.close(log_fd)
        try:
            held.release()  # a Ctrl-C that came during the fork raises here, and the child is killed below
            code, signum, timed_out = wait_for(pid, deadline)
        except BaseException:
            kill_and_reap(pid, group=False)
            raise
    if timed_out:
        kill_and_reap(pid, group=False)
    return code, signum, timed_out


def _translator_child(
    translator: Translator,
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
    code = TRANSLATE_CRITICAL_ERROR
    try:
        code = _run_translator(
            translator, arguments, log_fd, memory_bytes, cpu_limit_s, set_pdeathsig, parent_pid
        )
    except MemoryError:
        code = TRANSLATE_OUT_OF_MEMORY
        _write_fd(log_fd, b"\nTranslator ran out of memory\n")
    except BaseException:  # noqa: BLE001 - report everything, the child must not unwind
        code = TRANSLATE_CRITICAL_ERROR
        try:
            _write_fd(log_fd, traceback.format_exc().encode("utf-8", "replace"))
        except BaseException:  # noqa: BLE001 - nothing is left to report to
            pass
    finally:
        try:
            sys.stdout.flush()
        except BaseException:  # noqa: BLE001 - nothing is left to report to
            pass
        os._exit(code)


def _write_fd(fd: int, data: bytes) -> None:
    with contextlib.suppress(OSError):
        os.write(fd, data)


def _run_translator(
    translator: Translator,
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
        return TRANSLATE_CRITICAL_ERROR
    # Terminal signals are for the parent, which kills this child when it needs to; the CPU
    # limit's SIGXCPU kills it (the parent reports a timeout).
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    for signum in (signal.SIGTERM, signal.SIGXCPU, signal.SIGPIPE):
        signal.signal(signum, signal.SIG_DFL)
    os.dup2(log_fd, 1)
    os.dup2(log_fd, 2)
    out = open(log_fd, "w", encoding="utf-8", errors="replace", closefd=False)  # noqa: SIM115 - lives until os._exit
    sys.stdout = sys.stderr = out
    # The parent's objects never become garbage here: keep the collector off them (cheaper
    # collections, fewer copy-on-write faults) and collect the translator's garbage rarely.
    gc.freeze()
    gc.set_threshold(100_000, 50, 100)
    resource.setrlimit(resource.RLIMIT_CPU, cpu_limit(cpu_limit_s))
    resource.setrlimit(
        resource.RLIMIT_AS, address_space_limit(memory_bytes, virtual_memory_bytes())
    )
    # Module state as after import (the parent never translates; be safe anyway).
    _reset_translator_state(translator)
    sys.argv = ["translate.py", *arguments]
    try:
        translator.options.options = translator.arg_parser.parse_args(arguments)  # type: ignore[attr-defined]
        translator.main.main()
    except translator.pddl_parser.ParseError as error:
        print(error)
        return TRANSLATE_INPUT_ERROR
    except SystemExit as exit_:  # argparse (code 2) and the translator's input checks (text)
        if exit_.code is None:
            return SUCCESS
        if isinstance(exit_.code, int):
            return exit_.code
        print(exit_.code)
        return TRANSLATE_INPUT_ERROR
    return SUCCESS
