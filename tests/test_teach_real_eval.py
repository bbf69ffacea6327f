"""Real TEACh instances end to end: `danli teach episode`, then `danli run` and `danli eval` on EDH files
(and the episode files built from them), in EDH and TfD mode, with a bad file in the folder."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from cli.main import main
from danli_plan.agent.runnable import load_runnable
from danli_plan.domain import DomainSpec
from danli_plan.episode_mode import Mode
from tests.helpers.teach_edh import room_edh

WHOLE_GAME = {"agents": {}, "objects": {  # the TfD goal: the knife and the mug moved, nothing opened
    "Knife|-00.50|+01.10|+01.20": {"simbotPickedUp": 1, "simbotLastParentReceptacle": "CounterTop|+00.00|+00.90|-01.00"},
    "Mug|-00.20|+00.90|-01.00": {"simbotPickedUp": 1, "simbotLastParentReceptacle": "Sink|-01.50|+00.90|-01.00|SinkBasin"}}}


@pytest.fixture()
def folder(tmp_path: Path) -> Path:
    (tmp_path / "room.edh0.json").write_text(json.dumps(room_edh(final_state_diff=WHOLE_GAME)))
    (tmp_path / "broken.edh1.json").write_text(json.dumps({"instance_id": "broken.edh1", "dialog_history": []}))
    return tmp_path


def summary_of(out: Path) -> dict:
    return json.loads(out.with_suffix(".summary.json").read_text())


def test_eval_runs_edh_files_scored_as_teach_and_lists_the_bad_ones(folder: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "edh.jsonl"
    assert main(["eval", str(folder), "--out", str(out), "--no-progress"]) == 2  # a bad file: status 2, the rest evaluated
    printed = capsys.readouterr()
    assert "broken.edh1.json: driver_action_history: missing key" in printed.err
    summary = summary_of(out)
    assert summary["per_task"]["TEACh instance"]["SR"] == 100.0
    assert len(summary["skipped_files"]) == 1
    record = json.loads(out.read_text().splitlines()[0])
    assert (record["init_total"], record["init_satisfied"], record["reference_length"]) == (4, 2, 3)
    assert record["object_ids"]["Mug_0"] == "Mug|-00.20|+00.90|-01.00"
    assert record["scene"]["matches_expected"] is True


def test_eval_in_tfd_mode_starts_the_game_over(folder: Path, tmp_path: Path) -> None:
    out = tmp_path / "tfd.jsonl"
    main(["eval", str(folder / "room.edh0.json"), "--mode", "tfd", "--out", str(out), "--no-progress"])
    record = json.loads(out.read_text().splitlines()[0])
    assert record["settings"].endswith("/tfd") and record["mode"] == "tfd"
    assert record["success"] is True and record["reference_length"] == 6
    assert (record["init_total"], record["init_satisfied"]) == (8, 4)


def test_teach_episode_writes_a_file_that_run_and_eval_take(folder: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out_dir = tmp_path / "episodes"
    assert main(["teach", "episode", str(folder / "room.edh0.json"), "--out", str(out_dir)]) == 0
    printed = capsys.readouterr().out
    assert "11 objects" in printed and "parents: part 1, history 1, footprint 4, none 1" in printed and "fit no receptacle" in printed
    built = out_dir / "room.edh0.episode.json"
    data = json.loads(built.read_text())
    assert data["format"] == "danli-teach-episode" and data["object_ids"]["Fork_0"] == "Fork|+01.00|+01.50|+01.00"
    assert main(["run", str(built)]) == 0
    assert "TEACh objectIds: " in capsys.readouterr().out
    main(["eval", str(built), "--mode", "tfd", "--out", str(tmp_path / "x.jsonl"), "--no-progress"])
    assert "mode: this episode was built for EDH, not TFD" in capsys.readouterr().out  # recorded as an episode that could not run


def test_teach_episode_names_a_bad_file_and_goes_on(folder: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["teach", "episode", str(folder / "broken.edh1.json"), str(folder / "room.edh0.json"), "--out", str(tmp_path)])
    assert code == 2 and (tmp_path / "room.edh0.episode.json").is_file()
    assert "broken.edh1.json: driver_action_history: missing key" in capsys.readouterr().err


def test_a_generated_episode_in_tfd_mode_starts_before_its_history(teach: DomainSpec, tmp_path: Path) -> None:
    from danli_plan.sim.episode_generation import generate_episodes

    generate_episodes(tmp_path, 1, seed=3, split="unseen", progress=False)  # its episode 0 has a history
    with_history = [p for p in sorted(tmp_path.glob("*.json")) if json.loads(p.read_text())["driver_action_history"]]
    assert with_history
    path = with_history[0]
    edh, tfd = load_runnable(path, Mode.EDH, teach), load_runnable(path, Mode.TFD, teach)
    data = json.loads(path.read_text())
    assert tfd.touched == () and tfd.subgoal_input["driver_action_history"] == []
    assert tfd.reference_length == len(data["driver_action_history"]) + len(data["driver_actions_future"])
    assert len(tfd.gold_future) == len(data["danli_subgoals"]["completed"]) + len(data["danli_subgoals"]["future"])
    assert [list(t) for t in tfd.dialog] == data["extras"]["tfd_dialog"]
    assert tfd.scene.world != edh.scene.world
