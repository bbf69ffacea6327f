"""SIGTERM and SIGKILL of `danli eval` and `danli compare` as a job scheduler sends them: nothing of the run is
left 5 s later, and the same command run again completes with every record exactly once."""

from __future__ import annotations

import json
import signal
from collections import Counter
from pathlib import Path

import pytest

from danli_plan.sim.episode_generation import generate_episodes
from tests.helpers.command import danli
from tests.helpers.edh_toy import write_toy_episodes
from tests.helpers.processes import left_after, processes_of_session, signal_when, start_danli


@pytest.fixture(scope="module")
def episodes(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("episodes")
    generate_episodes(folder, 4, seed=5, split="unseen", families=("Coffee", "Water Plant"), progress=False)
    return folder


def _lines(path: Path) -> list[dict]:
    return [json.loads(line) for line in path.read_text().splitlines()] if path.is_file() else []


def _has_a_record(path: Path) -> bool:
    return path.is_file() and path.read_text().count("\n") >= 1


def test_sigterm_of_eval_leaves_nothing_and_the_rerun_completes_each_episode_once(episodes: Path, tmp_path: Path) -> None:
    out = tmp_path / "eval.jsonl"
    args = ("eval", str(episodes), "--workers", "2", "--out", str(out), "--no-progress")
    run = start_danli(*args)
    err = signal_when(run, lambda: _has_a_record(out), signal.SIGTERM)
    assert run.returncode == 143, err
    [line] = err.strip().splitlines()
    assert line.startswith("danli: interrupted by SIGTERM: ") and line.endswith("run the same command again to resume")
    assert left_after(run.pid) == []
    kept = len(_lines(out))
    assert 1 <= kept < 4
    again = danli(*args)
    assert again.returncode in (0, 1), again.stderr
    files = Counter(record["file"] for record in _lines(out))
    assert sorted(files.values()) == [1, 1, 1, 1]
    assert set(files) == {str(p) for p in episodes.glob("*.json")}


def test_sigterm_of_compare_leaves_nothing_and_the_rerun_completes_each_job_once(corner: Path, tmp_path: Path) -> None:
    out = tmp_path / "out"
    # Fast Downward's search process for each job (no in-process search), and enough jobs that some are left
    # when the first record appears.
    goals = ["Mug isClean", "Mug isFilledWithCoffee", "Mug isPickedUp", "Apple isPickedUp", "Cabinet isOpen",
             "Mug isFilledWithWater"] * 4
    tasks = []
    for n, goal in enumerate(goals):
        tasks.append(tmp_path / f"task{n}.json")
        tasks[-1].write_text(json.dumps({"world": corner.name, "subgoals": [goal]}))
    args = ("compare", *map(str, tasks), "--planners", "fast-downward-first", "--workers", "2", "--out", str(out), "--no-progress")
    run = start_danli(*args)
    err = signal_when(run, lambda: _has_a_record(out / "results.jsonl"), signal.SIGTERM)
    assert run.returncode == 143, err
    assert left_after(run.pid) == []
    kept = len(_lines(out / "results.jsonl"))
    assert 1 <= kept < len(goals)
    again = danli(*args)
    assert again.returncode == 0, again.stderr
    jobs = Counter((r["problem"], r["planner"]) for r in _lines(out / "results.jsonl"))
    assert sorted(jobs) == sorted((f"task{n}", "fast-downward-first") for n in range(len(goals))) and set(jobs.values()) == {1}


def test_sigkill_of_eval_leaves_no_process(episodes: Path, tmp_path: Path) -> None:
    """SIGKILL cannot be caught: the workers, the fork server and the planners die by themselves."""
    out = tmp_path / "eval.jsonl"
    run = start_danli("eval", str(episodes), "--workers", "2", "--out", str(out), "--no-progress")
    # main, resource tracker, fork server and 2 workers: the episodes are running
    signal_when(run, lambda: len(processes_of_session(run.pid)) >= 5, signal.SIGKILL)
    assert run.returncode == -signal.SIGKILL
    assert left_after(run.pid) == []


def _one_line_on_how_to_resume(err: str, signal_name: str, resume: str) -> None:
    [line] = err.strip().splitlines()
    assert line.startswith(f"danli: interrupted by {signal_name}: ") and line.endswith(resume), err


def test_sigterm_of_sim_generate_keeps_the_episodes_and_the_rerun_writes_the_rest(tmp_path: Path) -> None:
    out = tmp_path / "episodes"
    args = ("sim", "generate", "--n", "6", "--seed", "2", "--tasks", "Coffee", "--workers", "2", "--out", str(out),
            "--no-progress")
    run = start_danli(*args)
    err = signal_when(run, lambda: any(out.glob("*.json")), signal.SIGTERM)
    assert run.returncode == 143, err
    _one_line_on_how_to_resume(err, "SIGTERM", "run the same command again to resume")
    assert left_after(run.pid) == []
    kept = len(list(out.glob("*.json")))
    assert 1 <= kept < 6
    again = danli(*args)
    assert again.returncode == 0, again.stderr
    assert "kept from before" in again.stdout and len(list(out.glob("*.json"))) == 6


def test_sigterm_of_teach_plan_keeps_the_plans_and_the_rerun_plans_the_rest(tmp_path: Path) -> None:
    edh = json.loads((Path(__file__).parent / "fixtures" / "teach" / "kitchen.edh.json").read_text())
    files = []
    for n in range(4):
        files.append(tmp_path / f"edh_{n}.json")
        files[-1].write_text(json.dumps({**edh, "instance_id": f"kitchen_{n}"}))
    out = tmp_path / "plans"
    args = ("teach", "plan", *map(str, files), "--out", str(out), "--no-progress")
    run = start_danli(*args)
    err = signal_when(run, lambda: any(out.glob("*.plan.json")), signal.SIGTERM)
    assert run.returncode == 143, err
    _one_line_on_how_to_resume(err, "SIGTERM", "run the same command again to resume")
    assert left_after(run.pid) == []
    again = danli(*args)
    assert again.returncode in (0, 1), again.stderr
    assert sorted(p.name for p in out.glob("*.plan.json")) == [f"kitchen_{n}.plan.json" for n in range(4)]


def test_sigterm_of_train_saves_a_checkpoint_that_resume_continues(tmp_path: Path) -> None:
    pytest.importorskip("torch")
    data = write_toy_episodes(tmp_path / "data", 24)
    out = tmp_path / "model"
    args = ("train", "subgoals", "--data", str(data), "--out", str(out), "--config", "tiny", "--steps", "60",
            "--checkpoint-every", "10", "--no-progress")
    run = start_danli(*args)
    err = signal_when(run, lambda: (out / "config.json").is_file(), signal.SIGTERM)  # the first checkpoint: training
    assert run.returncode == 143, err
    _one_line_on_how_to_resume(err.strip().splitlines()[-1], "SIGTERM", "run the same command with --resume to continue")
    config = json.loads((out / "config.json").read_text())
    assert 0 < config["training"]["step"] < 60
    again = danli(*args, "--resume")
    assert again.returncode == 0, again.stderr
    assert json.loads((out / "config.json").read_text())["training"]["step"] == 60
