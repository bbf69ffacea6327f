"""Resource limits and the parent-death signal for sandboxed children (POSIX; the signal on Linux only)."""

from __future__ import annotations

import ctypes
import functools
import os
import resource
import shutil
import signal
import sys
from collections.abc import Callable

_PR_SET_PDEATHSIG = 1


@functools.cache
def _prctl() -> Callable[..., int] | None:
    if not sys.platform.startswith("linux"):
        return None
    try:
        libc = ctypes.CDLL(None, use_errno=True)  # this process's symbols, libc's among them (no `ldconfig` run)
        prctl: Callable[..., int] = libc.prctl
    except (OSError, AttributeError):
        return None
    return prctl


def arm_parent_death_signal() -> Callable[[], None]:
    """A function that makes Linux SIGKILL the calling process when its parent dies (a no-op elsewhere).

    Resolved here, in the parent, so that the child between fork and exec only makes the system call.
    """
    prctl = _prctl()
    if prctl is None:
        return lambda: None

    def set_parent_death_signal() -> None:
        prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)

    return set_parent_death_signal


def address_space_limit(extra_bytes: int, inherited_bytes: int) -> tuple[int, int]:
    """The `RLIMIT_AS` pair that lets a process grow by `extra_bytes` beyond `inherited_bytes`."""
    _, hard = resource.getrlimit(resource.RLIMIT_AS)
    limit = inherited_bytes + extra_bytes
    if hard != resource.RLIM_INFINITY:
        limit = min(limit, hard)
    return limit, hard


def cpu_limit(seconds: int) -> tuple[int, int]:
    """The `RLIMIT_CPU` pair for a backstop of `seconds` of CPU time (SIGXCPU, then SIGKILL a second later)."""
    _, hard = resource.getrlimit(resource.RLIMIT_CPU)
    if hard != resource.RLIM_INFINITY:
        return min(seconds, hard), hard
    return seconds, seconds + 1


def virtual_memory_bytes() -> int:
    """This process's virtual memory size (0 where /proc is not there)."""
    try:
        with open("/proc/self/statm", "rb") as statm:
            return int(statm.read().split()[0]) * resource.getpagesize()
    except (OSError, ValueError, IndexError):
        return 0


@functools.cache
def parent_death_launcher() -> tuple[str, ...] | None:
    """A command prefix that arms the parent-death signal and execs the rest (util-linux's `setpriv`), where
    there is one and limits can be set on another process (Linux's `prlimit`); None elsewhere.

    With it a binary is started without running Python between fork and exec, so `subprocess` may use
    `vfork`: a fork of a large process (an agent with its models, a benchmark with its groundings) costs the
    caller 10 to 30 ms, a `vfork` well under one.
    """
    setpriv = shutil.which("setpriv")
    if setpriv is None or not hasattr(resource, "prlimit") or _prctl() is None:
        return None
    launcher = (setpriv, "--pdeathsig", "KILL", "--")
    try:  # once: a sandbox may forbid what setpriv does, and every search would then fail
        pid = os.posix_spawn(setpriv, [*launcher, setpriv, "--version"], os.environ,
                             file_actions=[(os.POSIX_SPAWN_OPEN, 1, os.devnull, os.O_WRONLY, 0)])
        works = os.waitstatus_to_exitcode(os.waitpid(pid, 0)[1]) == 0
    except OSError:
        works = False
    return launcher if works else None


def limit_started(pid: int, limits: dict[int, tuple[int, int]]) -> None:
    """Set resource limits (`{resource.RLIMIT_AS: (soft, hard), ...}`) on a started process (Linux); nothing when
    it has already exited."""
    for which, pair in limits.items():
        try:
            resource.prlimit(pid, which, pair)
        except ProcessLookupError:
            return
