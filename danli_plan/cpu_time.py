"""CPU time of this process and of the children it has waited for (the planners' subprocesses)."""

from __future__ import annotations

import resource


def cpu_seconds() -> float:
    """User and system CPU seconds of this process and of its ended children: a figure of work done that the
    other processes sharing the machine's cores do not change, unlike the wall clock."""
    own, children = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime
