"""The ``downward`` search binary: where it is, and running it on a SAS+ file in a session of its own, started
without a fork of the caller where the system allows (see `start`)."""

from __future__ import annotations

import importlib.util
import os
import resource
import signal
import subprocess
from dataclasses import dataclass
from pathlib import Path

from danli_plan.sandbox import (
    HeldSignals,
    address_space_limit,
    arm_parent_death_signal,
    cpu_limit,
    kill_and_reap,
    limit_started,
    parent_death_launcher,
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


@dataclass
class SearchProcess:
    """A started search binary, in its own session: wait for it (`finish`), or see whether it has ended (`ended`)
    without waiting, or stop it (`kill`); every way out reaps it."""

    pid: int
    status: tuple[int | None, int | None] | None = None
    """(exit code, signal) once reaped."""

    def ended(self) -> bool:
        """Whether the search has exited (it is reaped then), without waiting."""
        if self.status is None:
            waited, status = os.waitpid(self.pid, os.WNOHANG)
            if waited == self.pid:
                self.status = (None, os.WTERMSIG(status)) if os.WIFSIGNALED(status) else (os.waitstatus_to_exitcode(status), None)
        return self.status is not None

    def finish(self, deadline: float) -> tuple[int | None, int | None, bool]:
        """Wait until `deadline` (`time.monotonic`); `(exit_code, signal, timed_out)`, the search killed on a time-out or
        on an exception (a Ctrl-C) while waiting."""
        if self.status is not None:
            return *self.status, False
        try:
            code, signum, timed_out = wait_for(self.pid, deadline)
        except BaseException:
            self.kill()
            raise
        if timed_out:
            self.kill()
        else:
            self.status = (code, signum)
        return code, signum, timed_out

    def kill(self) -> None:
        """Kill the search's process group and reap it (nothing when it has been reaped)."""
        if self.status is None:
            kill_and_reap(self.pid, group=True)
            self.status = (None, signal.SIGKILL)


def start(binary: Path, search: str, sas_path: Path, plan_path: Path, log_path: Path, workdir: Path,
          memory_bytes: int, cpu_limit_s: int) -> SearchProcess | Exception:
    """Start the search binary in its own session; the exception when it could not be started.

    Where the system allows it (see `parent_death_launcher`), through `setpriv` with the limits set right after
    the start: no Python code between fork and exec, so the caller pays a `vfork`, not a fork of itself.
    """
    launcher = parent_death_launcher()
    limits = {resource.RLIMIT_AS: address_space_limit(memory_bytes, 0), resource.RLIMIT_CPU: cpu_limit(cpu_limit_s)}
    set_pdeathsig = arm_parent_death_signal()

    def limit() -> None:  # runs in the child between fork and exec
        set_pdeathsig()
        for which, pair in limits.items():
            resource.setrlimit(which, pair)

    command = [*(launcher or ()), str(binary), "--search", search, "--internal-plan-file", str(plan_path)]
    with HeldSignals() as held:
        try:
            with open(sas_path, "rb") as sas, open(log_path, "wb") as log:
                process = subprocess.Popen(command, stdin=sas, stdout=log, stderr=subprocess.STDOUT, cwd=workdir,
                                           start_new_session=True, preexec_fn=None if launcher else limit)
        except (OSError, subprocess.SubprocessError) as error:
            return error
        process.returncode = 0  # reaped by SearchProcess, never by the Popen object
        running = SearchProcess(process.pid)
        try:
            if launcher:
                limit_started(process.pid, limits)
            held.release()  # a Ctrl-C that came during the start raises here, and the search is killed
        except BaseException:
            running.kill()
            raise
    return running
