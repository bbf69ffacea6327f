"""The predictor's data: EDH segments cut from generated episodes (annotated from their state changes, their
futures replaying from the cut), real-shaped TEACh instances mixed in up-sampled, the horizon words, and the
incidental subgoals left out of a score."""

from __future__ import annotations

import json
import random
from pathlib import Path

import pytest

torch = pytest.importorskip("torch")

from danli_plan.domain import DomainSpec
from danli_plan.episode import Episode, save_episode
from danli_plan.errors import InstanceTextError
from danli_plan.sim.episode_generation import generate_episode
from danli_plan.subgoal import Subgoal
from learned.config import PRESETS
from learned.evaluation import incidental, score, without_incidental
from learned.examples import (
    HORIZON_WORDS,
    Horizon,
    TextOptions,
    example_text,
    gold_subgoals,
    horizon_of,
    mixed_horizons,
    read_examples,
)
from learned.model_folder import ModelOptions
from learned.predictor import load_predictor
from learned.segments import episode_segments, write_segments
from learned.training import TrainRequest, train_subgoal_model
from learned.vocabulary import SubgoalVocabulary
from tests.helpers.segments import future_replays
from tests.helpers.teach_edh import kitchen


@pytest.fixture(scope="module")
def toast_episode() -> Episode:
    return generate_episode(0, seed=3, split="seen", families=["Plate Of Toast"]).episode


def test_segments_grow_the_history_and_annotate_their_future_from_state_changes(toast_episode: Episode, teach: DomainSpec) -> None:
    segments = episode_segments(toast_episode, teach, random.Random(0), 4)
    assert segments
    history = len(toast_episode.driver_action_history)
    future = [a.to_dict() for a in toast_episode.driver_actions_future]
    vocabulary = SubgoalVocabulary.of(teach)
    for segment in segments:
        cut, stop = segment["danli_segment"]["cut"], segment["danli_segment"]["stop"]
        assert len(segment["driver_action_history"]) == history + cut
        names = [a["action_name"] for a in segment["driver_actions_future"]]
        looks = len(names) - (stop - cut)
        assert names[looks:] == [a["action_name"] for a in future[cut:stop]]
        assert set(names[:looks]) <= {"Look Up", "Look Down"}
        assert horizon_of(segment) is Horizon.SEGMENT
        done, todo = segment["danli_subgoals"]["completed"], segment["danli_subgoals"]["future"]
        assert all(vocabulary.knows(Subgoal(p, q, d)) for p, q, d in done + todo)
        if any(a["action_name"] == "Slice" for a in future[cut:stop]):
            assert ["Bread", "isSliced", None] in todo


def test_a_segment_s_future_replays_from_the_world_at_its_cut(toast_episode: Episode, teach: DomainSpec) -> None:
    for segment in episode_segments(toast_episode, teach, random.Random(1), 3):
        assert future_replays(toast_episode, segment)


def test_written_segments_resume_and_train_as_next_step_instances(toast_episode: Episode, teach: DomainSpec, tmp_path: Path) -> None:
    save_episode(toast_episode, tmp_path / "episodes" / "seen_0000.json")
    first = write_segments([tmp_path / "episodes"], tmp_path / "segments", teach, 2, progress=False)
    assert first == len(list((tmp_path / "segments").glob("*.json"))) > 0
    assert write_segments([tmp_path / "episodes"], tmp_path / "segments", teach, 2, progress=False) == 0
    examples = read_examples([tmp_path / "segments"], teach, SubgoalVocabulary.of(teach), TextOptions(horizon_words=True))
    assert all(e.text.startswith(HORIZON_WORDS[Horizon.SEGMENT]) for e in examples)


def test_the_horizon_is_the_instance_s_own_unless_stated(teach: DomainSpec) -> None:
    episode = {"format": "danli-episode", "dialog_history": [["Commander", "make coffee"]]}
    assert horizon_of(episode) is Horizon.TASK
    assert horizon_of(kitchen()) is Horizon.SEGMENT
    assert horizon_of({**kitchen(), "danli_horizon": "task"}) is Horizon.TASK
    text = example_text(episode, teach, TextOptions(horizon_words=True), Horizon.SEGMENT)
    assert text == f"{HORIZON_WORDS[Horizon.SEGMENT]} Commander: Make coffee."
    with pytest.raises(InstanceTextError, match="danli_horizon: expected one of task, segment"):
        horizon_of({"danli_horizon": "week"})


def test_dialog_first_ignores_the_text_actions(teach: DomainSpec) -> None:
    instance = {"dialog_history": [["Driver", "hi"], ["Commander", "rinse the mug"]],
                "driver_action_history": [{"action_name": "Text", "oid": None}, {"action_name": "Pickup", "oid": "Mug_0"},
                                          {"action_name": "Text", "oid": None}]}
    interleaved = example_text({**instance, "dialog_history": [*instance["dialog_history"], ["Driver", "done"]]}, teach, TextOptions())
    assert interleaved.index("pick up mug 0") < interleaved.index("Done")
    first = example_text({**instance, "dialog_history": [*instance["dialog_history"], ["Driver", "done"]]}, teach,
                         TextOptions(dialog_first=True))
    assert first.index("Done") < first.index("pick up mug 0")


def test_incidental_subgoals_are_tools_and_objects_the_commander_never_names(teach: DomainSpec) -> None:
    said = "make a salad with a slice of tomato on a plate"
    assert incidental(Subgoal("Knife", "parentReceptacles", "CounterTop"), said, teach)
    assert incidental(Subgoal("Knife", "isPickedUp"), said, teach)
    assert incidental(Subgoal("SaltShaker", "parentReceptacles", "CounterTop"), said, teach)
    assert not incidental(Subgoal("TomatoSliced", "parentReceptacles", "Plate"), said, teach)
    assert not incidental(Subgoal("Apple", "parentReceptacles", "DiningTable"), "put all the fruit on the table", teach)
    assert not incidental(Subgoal("Tomato", "isSliced"), said, teach)
    instance = {"dialog_history": [["Commander", said]]}
    gold = [((), (Subgoal("Tomato", "isSliced"), Subgoal("Knife", "parentReceptacles", "CounterTop"),
                  Subgoal("TomatoSliced", "parentReceptacles", "Plate")))]
    predicted = [((), (Subgoal("Tomato", "isSliced"), Subgoal("TomatoSliced", "parentReceptacles", "Plate")))]
    assert score(gold, predicted).patient == pytest.approx(1 / 3)
    assert score(without_incidental(gold, [instance], teach), without_incidental(predicted, [instance], teach)).patient == 1.0


def _real_shaped(folder: Path, n: int) -> Path:
    """`n` TEACh-shaped instances (the kitchen fixture with varied dialogs), annotated from state_changes."""
    folder.mkdir(parents=True)
    openers = ["what shall I do?", "hi, task?", "hello", "what do you need", "ready"]
    for k in range(n):
        data = kitchen()
        data["dialog_history"] = [["Driver", openers[k % len(openers)]], data["dialog_history"][1]]
        data["instance_id"] = f"real_{k}"
        (folder / f"real_{k}.edh0.json").write_text(json.dumps(data))
    return folder


def test_horizon_words_are_added_only_when_the_data_mixes_horizons(tmp_path: Path) -> None:
    real = _real_shaped(tmp_path / "real", 1)
    generated = tmp_path / "generated"
    save_episode(generate_episode(0, seed=3, split="seen", families=["Plate Of Toast"]).episode, generated / "seen_0000.json")
    assert mixed_horizons([generated, real]) and not mixed_horizons([generated]) and not mixed_horizons([real])


def test_real_instances_mix_in_up_sampled_and_a_tiny_model_learns_them(tmp_path: Path, teach: DomainSpec) -> None:
    real = _real_shaped(tmp_path / "real", 4)
    generated = tmp_path / "generated"
    episode = generate_episode(0, seed=3, split="seen", families=["Plate Of Toast"]).episode
    save_episode(episode, generated / "seen_0000.json")
    request = TrainRequest((generated,), tmp_path / "model", PRESETS["tiny"], 120, ModelOptions(horizon_words=True),
                           held_out_percent=0, progress=False, upsample=((real, 5),))
    report = train_subgoal_model(request)
    assert report.examples == 1 + 4 * 5
    predictor = load_predictor(tmp_path / "model")
    instance = json.loads((real / "real_0.edh0.json").read_text())
    completed, future = gold_subgoals(instance, teach, predictor.loaded.vocabulary, "real_0")
    assert len(future) >= 3
    prediction = predictor.predict(instance)
    assert (prediction.completed, prediction.future) == (completed, future)
