"""Resumable batch work: records one at a time, an interrupted run resumes without losing or repeating a job."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

from danli_plan.errors import BackendError, RunInterrupted
from danli_plan.jobs import BatchProgress, check_backend, done_records, run_resumable


def square(n: int, stop_at: int) -> dict:
    if n == stop_at:
        raise KeyboardInterrupt
    return {"job": n, "value": n * n}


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
