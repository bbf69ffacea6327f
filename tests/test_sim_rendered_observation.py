"""Frames and visible instances found when first read: those of the step's view, whatever the world did since;
what is never read is never rendered or found; `replace` keeps them."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from danli_plan.environment import Action, Pose
from danli_plan.sim.rendered_observation import RenderedObservation
from danli_plan.world import Instance
from tests.helpers.sim_worlds import kitchen_sim


def test_a_frame_read_after_the_world_changed_shows_the_view_of_its_step() -> None:
    sim = kitchen_sim(1.625, pitch=60, frame_size=(60, 60))
    before = sim.observation()  # not read yet
    assert sim.step(Action("Open", instance="Drawer_0")).success
    assert sim.step(Action("Turn Left")).success
    eager = kitchen_sim(1.625, pitch=60, frame_size=(60, 60)).observation()
    assert np.array_equal(np.asarray(before.segmentation), np.asarray(eager.segmentation))
    assert np.array_equal(np.asarray(before.depth), np.asarray(eager.depth))
    spoon = before.segment_ids.index("Spoon_0")
    assert not (np.asarray(before.segmentation) == spoon).any()
    assert sim.step(Action("Turn Right")).success
    assert (np.asarray(sim.observation().segmentation) == spoon).any()  # the drawer is open now


def test_frames_are_rendered_once_and_only_when_read() -> None:
    calls = []

    def frames() -> tuple[np.ndarray, np.ndarray]:
        calls.append(1)
        return np.zeros((2, 2), dtype=np.int32), np.ones((2, 2), dtype=np.float32)

    observation = RenderedObservation(Pose(0.0, 0.0), None, frames=frames)
    assert calls == []
    assert observation.depth is not None and observation.depth.sum() == 4
    assert observation.segmentation is not None and observation.segmentation.shape == (2, 2)
    assert calls == [1]
    copy = replace(observation, depth=np.full((2, 2), 2.0, dtype=np.float32))
    assert copy.depth is not None and copy.depth.sum() == 8 and copy.segmentation is not None
    assert calls == [1]


def test_visible_instances_read_after_the_world_changed_are_those_of_its_step() -> None:
    sim = kitchen_sim(1.625, pitch=60, frame_size=(60, 60))
    before = sim.observation()  # its visible instances not read yet
    assert sim.step(Action("Open", instance="Drawer_0")).success  # the drawer's contents come into view
    assert sim.step(Action("Turn Left")).success
    eager = kitchen_sim(1.625, pitch=60, frame_size=(60, 60)).observation()
    assert [i.id for i in before.visible] == [i.id for i in eager.visible]
    assert "Spoon_0" not in {i.id for i in before.visible}
    assert sim.step(Action("Turn Right")).success
    assert "Spoon_0" in {i.id for i in sim.observation().visible}


def test_visible_instances_are_found_once_and_only_when_read() -> None:
    calls = []

    def sights() -> tuple[Instance, ...]:
        calls.append(1)
        return (Instance("Mug_0", "Mug"),)

    observation = RenderedObservation(Pose(0.0, 0.0), None, sights=sights)
    assert calls == [] and not observation.settled
    assert [i.id for i in observation.visible] == ["Mug_0"]
    assert [i.id for i in observation.visible] == ["Mug_0"] and observation.settled
    assert calls == [1]
    assert [i.id for i in replace(observation, visible=()).visible] == []
