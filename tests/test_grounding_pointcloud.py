"""Depth and camera pose to world points, against points computed by hand."""

from __future__ import annotations

import numpy as np

from danli_plan.environment import Observation, Pose
from grounding.camera import frame_camera
from grounding.pointcloud import point_cloud

CAMERA_Y = 1.5


def cloud(pose: Pose, depth: np.ndarray):
    observation = Observation(pose, None)
    return point_cloud(frame_camera(observation, depth.shape), depth)


def test_a_2x2_frame_looking_north_at_one_metre() -> None:
    # focal length = h / 2 = 1 pixel unit; pixel centres at +-0.5 from the optical axis
    points = cloud(Pose(2.0, 3.0, heading=0, pitch=0), np.ones((2, 2), dtype=np.float32)).points
    assert np.allclose(points[0, 0], (2.0 - 0.5, CAMERA_Y + 0.5, 4.0))
    assert np.allclose(points[0, 1], (2.0 + 0.5, CAMERA_Y + 0.5, 4.0))
    assert np.allclose(points[1, 0], (2.0 - 0.5, CAMERA_Y - 0.5, 4.0))
    assert np.allclose(points[1, 1], (2.0 + 0.5, CAMERA_Y - 0.5, 4.0))


def test_depth_is_planar_and_heading_90_looks_along_x() -> None:
    depth = np.array([[2.0, 0.0]], dtype=np.float32).repeat(2, axis=0)
    result = cloud(Pose(0.0, 0.0, heading=90, pitch=0), depth)
    # right of heading 90 is -z; the top-left pixel is up and to the left (+z)
    assert np.allclose(result.points[0, 0], (2.0, CAMERA_Y + 1.0, 1.0))
    assert result.valid.tolist() == [[True, False], [True, False]]
    assert len(result.of(np.ones((2, 2), dtype=bool))) == 2


def test_looking_down_45_degrees_the_centre_ray_meets_the_floor() -> None:
    # a 1x1 frame's only ray is the optical axis; pitched 45 degrees down it meets the floor 1.5 m ahead
    planar = np.array([[CAMERA_Y * np.sqrt(2)]], dtype=np.float32)
    point = cloud(Pose(1.0, 1.0, heading=180, pitch=45), planar).points[0, 0]
    assert np.allclose(point, (1.0, 0.0, 1.0 - CAMERA_Y), atol=1e-5)


def test_projection_returns_the_pixel_a_point_was_seen_at() -> None:
    depth = np.full((6, 8), 3.0, dtype=np.float32)
    result = cloud(Pose(1.0, 2.0, heading=270, pitch=30), depth)
    rows, columns, z = result.camera.project(result.points[4, 5])
    assert np.allclose((rows, columns, z), (4.5, 5.5, 3.0))


def test_the_readings_among_a_masks_pixels_are_its_pixels() -> None:
    depth = np.array([[1.0, 0.0, 2.0], [0.0, 3.0, 1.5]], dtype=np.float32)
    points = cloud(Pose(0.0, 0.0, 0.0), depth)
    mask = np.array([[True, True, False], [True, True, True]])
    np.testing.assert_array_equal(points.readings([np.flatnonzero(mask)])[0], points.pixels(mask))
    np.testing.assert_array_equal(points.readings([np.flatnonzero(mask)])[0], [0, 4, 5])


def test_the_cameras_ray_columns_are_its_rays_per_axis() -> None:
    camera = frame_camera(Observation(Pose(1.0, 2.0, heading=90, pitch=30), None), (4, 6))
    assert camera.ray_columns.shape == (3, 24) and all(camera.ray_columns[k].flags.c_contiguous for k in range(3))
    np.testing.assert_array_equal(camera.ray_columns, camera.rays.reshape(-1, 3).T)
