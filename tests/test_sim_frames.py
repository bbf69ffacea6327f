"""Frames: an instance shows under the pixel its surface projects to, depth is the planar distance, closed
containers hide their contents, the view point of an interaction selects what the segmentation shows."""

from __future__ import annotations

import numpy as np

from danli_plan.camera import Camera, basis
from danli_plan.environment import Action, Pose
from tests.helpers.sim_worlds import kitchen_sim


def pixel_of(pose: Pose, point: tuple[float, float, float], size: tuple[int, int]) -> tuple[int, int]:
    (y, x), _ = Camera(image_size=size).project(pose, np.array(point))
    return int(y * size[0]), int(x * size[1])


def test_a_known_face_shows_under_its_projected_pixel_at_its_depth() -> None:
    size = (90, 120)
    sim = kitchen_sim(1.625, pitch=60, frame_size=size)
    obs = sim.observation()
    face = (1.5, 0.7, 0.59)  # the centre of the drawer's front face, which faces the agent
    row, column = pixel_of(obs.pose, face, size)
    assert obs.segment_ids[obs.segmentation[row, column]] == "Drawer_0"
    direction = obs.camera.pixel_rays(*size, obs.pose)[0][row, column]
    origin = obs.camera.origin(obs.pose)
    t = (0.59 - origin[2]) / direction[2]  # where this pixel's ray meets the face's plane
    forward = basis(obs.pose.heading, obs.pose.pitch)[:, 2]
    assert abs(obs.depth[row, column] - float(np.dot(direction * t, forward))) < 1e-4


def test_the_top_of_an_object_on_the_counter_shows_at_its_projection() -> None:
    size = (150, 150)
    sim = kitchen_sim(1.625, pitch=30, frame_size=size)
    obs = sim.observation()
    top = (1.5, 1.0, 0.3)
    row, column = pixel_of(obs.pose, top, size)
    assert obs.segment_ids[obs.segmentation[row, column]] == "Mug_0"
    depth = float(np.dot(np.array(top) - obs.camera.origin(obs.pose), basis(180, 30)[:, 2]))
    assert abs(obs.depth[row, column] - depth) < 0.02


def test_walls_and_floor_are_unlabelled_and_depth_is_finite() -> None:
    sim = kitchen_sim(1.625, heading=0, pitch=0, frame_size=(64, 64))
    obs = sim.observation()
    assert obs.segmentation.shape == obs.depth.shape == (64, 64)
    assert (obs.segmentation == -1).any() and np.isfinite(obs.depth).all() and (obs.depth > 0).all()


def test_closed_containers_hide_their_contents_in_frames() -> None:
    sim = kitchen_sim(1.625, pitch=60, frame_size=(120, 120))
    spoon = sim.observation().segment_ids.index("Spoon_0")
    assert not (sim.observation().segmentation == spoon).any()
    assert sim.step(Action("Open", instance="Drawer_0")).success
    assert (sim.observation().segmentation == spoon).any()


def test_a_view_point_selects_the_instance_the_segmentation_shows() -> None:
    size = (40, 40)
    sim = kitchen_sim(1.625, pitch=30, frame_size=size)
    obs = sim.observation()
    for row in range(0, size[0], 3):
        for column in range(0, size[1], 3):
            label = obs.segmentation[row, column]
            expected = None if label < 0 else obs.segment_ids[label]
            assert sim.instance_at(((row + 0.5) / size[0], (column + 0.5) / size[1])) == expected


def test_frames_are_deterministic_and_the_fast_path_sees_the_same_instances() -> None:
    actions = [Action(a) for a in ("Turn Left", "Look Down", "Pan Right", "Turn Right")]
    runs = []
    for frames in ((50, 50), (50, 50), None):
        sim = kitchen_sim(frame_size=frames)
        observations = [sim.step(a).observation for a in actions]
        runs.append(observations)
    for a, b in zip(runs[0], runs[1], strict=False):
        assert (a.segmentation == b.segmentation).all() and (a.depth == b.depth).all()
    for a, c in zip(runs[0], runs[2], strict=False):
        assert a.visible == c.visible and c.segmentation is None and c.depth is None


def test_point_for_gives_a_point_that_selects_the_instance() -> None:
    for frames in (None, (60, 80)):
        sim = kitchen_sim(frame_size=frames)
        for instance in sim.observation().visible:
            point = sim.point_for(instance.id)
            if point is not None:
                assert sim.instance_at(point) == instance.id
        assert sim.point_for("Spoon_0") is None  # in the closed drawer
        mug = sim.point_for("Mug_0")
        assert mug is not None and sim.step(Action("Pickup", point=mug)).success


def test_unprojecting_depth_gives_back_the_surface_points() -> None:
    size = (90, 120)
    sim = kitchen_sim(1.625, pitch=60, frame_size=size)
    obs = sim.observation()
    row, column = pixel_of(obs.pose, (1.5, 0.7, 0.59), size)
    point = obs.camera.unproject(obs.pose, obs.depth)[row, column]
    assert abs(point[2] - 0.59) < 1e-3 and abs(point[0] - 1.5) < 0.03 and abs(point[1] - 0.7) < 0.03
    floor = obs.camera.unproject(obs.pose, obs.depth)[obs.segmentation == -1]
    assert (floor[:, 1] > -1e-3).all()


def test_an_open_pot_on_a_burner_is_selected_wherever_the_frame_shows_it() -> None:
    """A pot holding something is seen into: its inner bottom lies where the burner's top is, and a view
    point there selects the pot, as the segmentation shows (not the burner under it)."""
    sim = kitchen_sim(1.625, pitch=30, frame_size=(128, 128))
    assert sim.step(Action("Pickup", instance="Egg_0")).success
    assert sim.step(Action("Place", instance="Pot_0")).success
    for x in (2.125, 2.375, 2.625):
        assert sim.teleport(Pose(x, sim.pose.z, 180, 60))
        obs = sim.observation()
        rows, columns = np.nonzero(obs.segmentation == obs.segment_ids.index("Pot_0"))
        assert len(rows) and all(sim.instance_at(((r + 0.5) / 128, (c + 0.5) / 128)) == "Pot_0" for r, c in zip(rows, columns, strict=True))
