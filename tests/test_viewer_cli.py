"""`danli run --html` and `danli eval --html-dir` as a user runs them, on generated episodes."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from danli_plan.sim.episode_generation import generate_episodes
from tests.helpers.command import danli
from tests.helpers.viewer_runs import embedded_data


@pytest.fixture(scope="module")
def episodes(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("episodes")
    generate_episodes(folder, 2, seed=3, split="unseen", families=("Coffee", "Water Plant"), progress=False)
    return folder


def test_run_writes_the_viewer_of_the_episode(episodes: Path, tmp_path: Path) -> None:
    episode = sorted(episodes.glob("*.json"))[0]
    page = tmp_path / "trace.html"
    result = danli("run", str(episode), "--html", str(page), "--json")
    record = json.loads(result.stdout)
    data = embedded_data(page.read_text())
    assert data["episode"] == record["episode"] and data["settings"] == record["settings"] == "danli/oracle/oracle"
    assert len(data["steps"]) == record["agent_length"] + 1
    assert data["goal"]["satisfied"] == record["final_satisfied"] and data["goal"]["success"] == record["success"]
    assert data["dialog"] and all(len(turn) == 2 for turn in data["dialog"])


def test_eval_writes_viewers_of_the_failed_episodes_only(episodes: Path, tmp_path: Path) -> None:
    pages = tmp_path / "failed"
    ok = danli("eval", str(episodes), "--out", str(tmp_path / "ok.jsonl"), "--html-dir", str(pages / "ok"), "--no-progress", "--json")
    assert ok.returncode == 0, ok.stderr
    failed = {Path(r["file"]).stem for r in map(json.loads, (tmp_path / "ok.jsonl").read_text().splitlines()) if not r["success"]}
    assert {p.stem for p in (pages / "ok").glob("*.html")} == failed
    slow = danli("eval", str(episodes), "--out", str(tmp_path / "slow.jsonl"), "--html-dir", str(pages / "slow"), "--plan-timeout", "0.0001",
                 "--no-progress", "--json")
    assert slow.returncode == 0, slow.stderr
    assert {p.stem for p in (pages / "slow").glob("*.html")} == {p.stem for p in episodes.glob("*.json")}
    data = embedded_data(next((pages / "slow").glob("*.html")).read_text())
    assert not data["goal"]["success"] and any(r["error"] == "planner_error" for s in data["steps"] for r in s["recoveries"])
