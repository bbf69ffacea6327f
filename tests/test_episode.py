"""Episode files: a save/load round trip, and errors that name the file and the field."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from danli_plan.episode import (
    ActionRecord,
    Episode,
    EpisodeError,
    episode_to_dict,
    load_episode,
    save_episode,
)
from danli_plan.floor_plan import FloorPlan
from danli_plan.subgoal import Subgoal
from danli_plan.tasks.families import Task
from tests.helpers.worlds import obj, world


def sample(teach) -> Episode:
    scene = world(teach, obj("CounterTop_0"), obj("Mug_0", parents=("CounterTop_0",), isDirty=True), obj("CoffeeMachine_0"))
    return Episode(
        instance_id="seen_0000", game_id="seen_0000", split="seen", seed=7, task=Task("Coffee"),
        floor_plan=FloorPlan(("....", "....")), world=scene,
        dialog_history=(("Driver", "what should i do?"), ("Commander", "make me a coffee pls")),
        driver_action_history=(ActionRecord("Forward"),),
        driver_actions_future=(ActionRecord("Pickup", "Mug_0", 0.5, 0.61), ActionRecord("Stop")),
        completed_subgoals=(),
        future_subgoals=(Subgoal("Mug", "isClean"), Subgoal("Mug", "simbotIsFilledWithCoffee")),
        init_goal_conditions_total=3, init_goal_conditions_satisfied=1,
    )


def write(tmp_path: Path, data: object) -> Path:
    path = tmp_path / "episode.json"
    path.write_text(json.dumps(data))
    return path


def test_round_trip(teach, tmp_path):
    episode = sample(teach)
    path = tmp_path / "out" / "seen_0000.json"
    save_episode(episode, path)
    loaded = load_episode(path)
    assert episode_to_dict(loaded) == episode_to_dict(episode)
    assert loaded.future_subgoals[1] == Subgoal("Mug", "simbotIsFilledWithCoffee")
    assert loaded.driver_actions_future[0] == ActionRecord("Pickup", "Mug_0", 0.5, 0.61)
    assert not list(path.parent.glob(".*.tmp"))


@pytest.mark.parametrize("change, field, words", [
    (lambda d: d.update(format="edh"), "format", "danli-episode"),
    (lambda d: d.pop("split"), "split", "missing"),
    (lambda d: d.update(split="unsen"), "split", "did you mean `unseen`"),
    (lambda d: d["task"].update(name="Cofee"), "task.name", "did you mean `Coffee`"),
    (lambda d: d["task"].update(task_id=1), "task.task_id", "102"),
    (lambda d: d["task"].update(params={"X": "Mug"}), "task.params", "unexpected X"),
    (lambda d: d["dialog_history"].append(["Robot", "hi"]), "dialog_history[2][0]", "Commander"),
    (lambda d: d["dialog_history"].append("hi"), "dialog_history[2]", "[role, utterance]"),
    (lambda d: d["driver_actions_future"][0].update(action_name="PickUp"), "driver_actions_future[0].action_name", "did you mean `Pickup`"),
    (lambda d: d["driver_actions_future"][0].update(x=1.5), "driver_actions_future[0].x", "[0, 1]"),
    (lambda d: d["danli_subgoals"]["future"].append(["Mug", "isClen", None]), "danli_subgoals.future[2]", "isClean"),
    (lambda d: d["world"]["instances"][1].update({"class": "Mugg"}), "world: instances[1].class", "did you mean `Mug`"),
    (lambda d: d.update(expected_init_goal_conditions_total="3"), "expected_init_goal_conditions_total", "whole number"),
    (lambda d: d.update(colour="red"), "colour", "unknown field"),
    (lambda d: d["floor_plan"].update(rows=["..", "x."]), "floor_plan: rows[1]", "`.` or `#`"),
])
def test_errors_name_file_and_field(teach, tmp_path, change, field, words):
    data = episode_to_dict(sample(teach))
    change(data)
    path = write(tmp_path, data)
    with pytest.raises(EpisodeError) as error:
        load_episode(path)
    message = str(error.value)
    assert message.startswith(str(path)) and f" {field}:" in message and words in message
    assert "\n" not in message


def test_malformed_json_and_missing_file(tmp_path):
    path = tmp_path / "bad.json"
    path.write_text("{\"format\": ")
    with pytest.raises(EpisodeError, match=r"bad.json:1:.*malformed JSON"):
        load_episode(path)
    with pytest.raises(EpisodeError, match="cannot read"):
        load_episode(tmp_path / "absent.json")
