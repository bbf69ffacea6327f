"""Resumable batch work: records one at a time, an interrupted run resumes without losing or repeating a job."""

from __future__ import annotations

import json
import signal
import sys
import tempfile
import textwrap
import time
from pathlib import Path

import pytest

from danli_plan.errors import BackendError, RunInterrupted
from danli_plan.jobs import BatchProgress, check_backend, done_records, run_resumable
from tests.helpers.processes import signal_when, start_python


def square(n: int, stop_at: int) -> dict:
    if n == stop_at:
        raise KeyboardInterrupt
    return {"job": n, "value": n * n}


def leave_a_folder(n: int, sleep_s: float) -> dict:
    """A job like a planner's: work files in a temporary folder, left there if the job is killed."""
    folder = tempfile.mkdtemp(prefix=f"job{n}-")
    time.sleep(sleep_s)
    return {"job": n, "folder": folder}


def _jobs(stop_at: int = -1) -> list:
    return [(n, (n, stop_at)) for n in range(5)]


def test_an_interrupted_run_resumes_without_losing_or_repeating_a_job(tmp_path: Path) -> None:
    out = tmp_path / "runs" / "results.jsonl"
    with pytest.raises(RunInterrupted, match=r"interrupted by SIGINT: 3 records kept in .*; run the same command again") as stop:
        run_resumable(_jobs(stop_at=3), square, out, lambda r: r["job"])
    assert stop.value.exit_status == 130
    assert [r["job"] for r in done_records(out)] == [0, 1, 2]
    with out.open("a") as sink:
        sink.write('{"job": 3, "val')  # a line cut off by the interruption
    records = run_resumable(_jobs(), square, out, lambda r: r["job"])
    assert sorted(r["job"] for r in records) == [0, 1, 2, 3, 4]
    lines = out.read_text().splitlines()
    assert sorted(json.loads(line)["job"] for line in lines) == [0, 1, 2, 3, 4]


def test_workers_and_progress_bar(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    bar = BatchProgress("jobs", lambda r: r["value"] > 4, "big")
    records = run_resumable(_jobs(), square, tmp_path / "r.jsonl", lambda r: r["job"], workers=2, progress=bar)
    assert sorted(r["value"] for r in records) == [0, 1, 4, 9, 16]
    assert "5/5 jobs, 2 big" in capsys.readouterr().err


def test_unknown_backend_and_missing_ray_are_one_clear_error(monkeypatch: pytest.MonkeyPatch) -> None:
    with pytest.raises(BackendError, match=r"unknown backend `rey`; known: local, ray.*did you mean `ray`"):
        check_backend("rey")
    monkeypatch.setitem(sys.modules, "ray", None)
    with pytest.raises(BackendError, match="backend `ray` needs Ray: pip install"):
        check_backend("ray")


def test_what_workers_leave_in_their_temporary_folder_goes_with_the_run(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))
    records = run_resumable([(n, (n, 0.0)) for n in range(3)], leave_a_folder, tmp_path / "r.jsonl", lambda r: r["job"], workers=2)
    folders = [Path(r["folder"]) for r in records]
    assert {folder.parent.parent for folder in folders} == {tmp_path}
    assert not any(folder.exists() for folder in folders)
    assert [p.name for p in tmp_path.iterdir()] == ["r.jsonl"]


def test_workers_killed_by_a_sigterm_leave_no_temporary_files(tmp_path: Path) -> None:
    scratch = tmp_path / "tmp"
    scratch.mkdir()
    script = textwrap.dedent(f"""
        import sys
        from pathlib import Path
        from danli_plan.errors import RunInterrupted
        from danli_plan.jobs import run_resumable
        from tests.test_jobs import leave_a_folder
        try:
            run_resumable([(n, (n, 60.0)) for n in range(4)], leave_a_folder, Path({str(tmp_path / "r.jsonl")!r}),
                          lambda r: r["job"], workers=2)
        except RunInterrupted as stop:
            sys.exit(stop.exit_status)
    """)
    run = start_python("-c", script, env={"TMPDIR": str(scratch)})
    err = signal_when(run, lambda: len(list(scratch.glob("*/job*"))) == 2, signal.SIGTERM)
    assert run.returncode == 143, err
    assert list(scratch.iterdir()) == []
