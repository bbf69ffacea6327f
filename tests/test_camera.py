"""The camera model: poses to camera frames, rays through pixels, projection and unprojection, checked against
points worked out by hand."""

from __future__ import annotations

import numpy as np
import pytest

from danli_plan.camera import Camera
from danli_plan.environment import Pose


def test_the_default_camera_is_ai2thors() -> None:
    camera = Camera()
    assert (camera.field_of_view, camera.height, camera.pitch_limits) == (90.0, 1.5, (-30, 60))
    assert camera.tan_half == 1.0 and camera.aspect == 1.0


def test_a_point_ahead_projects_to_the_centre_at_its_depth() -> None:
    # heading 0 looks along +z: a point 2 m ahead at camera height is in the middle of the view
    (y, x), depth = Camera().project(Pose(1.0, 1.0), np.array([1.0, 1.5, 3.0]))
    assert (float(y), float(x), float(depth)) == pytest.approx((0.5, 0.5, 2.0))


def test_a_point_on_the_view_edge_projects_to_the_border() -> None:
    # facing +x (heading 90), 2 m ahead and 2 m to the right (-z) lies on the right edge of a 90 degree view;
    # 1 m above the camera at 2 m is a quarter of the way down
    (y, x), _ = Camera().project(Pose(0.0, 0.0, heading=90), np.array([2.0, 2.5, -2.0]))
    assert (float(y), float(x)) == pytest.approx((0.25, 1.0))


def test_a_narrower_view_and_a_wide_image_scale_the_view_coordinates() -> None:
    # 60 degrees: the half height at depth 1 is tan(30) = 0.5774; a 2:1 image doubles the half width
    camera = Camera(field_of_view=60.0, image_size=(50, 100))
    (y, x), _ = camera.project(Pose(0.0, 0.0), np.array([0.5, 1.5 + 0.25, 1.0]))
    assert float(x) == pytest.approx((0.5 / (2 * 0.57735027) + 1) / 2)
    assert float(y) == pytest.approx((1 - 0.25 / 0.57735027) / 2)


def test_looking_down_tilts_the_rays() -> None:
    # pitch 45 looks down: the centre ray goes forward and down equally; its forward component is 1
    direction = Camera().point_ray(Pose(0.0, 0.0, pitch=45), (0.5, 0.5))
    assert direction == pytest.approx([0.0, -np.sqrt(0.5), np.sqrt(0.5)])


def test_unprojecting_a_flat_depth_frame_gives_a_plane_ahead() -> None:
    # a 2 x 2 frame at planar depth 1 m: pixel centres are a quarter of the image off the axis, so +-0.5 m
    camera = Camera(image_size=(2, 2))
    points = camera.unproject(Pose(0.0, 0.0), np.ones((2, 2)))
    assert points[0, 0] == pytest.approx([-0.5, 2.0, 1.0])
    assert points[1, 1] == pytest.approx([0.5, 1.0, 1.0])


def test_projecting_unprojected_pixels_gives_back_their_centres() -> None:
    camera = Camera(field_of_view=70.0, image_size=(4, 6))
    pose = Pose(0.5, -1.0, heading=270, pitch=30)
    points = camera.unproject(pose, np.full((4, 6), 2.5))
    view, depth = camera.project(pose, points)
    rows, columns = np.meshgrid((np.arange(4) + 0.5) / 4, (np.arange(6) + 0.5) / 6, indexing="ij")
    assert view[..., 0] == pytest.approx(rows) and view[..., 1] == pytest.approx(columns)
    assert depth == pytest.approx(np.full((4, 6), 2.5))


def test_a_box_in_front_has_a_rectangle_and_one_behind_none() -> None:
    camera = Camera()
    lo = np.array([[-0.5, 1.0, 1.5], [-0.5, 1.0, -2.5]])
    hi = np.array([[0.5, 2.0, 2.5], [0.5, 2.0, -1.5]])
    in_view, rects, nearest = camera.box_view_rects(Pose(0.0, 0.0), lo, hi)
    assert in_view.tolist() == [True, False]
    # the near face at z = 1.5 spans +-0.5 m: (1 -+ 0.5 / 1.5) / 2
    assert rects[0] == pytest.approx([1 / 3, 1 / 3, 2 / 3, 2 / 3])
    assert nearest[0] == pytest.approx(1.5)
