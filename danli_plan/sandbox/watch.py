"""A process that dies with another one that is not its parent: a worker started by a fork server outlives
the caller that asked for it, since the parent-death signal follows the fork server, which lives on as long
as its workers hold its pipe."""

from __future__ import annotations

import os
import select
import signal
import threading


def die_with(pid: int, poll_s: float = 0.5) -> None:
    """SIGKILL the calling process as soon as process `pid` ends (a daemon thread waits on it)."""
    threading.Thread(target=_watch, args=(pid, poll_s), name=f"die-with-{pid}", daemon=True).start()


def _watch(pid: int, poll_s: float) -> None:
    try:
        pidfd = os.pidfd_open(pid)
    except (AttributeError, OSError):
        pidfd = None
    while _alive(pid):
        if pidfd is not None:
            select.select([pidfd], [], [])
        else:
            threading.Event().wait(poll_s)
    os.kill(os.getpid(), signal.SIGKILL)


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    try:
        with open(f"/proc/{pid}/stat", "rb") as stat:
            return stat.read().rsplit(b")", 1)[1].split()[0] != b"Z"
    except OSError:
        return True
