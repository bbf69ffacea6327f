"""Interleaved EDH segments: the dialog said step by step and stopped at the cut, the driver's turns as `Text`
actions at their places in the history, the future to the driver's next turn, replaying from the cut."""

from __future__ import annotations

import json
import random
from dataclasses import replace
from pathlib import Path

import pytest

from cli.main import main
from danli_plan.domain import DomainSpec
from danli_plan.episode import Episode, save_episode
from danli_plan.sim.dialog import interleaved_dialog
from danli_plan.sim.episode_generation import generate_episode
from danli_plan.verbalise import instance_text
from learned.segments import interleaved_segments
from tests.helpers.segments import future_replays
from tests.helpers.step_worlds import episode_steps


@pytest.fixture(scope="module")
def sandwich() -> Episode:
    return generate_episode(2, seed=0, split="seen", families=["Sandwich"]).episode


def test_the_interleaved_dialog_tells_each_step_before_it_is_done(sandwich: Episode, teach: DomainSpec) -> None:
    steps = episode_steps(sandwich)
    turns = interleaved_dialog(sandwich.task, steps, sandwich.world, teach, random.Random(0))
    tags = [t for _, _, t in turns]
    assert tags == sorted(tags) and tags[0] == 0 and tags[-1] == len(steps)
    assert {role for role, _, _ in turns} == {"Commander", "Driver"}
    assert interleaved_dialog(sandwich.task, steps, sandwich.world, teach, random.Random(0)) == turns


def test_interleaved_segments_stop_the_dialog_at_the_cut(sandwich: Episode, teach: DomainSpec) -> None:
    segments = interleaved_segments(sandwich, teach, random.Random(1), 4)
    assert len(segments) >= 2
    whole = interleaved_dialog(sandwich.task, episode_steps(sandwich), sandwich.world, teach, random.Random(1))
    history = len(sandwich.driver_action_history)
    for segment in segments:
        dialog = [tuple(t) for t in segment["dialog_history"]]
        assert dialog == [(role, text) for role, text, _ in whole[:len(dialog)]]
        assert all(at > whole[len(dialog) - 1][2] for _, _, at in whole[len(dialog):])  # nothing said after the cut
        actions = segment["driver_action_history"]
        texts = [a for a in actions if a["action_name"] == "Text"]
        assert [a["utterance"] for a in texts] == [text for role, text in dialog if role == "Driver"]
        assert len(actions) - len(texts) == history + segment["danli_segment"]["cut"]
        assert [a["time_start"] for a in actions] == sorted(a["time_start"] for a in actions)
        assert segment["danli_subgoals"]["future"]
        assert segment["danli_segment"]["interleaved"]


def test_an_interleaved_segment_reads_in_time_order_and_its_future_replays(sandwich: Episode, teach: DomainSpec) -> None:
    later = [s for s in interleaved_segments(sandwich, teach, random.Random(1), 4) if s["danli_segment"]["cut"] > 0]
    assert later
    for segment in later:
        text = instance_text(segment, teach)
        last_driver = [u for role, u in segment["dialog_history"] if role == "Driver"][-1]
        assert text.index("Follower go for") < text.lower().index(last_driver.lower()[:8])
        assert future_replays(sandwich, segment)


def test_an_episode_without_step_records_gives_no_interleaved_segment(sandwich: Episode, teach: DomainSpec) -> None:
    old = replace(sandwich, extras={k: v for k, v in sandwich.extras.items() if k != "step_ends"})
    assert interleaved_segments(old, teach, random.Random(1), 4) == []


def test_the_command_writes_interleaved_segments_and_resumes(sandwich: Episode, tmp_path: Path,
                                                             capsys: pytest.CaptureFixture[str]) -> None:
    save_episode(sandwich, tmp_path / "episodes" / "seen_0002.json")
    argv = ["edh-segments", str(tmp_path / "episodes"), "--out", str(tmp_path / "segments"), "--interleaved",
            "--per-episode", "2", "--no-progress", "--json"]
    assert main(argv) == 0
    written = json.loads(capsys.readouterr().out)["written"]
    files = sorted((tmp_path / "segments").glob("*.json"))
    assert written == len(files) == 2
    assert all(json.loads(f.read_text())["danli_segment"]["interleaved"] for f in files)
    assert main(argv) == 0 and json.loads(capsys.readouterr().out)["written"] == 0


def test_teach_diff_segments_record_less_of_the_scene_and_the_same_future(sandwich: Episode, tmp_path: Path) -> None:
    save_episode(sandwich, tmp_path / "episodes" / "seen_0002.json")
    for name, flags in (("full", []), ("diff", ["--teach-diff"])):
        argv = ["edh-segments", str(tmp_path / "episodes"), "--out", str(tmp_path / name), "--interleaved", "--no-progress"]
        assert main([*argv, *flags]) == 0
    pairs = [(json.loads(f.read_text()), json.loads((tmp_path / "diff" / f.name).read_text()))
             for f in sorted((tmp_path / "full").glob("*.json"))]
    assert pairs
    for full, diff in pairs:
        assert diff["danli_subgoals"]["future"] == full["danli_subgoals"]["future"]
        assert diff["danli_segment"]["teach_diff"] and "teach_diff" not in full["danli_segment"]
        facts = [sum(map(len, s["init_state_diff"]["objects"].values())) for s in (full, diff)]
        assert facts[1] < facts[0]
        assert not any(r.get("isDirty") for r in diff["init_state_diff"]["objects"].values() if "simbotPickedUp" not in r)
