"""The generated commander that talks like TEACh's: every place it names is where the object is when it says
it, a wrong place is repaired with the true one, a driver's question gets an answer, the same seed gives the
same dialog, the episode's own dialog is unchanged, and interleaved segments with the new talk still replay."""

from __future__ import annotations

import hashlib
import itertools
import json
import random
from pathlib import Path

import pytest

from danli_plan.domain import DomainSpec
from danli_plan.episode import Episode
from danli_plan.errors import OntologyError
from danli_plan.sim.commander_talk import TALK_FILE, Line, TurnKind, load_talk
from danli_plan.sim.dialog import interleaved_dialog, interleaved_talk
from danli_plan.sim.episode_generation import generate_episode
from danli_plan.sim.replay import replay
from danli_plan.tasks.families import FAMILIES
from learned.segments import interleaved_segments
from tests.helpers.segments import future_replays
from tests.helpers.step_worlds import episode_steps, initial_world, step_worlds

GAMES = ((2, ("Sandwich",)), (3, FAMILIES), (7, ("Clean All X",)), (11, ("Put All X On Y",)), (5, ("Breakfast",)))
SEEDS = range(6)
DEFAULT_DIALOG = "5c5e72e40fbfd7c3bacfd1dd62c14680028068e425212e49d968eb6679f3f2c5"
"""sha256 of the episode dialogs (and TfD dialogs) of games 2 (Sandwich), 3 and 7 (Clean All X) of seed 0, as
main's generator wrote them before the commander talk existed."""


@pytest.fixture(scope="module")
def games() -> list[Episode]:
    return [generate_episode(index, seed=0, split="seen", families=list(families)).episode for index, families in GAMES]


def _talks(episode: Episode, teach: DomainSpec) -> list[tuple[tuple[Line, int], ...]]:
    world, steps = initial_world(episode, teach), episode_steps(episode)
    return [interleaved_talk(episode.task, steps, world, teach, random.Random(seed)) for seed in SEEDS]


def test_every_place_said_is_where_the_object_is_at_that_step(games: list[Episode], teach: DomainSpec) -> None:
    said = 0
    for episode in games:
        worlds = step_worlds(episode, teach)
        for talk in _talks(episode, teach):
            for line, done in talk:
                if line.place is None or line.kind is TurnKind.MISTAKE:
                    continue
                assert line.about is not None and line.role == "Commander"
                where = worlds[done].by_id[line.about].parents
                assert where and where[0] == line.place, (episode.instance_id, done, line)
                said += 1
    assert said > 50


def test_a_wrong_place_is_followed_by_its_repair(games: list[Episode], teach: DomainSpec) -> None:
    mistakes = 0
    for episode in games:
        worlds = step_worlds(episode, teach)
        for talk in _talks(episode, teach):
            for (line, done), (after, _) in itertools.pairwise(talk):
                if line.kind is not TurnKind.MISTAKE:
                    continue
                assert line.about is not None
                assert worlds[done].by_id[line.about].parents[0] != line.place
                assert (after.kind, after.about) == (TurnKind.REPAIR, line.about)
                assert after.place == worlds[done].by_id[line.about].parents[0]
                mistakes += 1
    assert mistakes > 0


def test_every_driver_question_is_answered_by_the_commander_next(games: list[Episode], teach: DomainSpec) -> None:
    questions = 0
    for episode in games:
        for talk in _talks(episode, teach):
            for (line, done), (after, after_done) in itertools.pairwise(talk):
                if line.role == "Driver" and line.kind is TurnKind.QUESTION:
                    assert after.role == "Commander" and after_done == done, (line, after)
                    questions += 1
            assert talk[-1][0].kind is not TurnKind.QUESTION
    assert questions > 20


def test_the_talk_has_the_kinds_real_commanders_use(games: list[Episode], teach: DomainSpec) -> None:
    kinds = {line.kind for episode in games for talk in _talks(episode, teach) for line, _ in talk}
    assert kinds >= {TurnKind.GREETING, TurnKind.TASK, TurnKind.STEP, TurnKind.LOCATION, TurnKind.MISTAKE,
                     TurnKind.REPAIR, TurnKind.HEDGE, TurnKind.DIRECTION, TurnKind.ANSWER, TurnKind.QUESTION,
                     TurnKind.REPORT}


def test_a_seed_gives_the_same_talk_and_another_seed_another(games: list[Episode], teach: DomainSpec) -> None:
    episode = games[0]
    world, steps = initial_world(episode, teach), episode_steps(episode)
    first = interleaved_talk(episode.task, steps, world, teach, random.Random(4))
    assert interleaved_talk(episode.task, steps, world, teach, random.Random(4)) == first
    assert interleaved_talk(episode.task, steps, world, teach, random.Random(5)) != first
    assert interleaved_dialog(episode.task, steps, world, teach, random.Random(4)) == tuple(
        (line.role, line.text, done) for line, done in first)


def test_the_episodes_own_dialog_is_unchanged(games: list[Episode]) -> None:
    digest = hashlib.sha256()
    for episode in (games[0], games[1], games[2]):
        digest.update(json.dumps([list(t) for t in episode.dialog_history]).encode())
        digest.update(json.dumps(episode.extras.get("tfd_dialog")).encode())
    assert digest.hexdigest() == DEFAULT_DIALOG


def test_references_reach_the_goal_and_segments_with_the_talk_replay(games: list[Episode], teach: DomainSpec) -> None:
    cut = 0
    for episode in games:
        assert replay(episode).status.success
        for segment in interleaved_segments(episode, teach, random.Random(1), 3):
            assert future_replays(episode, segment), segment["instance_id"]
            assert segment["danli_subgoals"]["future"]
            cut += 1
    assert cut >= len(games)


def test_a_phrasings_file_without_a_key_names_the_file_and_the_key(tmp_path: Path, teach: DomainSpec) -> None:
    data = json.loads((teach.folder / TALK_FILE).read_text())
    del data["repair_place"]
    (tmp_path / TALK_FILE).write_text(json.dumps(data))
    with pytest.raises(OntologyError, match=rf"{TALK_FILE}: missing repair_place"):
        load_talk(tmp_path)
