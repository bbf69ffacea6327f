"""Resource limits and the parent-death signal for sandboxed children (POSIX; the signal on Linux only)."""

from __future__ import annotations

import ctypes
import ctypes.util
import functools
import resource
import signal
import sys
from collections.abc import Callable

_PR_SET_PDEATHSIG = 1


@functools.cache
def _prctl() -> Callable[..., int] | None:
    if not sys.platform.startswith("linux"):
        return None
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6", use_errno=True)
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
