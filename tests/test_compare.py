"""`danli compare`: two planners on small problems, resume, bad input, Ray, crashes and time-outs."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
import uuid
from pathlib import Path

import pytest

from danli_plan.comparison.problems import load_tasks
from danli_plan.comparison.report import coverage_figure, summarize, write_reports
from danli_plan.comparison.runner import MESSAGE_LIMIT, one_line, run_comparison, run_job
from danli_plan.pddl.grounder import STATIC_GROUNDINGS
from danli_plan.planners.fast_downward import downward_binary
from tests.helpers.command import danli
from tests.helpers.processes import processes_of_session

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture()
def task_file(tmp_path: Path, corner: Path) -> Path:
    path = tmp_path / "coffee.json"
    path.write_text(json.dumps({"name": "coffee", "world": corner.name, "subgoals": ["Mug isFilledWithCoffee"]}))
    return path


def test_two_planners_on_small_problems(tmp_path: Path, corner: Path, task_file: Path) -> None:
    tasks, errors = load_tasks([str(corner), str(task_file)], ["Mug isClean"])
    assert errors == [] and [t.name for t in tasks] == ["corner", "coffee"]
    planners = ["fast-downward", "fast-downward-opt"]
    records = run_comparison(tasks, planners, tmp_path / "out", timeout_s=30, workers=2, progress=False)
    assert len(records) == 4 and all(r["status"] == "solved" for r in records)
    rows = {r["planner"]: r for r in summarize(records, planners)}
    assert rows["fast-downward-opt"]["solved"] == 2 and rows["fast-downward-opt"]["mean_gap_pct"] == 0.0
    assert rows["fast-downward"]["mean_gap_pct"] >= 0.0
    written = {p.name for p in write_reports(records, planners, tmp_path / "out")}
    assert written == {"summary.json", "summary.csv", "summary.md", "results.csv", "coverage.png"}
    assert (tmp_path / "out" / "summary.md").read_text().startswith("| planner | solved | failed |")


def test_every_job_grounds_afresh(corner: Path) -> None:
    """The planners of one task run one after the other in a worker: none reuses the grounding another left."""
    tasks, _ = load_tasks([str(corner)], ["Mug isClean"])
    for planner in ("fast-downward", "fast-downward-first"):
        record = run_job(tasks[0], planner, 30.0)
        assert record["status"] == "solved"
        assert (STATIC_GROUNDINGS.hits, STATIC_GROUNDINGS.misses) == (0, 1)


def test_rerun_resumes(tmp_path: Path, corner: Path) -> None:
    tasks, _ = load_tasks([str(corner)], ["Mug isClean"])
    out = tmp_path / "out"
    run_comparison(tasks, ["fast-downward", "fast-downward-opt"], out, progress=False)
    lines = (out / "results.jsonl").read_text().splitlines()
    (out / "results.jsonl").write_text(lines[0] + "\n" + lines[1][: len(lines[1]) // 2])
    records = run_comparison(tasks, ["fast-downward", "fast-downward-opt"], out, progress=False)
    assert sorted(r["planner"] for r in records) == ["fast-downward", "fast-downward-opt"]
    now = (out / "results.jsonl").read_text().splitlines()
    assert len(now) == 2 and now[0] == lines[0], "only the interrupted pair ran again"


def test_pddl_pairs_and_folders(tmp_path: Path, corner: Path) -> None:
    out = tmp_path / "pddl"
    assert danli("plan", str(corner), "--goal", "Mug isClean", "--write-pddl", str(out)).returncode == 0
    (out / "plan.txt").unlink()
    tasks, errors = load_tasks([f"{out}/domain.pddl:{out}/problem.pddl", str(out)], [])
    assert errors == [] and len(tasks) == 2
    records = run_comparison(tasks, ["fast-downward"], tmp_path / "res", progress=False)
    assert all(r["status"] == "solved" for r in records)


def test_bad_input_is_one_line_and_the_rest_runs(tmp_path: Path, corner: Path) -> None:
    broken = tmp_path / "broken.json"
    broken.write_text("{ nope")
    run = danli("compare", str(corner), str(broken), "--goal", "Mug isClean", "--planners", "fast-downward,fast-downwrd",
                "--out", str(tmp_path / "out"), "--no-progress")
    assert run.returncode == 1
    assert "broken.json:1:3: malformed JSON" in run.stderr
    assert "unknown planner `fast-downwrd` (did you mean `fast-downward`?); known: fast-downward," in run.stderr
    assert "Traceback" not in run.stderr
    assert "fast-downward " in run.stdout and "1       0" in run.stdout


def test_unknown_planner_option_lists_the_known_ones(tmp_path: Path, corner: Path) -> None:
    run = danli("compare", str(corner), "--goal", "Mug isClean", "--planners", "fast-downward@serch=astar(blind())",
                "--out", str(tmp_path / "out"), "--no-progress")
    assert run.returncode == 2
    assert "unknown option `serch` (did you mean `search`?); known: grounder, head_start_s, inline_s, phase_s, search" in run.stderr


def test_a_crashing_planner_is_a_recorded_failure(tmp_path: Path, corner: Path) -> None:
    tasks, _ = load_tasks([str(corner)], ["Mug isClean"])
    records = run_comparison(tasks, ["tests.helpers.planners:CrashingPlanner"], tmp_path / "out", progress=False)
    assert records[0]["status"] == "error" and "RuntimeError: the planner fell over" in records[0]["message"]


def test_an_answer_after_the_limit_is_a_timeout(tmp_path: Path, corner: Path) -> None:
    tasks, _ = load_tasks([str(corner)], ["Mug isClean"])
    records = run_comparison(tasks, ["tests.helpers.planners:LatePlanner"], tmp_path / "out", timeout_s=0.5, progress=False)
    assert records[0]["status"] == "timeout"
    assert "past the 0.5 s limit" in records[0]["message"]


def test_the_coverage_legend_lists_every_planner() -> None:
    pytest.importorskip("matplotlib")
    records = [{"problem": "p", "planner": "fast-downward", "status": "solved", "time_s": 0.1},
               {"problem": "p", "planner": "pyperplan", "status": "timeout", "time_s": 20.0}]
    figure = coverage_figure(records, ["fast-downward", "pyperplan", "symk"])
    legend = [text.get_text() for text in figure.axes[0].get_legend().get_texts()]
    assert legend == ["fast-downward (1 solved)", "pyperplan (0 solved)", "symk (0 solved)"]


def _downward_processes(mark: str) -> list[int]:
    """Fast Downward processes started under this test: their environment holds `mark` (other runs on the machine
    are not counted; an orphan keeps its environment when it loses its parent)."""
    binary, needle = str(downward_binary()), f"DANLI_TEST_MARK={mark}".encode()
    found = []
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            if binary in Path(f"/proc/{pid}/cmdline").read_bytes().decode(errors="replace") and \
                    needle in Path(f"/proc/{pid}/environ").read_bytes().split(b"\0"):
                found.append(int(pid))
        except OSError:
            continue
    return found


def test_time_out_leaves_no_process_behind(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    mark = uuid.uuid4().hex
    monkeypatch.setenv("DANLI_TEST_MARK", mark)
    tasks, _ = load_tasks([str(ROOT / "examples" / "kitchen.json")], ["Sandwich parentReceptacles DiningTable", "Salad parentReceptacles "
                                                                                                                "DiningTable"])
    records = run_comparison(tasks, ["fast-downward-opt"], tmp_path / "out", timeout_s=1.0, progress=False)
    assert records[0]["status"] == "timeout"
    assert _downward_processes(mark) == []


def test_ray_backend_in_local_mode(tmp_path: Path, corner: Path) -> None:
    ray = pytest.importorskip("ray")
    tasks, _ = load_tasks([str(corner)], ["Mug isClean"])
    records = run_comparison(tasks, ["fast-downward", "fast-downward-opt"], tmp_path / "out", workers=2, backend="ray", progress=False)
    assert sorted(r["status"] for r in records) == ["solved", "solved"]
    assert not ray.is_initialized(), "the Ray instance the comparison started is shut down"


def test_sigterm_ends_a_comparison_cleanly(tmp_path: Path) -> None:
    """A scheduler's SIGTERM mid-run: exit 143 with one line on how to resume, and nothing of the run left 5 s later
    (workers, their isolated planners and the planners' own processes)."""
    pytest.importorskip("up_pyperplan")
    out = tmp_path / "out"
    command = [sys.executable, "-m", "cli.main", "compare", str(ROOT / "examples" / "kitchen.json"), "--no-prune",
               "--goal", "Sandwich parentReceptacles DiningTable", "--goal", "Salad parentReceptacles DiningTable",
               "--planners", "fast-downward-opt,pyperplan", "--timeout", "120", "--workers", "2", "--out", str(out),
               "--no-progress"]
    run = subprocess.Popen(command, cwd=ROOT, env={**os.environ, "PYTHONPATH": str(ROOT)}, stdout=subprocess.PIPE,
                           stderr=subprocess.PIPE, text=True, start_new_session=True)
    try:
        stop = time.monotonic() + 60
        # main, resource tracker, fork server, 2 workers, then a planner child: the workers are solving
        while len(processes_of_session(run.pid)) < 6 and time.monotonic() < stop:
            time.sleep(0.2)
        time.sleep(1.0)
        run.send_signal(signal.SIGTERM)
        _, err = run.communicate(timeout=60)
    finally:
        if run.poll() is None:
            os.killpg(run.pid, signal.SIGKILL)
            run.wait()
    assert run.returncode == 143, err
    [line] = err.strip().splitlines()
    assert line.startswith("danli: interrupted by SIGTERM: ") and line.endswith("run the same command again to resume")
    time.sleep(5)
    assert processes_of_session(run.pid) == []


def test_a_planners_multi_line_message_is_kept_on_one_line_and_bounded() -> None:
    message = "_InactiveRpcError: status = UNAVAILABLE\n  details = \"Socket closed\"\n\n; its log ends: memory allocation failed"
    assert one_line(message) == ('_InactiveRpcError: status = UNAVAILABLE | details = "Socket closed" | '
                                 "; its log ends: memory allocation failed")
    assert one_line("") == ""
    long = one_line("x" * 5000)
    assert len(long) == MESSAGE_LIMIT and long.endswith("…")
