"""Wait for a child until a deadline, noticing its exit at once (a pidfd on Linux), and kill and reap it."""

from __future__ import annotations

import os
import select
import signal
import time


def wait_for(pid: int, deadline: float) -> tuple[int | None, int | None, bool]:
    """Wait for the child `pid` until `deadline` (`time.monotonic`) and reap it.

    Returns `(exit_code, signal, timed_out)`; on a time-out the child is still running and not reaped.
    Polling with `Popen.wait(timeout=...)` backs off up to 50 ms, which would dominate a 10 ms search.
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


def kill_and_reap(pid: int, *, group: bool) -> int | None:
    """SIGKILL the child `pid` (its whole process group with `group`), reap it and return its wait status
    (`None` if it was reaped already)."""
    try:
        if group:
            os.killpg(pid, signal.SIGKILL)
        else:
            os.kill(pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    try:
        return os.waitpid(pid, 0)[1]
    except ChildProcessError:
        return None
