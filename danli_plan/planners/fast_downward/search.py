"""The ``downward`` search binary: where it is, and running it on a SAS+ file in a session of its own."""

from __future__ import annotations

import importlib.util
import os
import resource
import signal
import subprocess
from pathlib import Path

from danli_plan.sandbox import (
    HeldSignals,
    address_space_limit,
    arm_parent_death_signal,
    cpu_limit,
    kill_and_reap,
    wait_for,
)

_binary: Path | None = None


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


def search(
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
    set_pdeathsig = arm_parent_death_signal()
    as_limit = address_space_limit(memory_bytes, 0)
    cpu_limits = cpu_limit(cpu_limit_s)

    held = HeldSignals()

    def limit() -> None:  # runs in the child between fork and exec
        held.release()  # or the search would start with the signals blocked
        set_pdeathsig()
        resource.setrlimit(resource.RLIMIT_AS, as_limit)
        resource.setrlimit(resource.RLIMIT_CPU, cpu_limits)

    command = [str(binary), "--search", search, "--internal-plan-file", str(plan_path)]
    with held:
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
            held.release()  # a Ctrl-C that came during the fork raises here, and the search is killed below
            code, signum, timed_out = wait_for(process.pid, deadline)
        except BaseException:
            kill_and_reap(process.pid, group=True)
            process.returncode = -signal.SIGKILL
            raise
    if timed_out:
        kill_and_reap(process.pid, group=True)
        process.returncode = -signal.SIGKILL
    else:
        # Reaped by _wait; tell the Popen object so it does not wait again.
        process.returncode = code if code is not None else -(signum or 0)
    return code, signum, timed_out, None
