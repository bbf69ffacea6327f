"""The ray caster: every pixel shows the nearest box its ray hits (a hollow one at its far side), as a
straightforward per-pixel slab test over every box finds it, at the simulator's headings and at others."""

from __future__ import annotations

import numpy as np
import pytest

from danli_plan.camera import Camera
from danli_plan.environment import Pose
from danli_plan.sim.render import render

ROOM_LO, ROOM_HI = np.array([0.0, 0.0, 0.0]), np.array([6.0, 3.0, 6.0])


def scene(seed: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Random boxes in the room, large and small, some hollow, none within a metre of the camera's place
    (3, 2.5) on the floor plan."""
    rng = np.random.default_rng(seed)
    size = np.where(rng.random((200, 1)) < 0.3, rng.uniform(0.3, 0.8, (200, 3)), rng.uniform(0.02, 0.2, (200, 3)))
    lo = rng.uniform(0.1, 5.0, (200, 3)) * [1.0, 0.5, 1.0]
    hi = lo + size
    apart = (np.maximum(lo[:, 0] - 3.0, 0) + np.maximum(3.0 - hi[:, 0], 0)
             + np.maximum(lo[:, 2] - 2.5, 0) + np.maximum(2.5 - hi[:, 2], 0)) > 1.0
    lo, hi = lo[apart][:40], hi[apart][:40]
    return lo, hi, np.arange(len(lo), dtype=np.int32), rng.random(len(lo)) < 0.2


def reference(camera: Camera, pose: Pose, size: tuple[int, int], lo: np.ndarray, hi: np.ndarray, labels: np.ndarray,
              hollow: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Segmentation and depth by testing every pixel's ray against every box (in float64)."""
    directions, _ = camera.pixel_rays(*size, pose)
    rays = directions.reshape(-1, 1, 3)
    safe = np.where(np.abs(rays) < 1e-12, 1e-12, rays)
    origin = camera.origin(pose)
    a, b = (lo - origin) / safe, (hi - origin) / safe
    near, far = np.minimum(a, b).max(axis=2), np.maximum(a, b).min(axis=2)
    t = np.where(hollow, far, near)
    t = np.where((far >= near) & (t > 0), t, np.inf)
    room = np.maximum((ROOM_LO - origin) / safe[:, 0], (ROOM_HI - origin) / safe[:, 0]).min(axis=1)
    nearest = t.argmin(axis=1)
    best = t[np.arange(len(t)), nearest]
    shows = best < room
    segmentation = np.where(shows, labels[nearest], -1).reshape(size)
    return segmentation, np.where(shows, best, room).reshape(size)


@pytest.mark.parametrize("heading", [0, 90, 180, 270, 45])
@pytest.mark.parametrize("pitch", [-30, 0, 30, 60])
def test_each_pixel_shows_the_nearest_box_its_ray_hits(heading: int, pitch: int) -> None:
    size = (48, 64)
    camera = Camera(image_size=size)
    pose = Pose(3.0, 2.5, heading, pitch)
    for seed in range(3):
        lo, hi, labels, hollow = scene(seed)
        segmentation, depth = render(camera, pose, size, lo, hi, labels, hollow, ROOM_LO, ROOM_HI)
        expected_segmentation, expected_depth = reference(camera, pose, size, lo, hi, labels, hollow)
        assert segmentation.dtype == np.int32 and depth.dtype == np.float32
        assert (segmentation == expected_segmentation).mean() > 0.999  # but for rays through a face's very edge
        shown = segmentation == expected_segmentation
        assert np.allclose(depth[shown], expected_depth[shown], rtol=1e-5)
        assert len(np.unique(segmentation)) >= 3  # boxes show


def test_boxes_out_of_view_change_nothing() -> None:
    size = (40, 40)
    camera = Camera(image_size=size)
    pose = Pose(3.0, 1.0, 0, 0)  # looking along +z: boxes at z < 1 are behind the camera
    lo, hi, labels, hollow = scene(4)
    behind = np.array([[2.0, 0.5, 0.2], [0.2, 0.2, 0.1]]), np.array([[4.0, 2.5, 0.8], [0.6, 0.6, 0.5]])
    frames = render(camera, pose, size, lo, hi, labels, hollow, ROOM_LO, ROOM_HI)
    more = render(camera, pose, size, np.vstack([behind[0], lo]), np.vstack([behind[1], hi]), np.concatenate([[98, 99], labels]).astype(np.int32),
                  np.concatenate([[False, True], hollow]), ROOM_LO, ROOM_HI)
    assert np.array_equal(frames[0], more[0]) and np.array_equal(frames[1], more[1])
