"""Run a Python function in a forked child under a wall-clock deadline, and kill its whole process group after.

Engines that ignore time-outs (pyperplan, Tamer), start their own processes (ENHSP's Java, LPG) or may blow up
(danli's grounder on a huge condition) are run this way, so a hung planner costs its time-out and nothing more.

The child leads a process group of its own (not a session: it stays in the caller's session), so killing that
group at the deadline takes the planner's own children with it. A guard process in the group kills the whole
group when the parent dies (the parent's end of a pipe closes) or a second after the deadline, and the child
has Linux's parent-death signal: nothing is left running whatever kills the parent, SIGKILL included. The
child's temporary files go to a folder the parent removes once the child is reaped.
"""

from __future__ import annotations

import os
import pickle
import resource
import select
import signal
import sys
import time
from collections.abc import Callable
from typing import Any, NoReturn, TypeVar

from danli_plan.sandbox.failures import Failure, FailureKind, SandboxFailure
from danli_plan.sandbox.held_signals import HeldSignals
from danli_plan.sandbox.limits import arm_parent_death_signal
from danli_plan.sandbox.reaping import kill_and_reap
from danli_plan.sandbox.scratch import owned_scratch, use_scratch

T = TypeVar("T")

GUARD_GRACE_S = 1.0
"""How long after the deadline the guard kills the child's group if the parent has not (it is frozen, say)."""


def run_isolated(fn: Callable[..., T], args: tuple[Any, ...], timeout_s: float, memory_mb: int | None = None) -> T:
    """`fn(*args)` in a forked child with at most `memory_mb` of address space; its value, or a
    `SandboxFailure` whose kind says why not (no answer by the deadline, out of memory, raised, died)."""
    deadline = time.monotonic() + timeout_s
    set_parent_death_signal = arm_parent_death_signal()
    parent_pid = os.getpid()
    result_r, result_w = os.pipe()
    life_r, life_w = os.pipe()
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()  # or the child could write out this process's pending output
        except (AttributeError, OSError, ValueError):
            pass
    with owned_scratch("danli-isolated-") as scratch, HeldSignals() as held:
        pid = os.fork()
        if pid == 0:  # pragma: no cover - the child never returns
            held.release(deliver=False)
            os.close(result_r)
            os.close(life_w)
            use_scratch(scratch)
            _child(fn, args, memory_mb, result_w, life_r, deadline, set_parent_death_signal, parent_pid)
        os.close(result_w)
        os.close(life_r)
        try:
            os.setpgid(pid, pid)  # the child does it too; whichever comes first, the group exists before any kill
        except OSError:
            pass
        try:
            held.release()  # a Ctrl-C that came during the fork raises here, and the child is killed below
            data, timed_out = _read_until(result_r, deadline)
        finally:
            status = kill_and_reap(pid, group=True)
            os.close(result_r)
            os.close(life_w)
    if timed_out:
        raise SandboxFailure(Failure(FailureKind.TIMEOUT, f"no answer within {timeout_s:g} s"))
    if not data:
        raise SandboxFailure(Failure(FailureKind.DIED, f"the child process died ({_describe_status(status)})"))
    payload = pickle.loads(data)
    if isinstance(payload, Failure):
        raise SandboxFailure(payload)
    return payload[1]


def _read_until(fd: int, deadline: float) -> tuple[bytes, bool]:
    """Everything written to `fd` until its writer closes it, and whether the deadline came first."""
    chunks: list[bytes] = []
    while True:
        remaining = deadline - time.monotonic()
        if remaining <= 0 or not select.select([fd], [], [], remaining)[0]:
            return b"".join(chunks), True
        chunk = os.read(fd, 1 << 16)
        if not chunk:
            return b"".join(chunks), False
        chunks.append(chunk)


def _describe_status(status: int | None) -> str:
    if status is None:
        return "exit status unknown"
    if os.WIFSIGNALED(status):
        return f"killed by signal {signal.Signals(os.WTERMSIG(status)).name}"
    return f"exit status {os.waitstatus_to_exitcode(status)}"


def _child(fn: Callable[..., Any], args: tuple[Any, ...], memory_mb: int | None, result_w: int, life_r: int,
           deadline: float, set_parent_death_signal: Callable[[], None], parent_pid: int) -> NoReturn:  # pragma: no cover
    """Body of the forked child: always ends in `os._exit` (never `sys.exit`, which would run the parent's
    `atexit` handlers and flush its buffers)."""
    code = 0
    try:
        os.setpgid(0, 0)
        set_parent_death_signal()
        if os.getppid() != parent_pid:  # the parent died before the death signal was armed
            os._exit(1)
        _start_guard(life_r, result_w, deadline + GUARD_GRACE_S)
        os.close(life_r)
        if memory_mb:
            limit = memory_mb * 1024 * 1024
            resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
        payload: tuple[str, Any] | Failure
        try:
            payload = ("ok", fn(*args))
        except MemoryError:
            payload = Failure(FailureKind.MEMORY, "out of memory")
        except BaseException as error:  # noqa: BLE001 - everything must reach the parent as a typed failure
            payload = Failure(FailureKind.RAISED, f"{type(error).__name__}: {error}", error)
        _write_all(result_w, _dumps(payload))
    except BaseException:  # noqa: BLE001 - the child must not unwind into the parent's code
        code = 1
    finally:
        os._exit(code)


def _dumps(payload: tuple[str, Any] | Failure) -> bytes:
    try:
        return pickle.dumps(payload)
    except Exception as error:  # noqa: BLE001 - an unpicklable value or exception is still a typed failure
        if isinstance(payload, Failure):
            return pickle.dumps(Failure(payload.kind, payload.message))
        return pickle.dumps(Failure(FailureKind.RAISED, f"the result could not be sent back: {error}"))


def _write_all(fd: int, data: bytes) -> None:
    view = memoryview(data)
    while view:
        view = view[os.write(fd, view):]


def _start_guard(life_r: int, result_w: int, kill_at: float) -> None:  # pragma: no cover - runs in the child
    """Fork the guard: it waits for the parent's end of `life_r` to close or for `kill_at`, then kills the group."""
    if os.fork() != 0:
        return
    try:
        os.close(result_w)  # or the parent would not see the end of the result until the guard is gone
        select.select([life_r], [], [], max(0.0, kill_at - time.monotonic()))
    finally:
        os.killpg(0, signal.SIGKILL)
        os._exit(0)
