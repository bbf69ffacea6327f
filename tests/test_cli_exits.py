"""What stops a command or a benchmark script becomes one line on stderr and an exit status, not a traceback."""

from __future__ import annotations

import signal
from pathlib import Path

import pytest

from cli.exits import run_reporting
from danli_plan.errors import DanliError, RunInterrupted
from tests.helpers.processes import left_after, signal_when, start_python


def _raise(error: BaseException) -> None:
    raise error


@pytest.mark.parametrize(("error", "status", "line"), [
    (DanliError("world.json: field `instances`: expected a list"), 2, "x.py: error: world.json: field `instances`: expected a list"),
    (RunInterrupted("interrupted by SIGINT: 3 records kept in out.jsonl", 130), 130,
     "x.py: interrupted by SIGINT: 3 records kept in out.jsonl"),
    (KeyboardInterrupt(), 130, "x.py: interrupted"),
])
def test_an_error_is_one_line_and_its_status(error: BaseException, status: int, line: str, capsys: pytest.CaptureFixture[str]) -> None:
    assert run_reporting(lambda: _raise(error), "x.py") == status
    assert capsys.readouterr().err.splitlines() == [line]


def test_a_finished_run_gives_its_own_status() -> None:
    assert run_reporting(lambda: None) == 0
    assert run_reporting(lambda: 1) == 1


def test_sigint_of_a_benchmark_script_is_one_line_and_keeps_the_records(tmp_path: Path) -> None:
    out = tmp_path / "bench"
    run = start_python("benchmarks/all_planners.py", "--problems", "200", "--planners", "fast-downward-blind",
                       "--workers", "1", "--out", str(out))
    err = signal_when(run, lambda: (out / "results.jsonl").is_file() and (out / "results.jsonl").read_text().count("\n") >= 1,
                      signal.SIGINT)
    assert run.returncode == 128 + signal.SIGINT, err
    assert "Traceback" not in err
    assert err.strip().splitlines()[-1].startswith("all_planners.py: interrupted by SIGINT: ")
    assert left_after(run.pid) == []
    assert (out / "results.jsonl").read_text().count("\n") >= 1
