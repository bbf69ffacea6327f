"""Run a function in a forked child under a wall-clock limit, and kill its whole process tree after.

Engines that ignore time-outs (pyperplan, Tamer) or start their own processes (ENHSP's Java, LPG)
are run this way, so a hung planner costs its time-out and nothing more.
"""

from __future__ import annotations

import multiprocessing
import os
import pickle
import resource
import signal
from collections.abc import Callable
from typing import Any, TypeVar

T = TypeVar("T")


class IsolatedTimeout(Exception):
    """The child ran past its time-out and was killed with its process group."""


class IsolatedFailure(Exception):
    """The child died (a crash, or killed for memory) without handing back a result."""


def _child(conn: Any, fn: Callable[..., Any], args: tuple[Any, ...], memory_mb: int | None) -> None:
    os.setsid()
    if memory_mb:
        limit = memory_mb * 1024 * 1024
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    try:
        result: tuple[str, Any] = ("ok", fn(*args))
    except MemoryError:
        result = ("error", "out of memory")
    except BaseException as error:  # noqa: BLE001 - everything must reach the parent as a message
        result = ("error", f"{type(error).__name__}: {error}")
    try:
        conn.send_bytes(pickle.dumps(result))
    except Exception as error:  # noqa: BLE001
        conn.send_bytes(pickle.dumps(("error", f"result could not be sent back: {error}")))
    conn.close()


def run_isolated(fn: Callable[..., T], args: tuple[Any, ...], timeout_s: float, memory_mb: int | None = None) -> T:
    """`fn(*args)` in a forked child; raises IsolatedTimeout or IsolatedFailure, or re-raises the
    child's exception as IsolatedFailure with its message."""
    context = multiprocessing.get_context("fork")
    parent_conn, child_conn = context.Pipe(duplex=False)
    process = context.Process(target=_child, args=(child_conn, fn, args, memory_mb), daemon=True)
    process.start()
    child_conn.close()
    try:
        if not parent_conn.poll(timeout_s):
            raise IsolatedTimeout(f"no answer within {timeout_s:g} s")
        try:
            status, value = pickle.loads(parent_conn.recv_bytes())
        except EOFError:
            raise IsolatedFailure(f"the planner process died (exit status {process.exitcode})") from None
    finally:
        _kill_tree(process)
        parent_conn.close()
    if status != "ok":
        raise IsolatedFailure(value)
    return value  # type: ignore[no-any-return]


def _kill_tree(process: multiprocessing.process.BaseProcess) -> None:
    if process.pid is not None:
        try:
            os.killpg(process.pid, signal.SIGKILL)
        except (ProcessLookupError, PermissionError):
            pass
    process.join(timeout=5)
