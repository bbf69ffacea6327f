"""Generated episodes: the oracle's reference actions reach the goal in the simulator, histories replay to
the episode's world, the episode records which actions do which gold step, the same seed gives the same
episode, and `danli sim generate|show` work end to end."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from cli.main import main
from danli_plan.domain import load_domain
from danli_plan.environment import INTERACTION_ACTIONS
from danli_plan.episode import episode_to_dict, load_episode, save_episode
from danli_plan.sim.episode_generation import generate_episode
from danli_plan.sim.kitchen_floor_plans import catalogue
from danli_plan.sim.replay import replay, to_action
from danli_plan.sim.scene import Scene
from danli_plan.sim.simulator import Simulator
from danli_plan.subgoal import check_subgoal
from danli_plan.world_io import world_from_dict, world_to_dict

FAMILIES = ("Coffee", "Plate Of Toast", "Put All X In One Y", "Clean All X", "Water Plant")


@pytest.fixture(scope="module")
def episodes(tmp_path_factory: pytest.TempPathFactory) -> list[Path]:
    folder = tmp_path_factory.mktemp("episodes")
    paths = []
    for index, family in enumerate(FAMILIES):
        made = generate_episode(index, seed=11, split="seen", families=[family])
        path = folder / f"{made.episode.instance_id}.json"
        save_episode(made.episode, path)
        paths.append(path)
    return paths


def test_reference_actions_reach_the_goal_from_the_file(episodes):
    for path in episodes:
        episode = load_episode(path)
        assert episode.driver_actions_future, path
        before = replay(episode, actions=())
        after = replay(episode)
        assert not before.status.success and after.status.success, (path, after.status.unsatisfied)
        assert after.failed_actions == episode.extras["oracle_failed_actions"]  # the file replays exactly
        assert (before.status.total, before.status.satisfied) == (episode.init_goal_conditions_total,
                                                                  episode.init_goal_conditions_satisfied)


def test_gold_subgoals_are_domain_subgoals(episodes):
    domain = load_domain("teach")
    for path in episodes:
        episode = load_episode(path)
        assert episode.future_subgoals
        for subgoal in (*episode.completed_subgoals, *episode.future_subgoals):
            assert check_subgoal(subgoal, domain) == subgoal


def test_history_replays_to_the_episode_world():
    # Find a seeded episode with an EDH history, then replay its history from the scene it started in.
    made = next(m for m in (generate_episode(k, seed=2, families=["Plate Of Toast"]) for k in range(8))
                if m.episode.driver_action_history)
    episode = made.episode
    initial = world_from_dict(episode.extras["initial_world"], load_domain("teach").ontology)
    sim = Simulator(Scene(episode.floor_plan, initial), None)
    for record in episode.driver_action_history:
        sim.step(to_action(record))
    assert world_to_dict(sim.world())["instances"] == world_to_dict(episode.world)["instances"]
    assert episode.completed_subgoals


def test_same_seed_same_episode_and_unseen_floor_plans():
    first = generate_episode(4, seed=9, split="unseen", families=["Coffee", "Water Plant"])
    again = generate_episode(4, seed=9, split="unseen", families=["Coffee", "Water Plant"])
    assert episode_to_dict(first.episode) == episode_to_dict(again.episode)
    seen_names = {layout.name for layout in catalogue("seen")}
    assert first.episode.floor_plan.name not in seen_names
    other = generate_episode(5, seed=9, split="unseen", families=["Coffee", "Water Plant"])
    assert episode_to_dict(other.episode) != episode_to_dict(first.episode)


def test_generate_and_show_end_to_end(tmp_path, capsys):
    out = tmp_path / "eps"
    args = ["sim", "generate", "--n", "2", "--seed", "3", "--out", str(out), "--tasks", "coffee,water plant", "--no-progress", "--json"]
    assert main(args) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["written"] == 2 and sorted(p.name for p in out.glob("*.json")) == ["seen_0000.json", "seen_0001.json"]
    (out / "seen_0001.json").write_text("{\"format\": \"danli-episode\"")  # an interrupted write of another tool
    assert main(args) == 0
    again = json.loads(capsys.readouterr().out)
    assert (again["written"], again["resumed"]) == (1, 1)
    parallel = tmp_path / "parallel"
    assert main([*args[:7], str(parallel), *args[8:], "--workers", "2"]) == 0
    capsys.readouterr()
    for name in ("seen_0000.json", "seen_0001.json"):
        assert (parallel / name).read_text() == (out / name).read_text()
    png = tmp_path / "map.png"
    assert main(["sim", "show", str(out / "seen_0000.json"), "--png", str(png)]) == 0
    text = capsys.readouterr().out
    assert "reaches the goal" in text and "Commander:" in text and png.read_bytes()[:4] == b"\x89PNG"


def test_show_corrupt_episode_is_one_line_naming_file_and_field(tmp_path, capsys):
    made = generate_episode(0, seed=3, families=["Water Plant"])
    data = episode_to_dict(made.episode)
    data["driver_actions_future"][0]["action_name"] = "Fly"
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(data))
    assert main(["sim", "show", str(path)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and str(path) in err and "driver_actions_future[0].action_name" in err


def test_bad_task_family_is_a_clear_error(tmp_path, capsys):
    assert main(["sim", "generate", "--n", "1", "--out", str(tmp_path), "--tasks", "cofee"]) == 2
    err = capsys.readouterr().err
    assert "--tasks" in err and "did you mean `Coffee`" in err


def test_the_episode_records_which_reference_actions_do_which_gold_step(episodes):
    for path in episodes:
        episode = load_episode(path)
        ends = episode.extras["step_ends"]
        assert len(ends["history"]) == len(episode.completed_subgoals)
        assert len(ends["future"]) == len(episode.future_subgoals)
        assert ends["future"][-1] == len(episode.driver_actions_future)
        starts = [0, *ends["future"][:-1]]
        for start, end in zip(starts, ends["future"], strict=True):
            assert any(a.action_name in INTERACTION_ACTIONS for a in episode.driver_actions_future[start:end]), (path, start, end)
