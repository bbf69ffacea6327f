"""Tests of danli_plan.sandbox: results, typed failures, the deadline kill, the memory limit, and no orphans."""

from __future__ import annotations

import os
import pickle
import signal
import subprocess
import sys
import tempfile
import textwrap
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

from danli_plan.sandbox import Failure, FailureKind, HeldSignals, SandboxFailure, run_isolated


class PlannerCrashed(Exception):
    """An exception of the test's own, to see it cross the process boundary with its type."""


def _value(x: int) -> dict[str, int]:
    return {"double": 2 * x}


def _sleep(seconds: float) -> str:
    time.sleep(seconds)
    return "done"


def _boom() -> None:
    raise PlannerCrashed("planner crashed")


def _allocate() -> bytes:
    return bytes(512 * 1024 * 1024)


def _leave_a_folder(sleep_s: float) -> str:
    folder = tempfile.mkdtemp(prefix="planner-")
    time.sleep(sleep_s)
    return folder


def _die() -> None:
    os.kill(os.getpid(), signal.SIGKILL)


def _sleeping_grandchild(pid_file: str) -> None:
    child = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(60)"])
    Path(pid_file).write_text(str(child.pid))
    time.sleep(60)


def _alive(pid: int) -> bool:
    """Whether `pid` is a process that is not a zombie."""
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


def _wait_gone(pid: int, within_s: float = 10.0) -> bool:
    stop = time.monotonic() + within_s
    while time.monotonic() < stop:
        if not _alive(pid):
            return True
        time.sleep(0.05)
    return not _alive(pid)


def _wait_for_file(path: Path, within_s: float = 30.0) -> str:
    stop = time.monotonic() + within_s
    while time.monotonic() < stop:
        if path.is_file() and path.read_text().strip():
            return path.read_text().strip()
        time.sleep(0.05)
    raise AssertionError(f"{path} was never written")


def test_the_value_comes_back() -> None:
    assert run_isolated(_value, (21,), 30) == {"double": 42}


@pytest.fixture
def ctrl_c_raises() -> Iterator[None]:
    """SIGINT raising KeyboardInterrupt in this process, as Python sets it up, whatever the suite inherited (a
    run started in the background has SIGINT ignored, and Python then keeps it so); the handler put back after."""
    before = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, before)


def test_a_ctrl_c_while_held_is_raised_when_released_not_lost(ctrl_c_raises: None) -> None:
    with pytest.raises(KeyboardInterrupt), HeldSignals() as held:
        os.kill(os.getpid(), signal.SIGINT)
        stop = time.monotonic() + 10
        while not held.pending and time.monotonic() < stop:  # the kernel may hand it to another thread
            time.sleep(0.001)
        assert held.pending == [signal.SIGINT]
        held.release()
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler


def test_a_held_signal_is_not_raised_in_the_child(ctrl_c_raises: None) -> None:
    with HeldSignals() as held:
        held.pending.append(signal.SIGINT)
        held.release(deliver=False)
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler


def test_the_child_starts_with_the_callers_handlers(ctrl_c_raises: None) -> None:
    assert run_isolated(signal.getsignal, (signal.SIGINT,), 30) is signal.default_int_handler


def test_past_the_deadline_is_a_timeout() -> None:
    with pytest.raises(SandboxFailure) as caught:
        run_isolated(_sleep, (60.0,), 0.5)
    assert caught.value.kind is FailureKind.TIMEOUT


def test_an_exception_crosses_with_its_type() -> None:
    with pytest.raises(SandboxFailure) as caught:
        run_isolated(_boom, (), 30)
    assert caught.value.kind is FailureKind.RAISED
    assert isinstance(caught.value.failure.error, PlannerCrashed)
    assert str(caught.value) == "PlannerCrashed: planner crashed"


def test_the_memory_limit_is_a_memory_failure() -> None:
    with pytest.raises(SandboxFailure) as caught:
        run_isolated(_allocate, (), 30, memory_mb=256)
    assert caught.value.kind is FailureKind.MEMORY


def test_a_child_killed_by_a_signal_died() -> None:
    with pytest.raises(SandboxFailure) as caught:
        run_isolated(_die, (), 30)
    assert caught.value.kind is FailureKind.DIED
    assert "SIGKILL" in str(caught.value)


def test_a_failure_survives_pickling() -> None:
    failure = SandboxFailure(Failure(FailureKind.RAISED, "PlannerCrashed: planner crashed", PlannerCrashed("x")))
    copy = pickle.loads(pickle.dumps(failure))
    assert copy.kind is FailureKind.RAISED
    assert str(copy) == "PlannerCrashed: planner crashed"
    assert isinstance(copy.failure.error, PlannerCrashed)


def test_the_deadline_kill_takes_the_planners_children(tmp_path: Path) -> None:
    pid_file = tmp_path / "grandchild.pid"
    with pytest.raises(SandboxFailure) as caught:
        run_isolated(_sleeping_grandchild, (str(pid_file),), 3.0)
    assert caught.value.kind is FailureKind.TIMEOUT
    assert _wait_gone(int(_wait_for_file(pid_file)))


def test_sigkill_of_the_parent_leaves_no_child(tmp_path: Path) -> None:
    """A parent killed with SIGKILL while its isolated child (and the child's own child) run leaves nothing."""
    pid_file = tmp_path / "grandchild.pid"
    script = textwrap.dedent(f"""
        import sys
        sys.path.insert(0, {str(Path(__file__).parent)!r})
        from test_sandbox import _sleeping_grandchild
        from danli_plan.sandbox import run_isolated
        run_isolated(_sleeping_grandchild, ({str(pid_file)!r},), 60.0)
    """)
    parent = subprocess.Popen([sys.executable, "-c", script], env={**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)})
    try:
        grandchild = int(_wait_for_file(pid_file))
        children = [int(p) for p in Path(f"/proc/{parent.pid}/task/{parent.pid}/children").read_text().split()]
        assert children, "the parent started no child"
    finally:
        parent.kill()
        parent.wait()
    for pid in [*children, grandchild]:
        assert _wait_gone(pid), f"process {pid} outlived its parent"


def test_what_the_child_leaves_in_its_temporary_folder_is_removed_whether_it_answers_or_is_killed(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))
    left = Path(run_isolated(_leave_a_folder, (0.0,), 10.0))
    assert left.parent.parent == tmp_path and not left.exists()
    with pytest.raises(SandboxFailure) as caught:
        run_isolated(_leave_a_folder, (60.0,), 1.0)
    assert caught.value.kind is FailureKind.TIMEOUT
    assert list(tmp_path.iterdir()) == []
