"""Processes as the interruption tests see them: those of a session, the command started in a session of its own."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def processes_of_session(sid: int) -> list[int]:
    """The ids of the live (not zombie) processes whose session is `sid`."""
    found = []
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[3]) == sid and fields[0] != "Z":
            found.append(int(pid))
    return found


def start_danli(*args: str) -> subprocess.Popen[str]:
    """`danli ARGS` in a new session (so that its processes can be counted), this tree first on the path."""
    return start_python("-m", "cli.main", *args)


def start_python(*args: str, env: dict[str, str] | None = None) -> subprocess.Popen[str]:
    """`python ARGS` (a module or a script of this tree) in a new session, this tree first on the path, `env` added
    to the environment, with SIGINT's default action (a test run as a background job inherits SIGINT ignored, and
    Python would keep it so)."""
    return subprocess.Popen([sys.executable, *args], cwd=ROOT, env={**os.environ, "PYTHONPATH": str(ROOT), **(env or {})},
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True,
                            preexec_fn=_default_sigint)


def _default_sigint() -> None:  # runs in the child between fork and exec
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def signal_when(run: subprocess.Popen[str], ready: Callable[[], bool], signum: int, limit_s: float = 120.0) -> str:
    """Send `signum` to the command once `ready()` holds; its stderr (the session is killed if it hangs)."""
    try:
        stop = time.monotonic() + limit_s
        while not ready() and time.monotonic() < stop and run.poll() is None:
            time.sleep(0.1)
        run.send_signal(signum)
        _, err = run.communicate(timeout=60)
        return err
    finally:
        if run.poll() is None:
            os.killpg(run.pid, signal.SIGKILL)
            run.wait()


def left_after(sid: int, seconds: float = 5.0) -> list[int]:
    """The processes of the session still there `seconds` later (the processes are killed then, not left)."""
    time.sleep(seconds)
    left = processes_of_session(sid)
    for pid in left:
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            continue
    return left
