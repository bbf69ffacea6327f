"""Ray as users run it: a head started on its own (`ray start --head`), `danli eval --backend ray` joining it
through RAY_ADDRESS; and a job whose worker dies is retried once, then recorded as a failure."""

from __future__ import annotations

import contextlib
import json
import os
import shutil
import signal
import socket
import subprocess
import tempfile
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

from danli_plan.jobs import run_resumable
from danli_plan.sim.episode_generation import generate_episodes
from tests.helpers.command import danli
from tests.helpers.processes import left_after

ray = pytest.importorskip("ray", reason="the Ray backend needs Ray (pip install 'danli[ray]')")


def _free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return int(probe.getsockname()[1])


@pytest.fixture()
def ray_head() -> Iterator[str]:
    """The address of a one-CPU Ray head running in a session of its own, killed (all of it) at the end."""
    binary = shutil.which("ray")
    if binary is None:
        pytest.skip("the `ray` command is not on the PATH")
    port = _free_port()
    temp = tempfile.mkdtemp(prefix="ray")  # short: Ray's socket paths must fit in 107 characters
    head = subprocess.Popen([binary, "start", "--head", f"--port={port}", "--node-ip-address=127.0.0.1", "--num-cpus=1",
                             "--include-dashboard=false", "--disable-usage-stats", "--block", f"--temp-dir={temp}"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True,
                            env={k: v for k, v in os.environ.items() if k != "RAY_ADDRESS"})
    address = f"127.0.0.1:{port}"
    try:
        stop = time.monotonic() + 90
        while subprocess.run([binary, "status", f"--address={address}"], capture_output=True).returncode != 0:
            if time.monotonic() > stop or head.poll() is not None:
                pytest.fail("the Ray head did not start")
            time.sleep(1)
        yield address
    finally:
        # SIGTERM makes the head drain for up to 30 s; nothing of it is worth keeping
        with contextlib.suppress(ProcessLookupError):
            os.killpg(head.pid, signal.SIGKILL)
        head.wait()
        left_after(head.pid, 1.0)
        shutil.rmtree(temp, ignore_errors=True)


def test_eval_joins_a_running_cluster_through_ray_address(ray_head: str, tmp_path: Path,
                                                          monkeypatch: pytest.MonkeyPatch) -> None:
    episodes = tmp_path / "episodes"
    generate_episodes(episodes, 2, seed=3, split="unseen", families=("Coffee",), progress=False)
    out = tmp_path / "eval.jsonl"
    monkeypatch.setenv("RAY_ADDRESS", ray_head)
    result = danli("eval", str(episodes), "--backend", "ray", "--workers", "2", "--out", str(out), "--no-progress")
    assert result.returncode in (0, 1), result.stderr
    records = [json.loads(line) for line in out.read_text().splitlines()]
    assert sorted(r["file"] for r in records) == sorted(str(p) for p in episodes.glob("*.json"))
    assert all("error" not in r for r in records), records


def test_a_worker_that_dies_is_retried_once_then_recorded(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("RAY_ADDRESS", raising=False)
    attempts = tmp_path / "attempts"
    attempts.mkdir()

    def die_on_two(n: int) -> dict:  # pickled by value, so Ray's workers need not import this module
        if n == 2:
            (attempts / f"{os.getpid()}").write_text("")
            os._exit(3)
        return {"job": n}

    records = run_resumable([(n, (n,)) for n in range(4)], die_on_two, tmp_path / "r.jsonl", lambda r: r["job"],
                            workers=2, backend="ray", crashed=lambda args, reason: {"job": args[0], "crashed": reason})
    assert sorted(r["job"] for r in records) == [0, 1, 2, 3]
    [failed] = [r for r in records if "crashed" in r]
    assert failed["job"] == 2 and failed["crashed"].startswith("the worker died twice")
    assert len(list(attempts.iterdir())) == 2
    assert not ray.is_initialized()
