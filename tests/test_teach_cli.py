"""`danli teach import | annotate | plan | export` end to end, as a user runs them."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from cli.main import main
from danli_plan.domain import DomainSpec
from danli_plan.episode import save_episode
from danli_plan.world_io import load_world_and_domain
from tests.helpers.teach_edh import KITCHEN, kitchen
from tests.helpers.teach_export import assert_same_world, export_kitchen, plate_of_toast_episode


def test_import_writes_the_world_and_the_mapping(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["teach", "import", str(KITCHEN), "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "13 instances, 2 completed and 6 future subgoals" in out and "note: 1 objects named by state_changes" in out
    _, world = load_world_and_domain(tmp_path / "kitchen.edh1.world.json")
    assert world.agent.holding == "Knife_0"
    info = json.loads((tmp_path / "kitchen.edh1.teach.json").read_text())
    assert info["object_ids"]["Mug_0"] == "Mug|+00.20|+01.00|+00.10" and info["picked_up"] == ["Knife_0"]
    assert info["danli_subgoals"]["future"][0] == ["Tomato", "isSliced", None]
    assert info["goal_conditions"]["init_total"] == 22 and info["goal_conditions"]["init_satisfied"] == 8


def test_a_bad_file_is_one_line_and_the_others_still_import(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    bad = kitchen()
    bad["driver_actions_future"][3]["action_name"] = "Toggle"
    bad_path = tmp_path / "bad.json"
    bad_path.write_text(json.dumps(bad))
    assert main(["teach", "import", str(bad_path), str(KITCHEN), "--out", str(tmp_path / "out")]) == 2
    captured = capsys.readouterr()
    assert captured.err.strip().splitlines() == [
        f"danli: error: {bad_path}: driver_actions_future[3].action_name: unknown TEACh action `Toggle` (did you mean `ToggleOn`?)"]
    assert (tmp_path / "out" / "kitchen.edh1.world.json").is_file()


def test_annotate_prints_subgoals_and_goal_conditions(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["teach", "annotate", str(KITCHEN)]) == 0
    out = capsys.readouterr().out
    assert "future:    (Tomato, isSliced), (Mug, isClean)" in out
    assert "at the start 8 of 22 met (the file expects 8 of 22)" in out
    assert main(["teach", "annotate", str(KITCHEN), "--json"]) == 0
    [record] = json.loads(capsys.readouterr().out)
    assert len(record["goal_conditions"]["components"]) == 11


def test_plan_plans_the_future_subgoals(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["teach", "plan", str(KITCHEN), "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    [record], summary = result["instances"], result["summary"]
    assert [p["status"] for p in record["plans"]] == ["solved"] and len(record["plans"][0]["subgoals"]) == 6
    steps = record["plans"][0]["plan"]
    assert "(Slice Tomato_0 Knife_0)" in steps and "(Place Knife_0 CounterTop_0)" in steps
    assert summary["subgoals_planned"] == 6 and summary["goal_conditions_match_expected"] == 1


def test_plan_each_and_resume(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["teach", "plan", str(KITCHEN), "--each", "--out", str(tmp_path), "--summary"]) == 0
    out = capsys.readouterr().out
    assert "plans: 6 of 6 solved; subgoals planned 6 of 6" in out
    saved = json.loads((tmp_path / "kitchen.edh1.plan.json").read_text())
    assert len(saved["plans"]) == 6
    assert main(["teach", "plan", str(KITCHEN), "--each", "--out", str(tmp_path), "--summary"]) == 0
    again = capsys.readouterr().out
    assert "Goto" not in again and "plans: 6 of 6 solved" in again  # read back, not planned again


def test_export_then_import_gives_the_episode_s_world(teach: DomainSpec, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    start = export_kitchen(teach)
    save_episode(plate_of_toast_episode(teach, start), tmp_path / "episodes" / "seen_0001.json")
    assert main(["teach", "export", str(tmp_path / "episodes"), "--out", str(tmp_path / "edh")]) == 0
    assert "seen_0001.json" in capsys.readouterr().out
    assert main(["teach", "import", str(tmp_path / "edh" / "seen_0001.json"), "--out", str(tmp_path / "back")]) == 0
    _, back = load_world_and_domain(tmp_path / "back" / "seen_0001.world.json")
    assert_same_world(back, start)
    capsys.readouterr()
    assert main(["teach", "plan", str(tmp_path / "edh" / "seen_0001.json"), "--json"]) == 0
    [record] = json.loads(capsys.readouterr().out)["instances"]
    assert record["plans"][0]["subgoals"] == [["Plate", "isClean", None]]  # the episode's own subgoals
