"""Incidental pick-ups and moves in generated episodes: every reference still replays to the goal, no move
undoes a gold step or changes the goal conditions, the episode records the moves, the default makes none (the
files of before), and an interleaved segment's annotation holds the incidental placements."""

from __future__ import annotations

import random
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from cli.main import main
from danli_plan.domain import DomainSpec
from danli_plan.episode import ActionRecord, Episode, episode_to_dict, save_episode
from danli_plan.sim.episode_generation import GenerationError, generate_episode
from danli_plan.sim.incidental import IncidentalKind, as_seen_from, same_goal
from danli_plan.sim.replay import replay, to_action
from danli_plan.sim.scene import Scene
from danli_plan.sim.simulator import Simulator
from danli_plan.subgoal import instance_class
from danli_plan.tasks.families import check_goal
from danli_plan.world import WorldState
from danli_plan.world_io import world_from_dict
from learned.segments import interleaved_segments

FAMILIES = ("Clean All X", "N Slices Of X In Y", "Coffee", "Put All X On Y", "Salad", "Boil X")


def _runs(episode: Episode, teach: DomainSpec) -> list[tuple[WorldState, tuple[ActionRecord, ...], str]]:
    """(world it starts from, actions, part) for the history and the future."""
    initial = episode.extras.get("initial_world")
    runs = [(world_from_dict(initial, teach.ontology), episode.driver_action_history, "history")] if initial else []
    return [*runs, (episode.world, episode.driver_actions_future, "future")]


def _check_moves(episode: Episode, teach: DomainSpec) -> int:
    """Replay each part and check every incidental move: it takes nothing a gold action picked up before, it
    changes no other object's place, and the goal conditions are the same after it; the number of moves."""
    moves = episode.extras["incidental"]
    handled: set[str] = set()
    checked = 0
    for world, actions, part in _runs(episode, teach):
        sim = Simulator(Scene(episode.floor_plan, world), None)
        spans = {m["actions"][0]: m for m in moves[part]}
        inside = {n for m in moves[part] for n in range(*m["actions"])}
        n = 0
        while n < len(actions):
            move = spans.get(n)
            if move is None:
                oid = actions[n].oid
                if actions[n].action_name == "Pickup" and n not in inside and oid is not None:
                    handled.add(oid)
                sim.step(to_action(actions[n]))
                n += 1
                continue
            before = sim.world()
            assert move["actions"][1] > n, ("a move of no actions", move)
            assert move["instance"] not in handled, (episode.instance_id, move)
            for record in actions[move["actions"][0]:move["actions"][1]]:
                sim.step(to_action(record))
            after = sim.world()
            others = {i.id: i.parents for i in before.instances if i.id != move["instance"]}
            assert others == {i.id: i.parents for i in after.instances if i.id != move["instance"]}, move
            if move["to"] is not None:
                assert after.by_id[move["instance"]].parents == (move["to"],), move
            assert same_goal(check_goal(episode.task, before, teach), check_goal(episode.task, as_seen_from(after, before), teach)), move
            checked += 1
            n = move["actions"][1]
    return checked


@pytest.fixture(scope="module")
def busy(teach: DomainSpec) -> list[Episode]:
    """Episodes with an incidental move before every gold step where one can be made (these three hold all kinds)."""
    return [generate_episode(k, seed=5, families=FAMILIES, domain=teach, incidental=1.0).episode for k in (0, 2, 9)]


@settings(max_examples=6, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(seed=st.integers(0, 10_000), probability=st.sampled_from([0.3, 0.8, 1.0]))
def test_with_incidental_moves_every_reference_still_replays_to_the_goal(teach: DomainSpec, seed: int, probability: float) -> None:
    episode = generate_episode(0, seed=seed, split="unseen", families=FAMILIES, domain=teach, incidental=probability).episode
    replayed = replay(episode)
    assert replayed.status.success, replayed.status.unsatisfied
    assert replayed.failed_actions == episode.extras["oracle_failed_actions"]
    assert episode.extras["incidental"]["probability"] == probability
    _check_moves(episode, teach)


def test_a_move_whose_way_fails_at_once_is_not_recorded(teach: DomainSpec) -> None:
    episode = generate_episode(0, seed=5961, split="unseen", families=FAMILIES, domain=teach, incidental=0.8).episode
    moves = [m for part in ("history", "future") for m in episode.extras["incidental"][part]]
    assert moves and all(m["actions"][1] > m["actions"][0] for m in moves)
    assert _check_moves(episode, teach) == len(moves)


def test_no_incidental_move_undoes_a_gold_step_or_changes_the_goal(busy: list[Episode], teach: DomainSpec) -> None:
    assert sum(_check_moves(e, teach) for e in busy) >= 4
    kinds = {m["kind"] for e in busy for part in ("history", "future") for m in e.extras["incidental"][part]}
    assert kinds == {k.value for k in IncidentalKind}


def test_the_moves_are_seeded_and_leave_the_episode_otherwise_as_it_was(busy: list[Episode], teach: DomainSpec) -> None:
    again = generate_episode(0, seed=5, families=FAMILIES, domain=teach, incidental=1.0).episode
    assert episode_to_dict(again) == episode_to_dict(busy[0])
    plain = generate_episode(0, seed=5, families=FAMILIES, domain=teach).episode  # the same attempt succeeds without
    assert (plain.task, plain.dialog_history, plain.future_subgoals) == (again.task, again.dialog_history, again.future_subgoals)
    assert len(plain.driver_actions_future) < len(again.driver_actions_future)
    assert "incidental" not in plain.extras


def test_by_default_no_move_is_drawn_and_the_files_are_those_of_before(tmp_path: Path, teach: DomainSpec,
                                                                     monkeypatch: pytest.MonkeyPatch) -> None:
    def no_incidentals(*args: object, **kwargs: object) -> None:
        raise AssertionError("the default drew incidental moves")

    default = tmp_path / "default.json"
    save_episode(generate_episode(0, seed=0, split="unseen", domain=teach).episode, default)
    monkeypatch.setattr("danli_plan.sim.episode_generation.Incidentals", no_incidentals)
    for index in range(3):
        episode = generate_episode(index, seed=0, split="unseen", domain=teach).episode
        assert "incidental" not in episode.extras
    explicit = tmp_path / "explicit.json"
    save_episode(generate_episode(0, seed=0, split="unseen", domain=teach, incidental=0.0).episode, explicit)
    assert explicit.read_bytes() == default.read_bytes()


def test_a_probability_outside_zero_to_one_is_a_clear_error(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(GenerationError, match=r"\[0, 1\].*1.5"):
        generate_episode(0, incidental=1.5)
    assert main(["sim", "generate", "--n", "1", "--out", str(tmp_path), "--incidental", "-0.2"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "incidental" in err and "-0.2" in err


def test_an_interleaved_segment_annotates_the_incidental_placements(busy: list[Episode], teach: DomainSpec) -> None:
    found = 0
    for episode in busy:
        for segment in interleaved_segments(episode, teach, random.Random(0), 20):
            future = segment["driver_actions_future"]
            annotated = {tuple(s) for s in segment["danli_subgoals"]["future"]}
            for move in segment["danli_segment"]["incidental"]:
                later = [a for a in future[move["actions"][1]:] if a["action_name"] == "Pickup"
                         and segment["danli_instance_ids"].get(a["oid"]) == move["instance"]]
                if move["to"] is None or later:
                    continue  # not put down, or taken again later in the segment: its last place is another step's
                assert (instance_class(move["instance"]), "parentReceptacles", instance_class(move["to"])) in annotated, move
                found += 1
    assert found >= 2
