"""Clicking on an instance: a point inside its mask with frames, the projection of its centre through the
observation's camera without them, None when it is not to be seen."""

from __future__ import annotations

import numpy as np

from danli_plan.camera import Camera
from danli_plan.environment import Observation, Pose
from danli_plan.view_point import point_on
from danli_plan.world import Instance

MUG = Instance("Mug_0", "Mug", centroid=(0.0, 1.5, 2.0), size=(0.1, 0.1, 0.1))


def test_with_frames_the_point_is_the_mask_pixel_nearest_its_centre() -> None:
    segmentation = np.full((4, 4), -1, dtype=np.int32)
    segmentation[1:3, 2:4] = 0  # four pixels equally near the centre of mass: the first, (1, 2), is taken
    observation = Observation(Pose(0.0, 0.0), None, (MUG,), ("Mug_0",), segmentation, np.ones((4, 4)))
    assert point_on(observation, "Mug_0") == (0.375, 0.625)
    assert point_on(observation, "Cup_0") is None


def test_without_frames_the_centre_is_projected_through_the_observations_camera() -> None:
    ahead = Observation(Pose(0.0, 0.0), None, (MUG,))
    assert point_on(ahead, "Mug_0") == (0.5, 0.5)
    # a camera 1 m lower sees the mug 1 m above its axis at 2 m: a quarter of the way down the view
    low = Observation(Pose(0.0, 0.0), None, (MUG,), camera=Camera(height=0.5))
    assert point_on(low, "Mug_0") == (0.25, 0.5)


def test_an_instance_behind_the_camera_has_no_point() -> None:
    behind = Observation(Pose(0.0, 0.0, heading=180), None, (MUG,))
    assert point_on(behind, "Mug_0") is None
