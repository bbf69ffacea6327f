"""Keyframes: which frames the grounded perception grounds (a walk's frames wait until the camera has moved
far enough; turns, looks and interactions are always grounded; a waiting frame is grounded when asked about)."""

from __future__ import annotations

import math

import pytest

from danli_plan.agent.memory import WorldMemory
from danli_plan.agent.perception import FrameSettings, FrameSettingsError, make_perception
from danli_plan.environment import Action, Pose
from grounding.keyframes import Keyframes, KeyframeSettings
from tests.helpers.sim_worlds import kitchen_sim

START = Pose(1.0, 1.0, 0, 30)


def _grounded_at(distance: float) -> Keyframes:
    keyframes = Keyframes(KeyframeSettings(distance))
    assert keyframes.due(START), "the first frame is always grounded"
    keyframes.grounded(START)
    return keyframes


def test_a_walk_is_grounded_every_distance() -> None:
    keyframes = _grounded_at(0.5)
    keyframes.acted(Action("Forward"))
    assert not keyframes.due(Pose(1.0, 1.25, 0, 30))
    assert keyframes.due(Pose(1.0, 1.5, 0, 30))
    assert not keyframes.due(Pose(1.25, 1.25, 0, 30)), "0.35 m from the last grounded frame"


def test_a_sideways_step_counts_its_distance() -> None:
    keyframes = _grounded_at(0.5)
    keyframes.acted(Action("Pan Left"))
    assert not keyframes.due(Pose(0.75, 1.0, 0, 30))
    assert keyframes.due(Pose(0.5, 1.0, 0, 30))


@pytest.mark.parametrize("pose", [Pose(1.0, 1.0, 90, 30), Pose(1.0, 1.0, 0, 0)])
def test_a_turn_or_a_look_is_always_grounded(pose: Pose) -> None:
    assert _grounded_at(0.5).due(pose)


@pytest.mark.parametrize("action", ["Pickup", "Open", "ToggleOn", "Turn Left", "Look Down"])
def test_after_anything_but_a_move_the_frame_is_grounded(action: str) -> None:
    keyframes = _grounded_at(100.0)
    keyframes.acted(Action(action))
    assert keyframes.due(START), "an interaction may change the world where the camera did not move"


def test_distance_zero_grounds_every_frame() -> None:
    keyframes = _grounded_at(0.0)
    keyframes.acted(Action("Forward"))
    assert keyframes.due(START) and keyframes.due(Pose(1.0, 1.25, 0, 30))


@pytest.mark.parametrize("distance", [-0.25, math.nan])
def test_a_distance_out_of_range_is_named(distance: float) -> None:
    with pytest.raises(FrameSettingsError, match="keyframe distance: expected metres >= 0"):
        KeyframeSettings(distance)


def test_an_infinite_distance_grounds_a_walk_only_where_the_view_turns() -> None:
    keyframes = _grounded_at(math.inf)
    keyframes.acted(Action("Forward"))
    assert not keyframes.due(Pose(1.0, 9.0, 0, 30)) and keyframes.due(Pose(1.0, 9.0, 90, 30))


def test_a_skipped_frame_is_grounded_when_the_agent_asks_about_it(teach) -> None:
    sim = kitchen_sim(1.625, heading=180, pitch=30, frame_size=(64, 64))
    perception = make_perception("grounded", 0, FrameSettings(noise="none", keyframe_distance=0.5), teach)
    memory = WorldMemory()
    perception.update(memory, sim.observation(), 0)
    assert len(perception.times.grounding) == 1
    back = Action("Backward")
    result = sim.step(back)
    assert result.success
    perception.acted(back, result, None)
    perception.update(memory, result.observation, 1)
    assert len(perception.times.grounding) == 1, "a 0.25 m step shows about what the last grounded frame showed"
    assert memory.pose == result.observation.pose, "the pose is the agent's, grounded or not"
    perception.sees("Mug_0")
    assert len(perception.times.grounding) == 2, "asked what the latest frame shows, the perception grounds it"
    perception.refresh()
    assert len(perception.times.grounding) == 2, "a frame is grounded once"
    figures = perception.figures(sim.world(), None)
    assert (figures.frames, figures.frames_seen) == (2, 2)


def test_a_skipped_frame_nobody_asked_about_counts_as_seen_not_grounded(teach) -> None:
    sim = kitchen_sim(1.625, heading=180, pitch=30, frame_size=(64, 64))
    perception = make_perception("grounded", 0, FrameSettings(noise="none", keyframe_distance=1.0), teach)
    memory = WorldMemory()
    perception.update(memory, sim.observation(), 0)
    result = sim.step(Action("Backward"))
    assert result.success
    perception.acted(Action("Backward"), result, None)
    perception.update(memory, result.observation, 1)
    figures = perception.figures(sim.world(), None)
    assert (figures.frames, figures.frames_seen) == (1, 2)
