"""`danli eval`, `danli run` and `danli recovery show` as a user runs them, on a few generated episodes."""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path

import pytest

from cli.main import main
from danli_plan.sim.episode_generation import generate_episodes
from tests.helpers.command import danli


@pytest.fixture(scope="module")
def episodes(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("episodes")
    generate_episodes(folder, 2, seed=3, split="unseen", families=("Coffee", "Water Plant"), progress=False)
    return folder


def _records(path: Path) -> list[dict]:
    return [json.loads(line) for line in path.read_text().splitlines()]


def test_eval_reports_the_metrics_per_task_and_resumes(episodes: Path, tmp_path: Path) -> None:
    out = tmp_path / "runs" / "danli.jsonl"
    first = danli("eval", str(episodes), "--out", str(out), "--no-progress")
    assert first.returncode == 0, first.stderr
    assert "| all " in first.stdout and "PLW-SR" in first.stdout and "failure reasons" in first.stdout
    records = _records(out)
    assert len(records) == 2 and all(r["settings"] == "danli/oracle/oracle" for r in records)
    summary = json.loads(out.with_suffix(".summary.json").read_text())
    assert summary["overall"]["episodes"] == 2 and set(summary["failures"]) >= {"no plan", "grounding"}
    out.write_text(json.dumps(records[0]) + "\n" + json.dumps(records[1])[:25])  # interrupted while writing the second
    again = danli("eval", str(episodes), "--out", str(out), "--no-progress", "--json")
    assert again.returncode == 0, again.stderr
    assert sorted(r["episode"] for r in _records(out)) == sorted(r["episode"] for r in records)
    assert json.loads(again.stdout)["overall"] == summary["overall"]


def test_eval_with_other_agents_and_the_ray_backend(episodes: Path, tmp_path: Path) -> None:
    pytest.importorskip("ray")
    out = tmp_path / "runs.jsonl"
    run = danli("eval", str(episodes), "--agent", "pap", "--perception", "noisy", "--subgoals", "rules", "--no-replan",
                "--out", str(out), "--no-progress", "--workers", "2", "--backend", "ray", "--json")
    assert run.returncode == 0, run.stderr
    assert json.loads(run.stdout)["settings"] == "pap/noisy/rules/no-replan"
    assert len(_records(out)) == 2


def test_eval_with_a_perception_named_as_a_class_path(episodes: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    log = tmp_path / "seeds.txt"
    monkeypatch.setenv("DANLI_TEST_PERCEPTION_LOG", str(log))
    spec = "tests.plugin_perception:LoggingPerception"
    mine = danli("eval", str(episodes), "--perception", spec, "--out", str(tmp_path / "mine.jsonl"), "--no-progress", "--json")
    assert mine.returncode == 0, mine.stderr
    oracle = danli("eval", str(episodes), "--out", str(tmp_path / "oracle.jsonl"), "--no-progress", "--json")
    assert json.loads(mine.stdout)["settings"] == f"danli/{spec}/oracle"
    assert json.loads(mine.stdout)["overall"] == json.loads(oracle.stdout)["overall"]
    assert len(log.read_text().split()) == 2


def test_eval_help_lists_the_registered_names() -> None:
    text = danli("eval", "--help").stdout
    for name in ("pap (hand-written procedures", "noisy (missed detections", "rules (read from the dialog", "sim (the built-in",
                 "fast-downward-opt"):
        assert name in " ".join(text.split()).replace("- ", "-")  # argparse wraps lines after a hyphen


def test_run_prints_the_trace(episodes: Path) -> None:
    episode = min(episodes.glob("*.json"))
    run = danli("run", str(episode))
    assert run.returncode in (0, 1), run.stderr
    assert "subgoal " in run.stdout and "plan solved" in run.stdout and "Stop" in run.stdout
    data = json.loads(danli("run", str(episode), "--json").stdout)
    assert {e["event"] for e in data["trace"]} >= {"subgoal", "plan", "action", "outcome"}


def test_recovery_show_prints_the_trees(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["recovery", "show"]) == 0
    text = capsys.readouterr().out
    assert "pre-execution errors" in text and "clear_receptacle" in text
    assert main(["recovery", "show", "--json"]) == 0
    assert set(json.loads(capsys.readouterr().out)["trees"]) == {"pre-execution", "post-execution", "planning"}


@pytest.mark.parametrize(("args", "message"), [
    (["eval", "{tmp}/nowhere"], "no such file or folder"),
    (["eval", "{corrupt}"], "malformed JSON"),
    (["eval", "{episodes}", "--agent", "danly"], "unknown agent `danly` (did you mean `danli`?); known: danli, pap"),
    (["eval", "{episodes}", "--environment", "simm"], "unknown environment `simm` (did you mean `sim`?); known: sim"),
    (["eval", "{episodes}", "--perception", "tests.plugin_perception:Nothing"], "module `tests.plugin_perception` has no `Nothing`"),
    (["eval", "{episodes}", "--backend", "spark"], "unknown backend `spark`"),
    (["eval", "{episodes}", "--subgoals", "learned"], "needs a trained model: add --model DIR"),
    (["eval", "{episodes}", "--subgoals", "learned", "--model", "{tmp}"], "subgoal source `learned` needs the learned predictor"),
    (["run", "{tmp}/missing.json"], "no such file or folder"),
])
def test_bad_input_is_one_clear_line_and_status_2(episodes: Path, tmp_path: Path, args: list[str], message: str,
                                                   capsys: pytest.CaptureFixture[str]) -> None:
    if "needs the learned predictor" in message and importlib.util.find_spec("learned.predictor") is not None:
        pytest.skip("the learned predictor is installed here")
    corrupt = tmp_path / "corrupt.json"
    corrupt.write_text('{"format": "danli-episode", ')
    filled = [a.format(tmp=tmp_path, corrupt=corrupt, episodes=episodes) for a in args]
    status = main([*filled, "--out", str(tmp_path / "o.jsonl")] if args[0] == "eval" else filled)
    lines = capsys.readouterr().err.strip().splitlines()
    assert status == 2 and len(lines) == 1 and message in lines[0]
    assert not (tmp_path / "o.jsonl").exists(), "nothing is written for bad input"
