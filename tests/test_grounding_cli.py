"""`danli eval --perception grounded` end to end on generated episodes, and its bad settings."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from danli_plan.sim.episode_generation import generate_episodes
from tests.helpers.command import danli

FIGURES = {"precision", "recall", "identity_switches", "relation_accuracy", "state_accuracy", "ms_per_frame"}


@pytest.fixture(scope="module")
def episodes(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("episodes")
    generate_episodes(folder, 2, seed=3, split="unseen", families=("Coffee", "Water Plant"), progress=False)
    return folder


def test_eval_with_grounded_perception_reports_the_perception_figures(episodes: Path, tmp_path: Path) -> None:
    out = tmp_path / "grounded.jsonl"
    run = danli("eval", str(episodes), "--perception", "grounded", "--detector-noise", "default,seed=2", "--out", str(out),
                "--no-progress")
    assert run.returncode == 0, run.stderr
    assert "perception (2 episode(s)): instance precision" in run.stdout and "ms per frame" in run.stdout
    assert "frames grounded" in run.stdout
    records = [json.loads(line) for line in out.read_text().splitlines()]
    assert len(records) == 2 and all("error" not in r for r in records)
    assert all(r["settings"] == "danli/grounded/oracle/noise=default,seed=2" for r in records)
    for record in records:
        assert set(record["perception"]) >= FIGURES and 0 < record["perception"]["frames"] < record["perception"]["frames_seen"]
        assert 0.0 <= record["perception"]["precision"] <= 1.0
    summary = json.loads(out.with_suffix(".summary.json").read_text())
    assert set(summary["perception"]) >= FIGURES and summary["perception"]["episodes"] == 2


def test_keyframe_distance_zero_grounds_every_frame_and_says_so(episodes: Path, tmp_path: Path) -> None:
    out = tmp_path / "keyframes.jsonl"
    run = danli("eval", str(episodes), "--perception", "grounded", "--keyframe-distance", "0", "--out", str(out), "--no-progress")
    assert run.returncode == 0, run.stderr
    records = [json.loads(line) for line in out.read_text().splitlines()]
    assert all(r["settings"] == "danli/grounded/oracle/keyframes=0" for r in records)
    assert all(r["perception"]["frames"] == r["perception"]["frames_seen"] == r["agent_length"] > 0 for r in records)


def test_grounded_runs_repeat_whatever_the_hash_seed(tmp_path: Path) -> None:
    generate_episodes(tmp_path / "first", 1, seed=0, split="unseen", progress=False)  # took 44 or 41 steps by the seed
    records = []
    for seed in ("1", "2"):
        out = tmp_path / f"hash{seed}.jsonl"
        run = danli("eval", str(tmp_path / "first"), "--perception", "grounded", "--out", str(out), "--no-progress",
                    env={"PYTHONHASHSEED": seed})
        assert run.returncode == 0, run.stderr
        records.append([{k: v for k, v in json.loads(line).items() if k not in ("time_s", "cpu_s", "perception")}
                        for line in out.read_text().splitlines()])
    assert records[0] == records[1] and len(records[0]) == 1


def test_run_prints_the_perception_figures(episodes: Path) -> None:
    path = sorted(episodes.glob("*.json"))[0]
    run = danli("run", str(path), "--perception", "grounded", "--detector-noise", "none")
    assert run.returncode in (0, 1), run.stderr
    assert "perception: precision" in run.stdout


@pytest.mark.parametrize(("option", "words"), [
    (["--detector-noise", "nosie"], "unknown preset `nosie`"),
    (["--detector-noise", "danli,erode=3"], "erode: expected a value in [0, 1], found 3"),
    (["--detector", "simulater"], "unknown detector `simulater` (did you mean `simulator`?)"),
    (["--keyframe-distance", "-1"], "keyframe distance: expected metres >= 0 (or inf), found -1; hint: 0 grounds every frame"),
])
def test_bad_detector_settings_are_one_line_and_exit_status_2(episodes: Path, tmp_path: Path, option: list[str], words: str) -> None:
    run = danli("eval", str(episodes), "--perception", "grounded", *option, "--out", str(tmp_path / "x.jsonl"), "--no-progress")
    assert run.returncode == 2 and words in run.stderr and len(run.stderr.strip().splitlines()) == 1
