"""The egocentric pinhole camera: pose to camera frame, pixel rays, projection of points and boxes.

Conventions (AI2-THOR's): y is up, heading 0 looks along +z and 90 along +x, positive pitch looks down. The
vertical field of view is 90 degrees and pixels are square, so the focal length is half the image height.
Ray directions have a forward component of 1, so the distance along a ray is the planar depth that AI2-THOR's
depth frames hold.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

from danli_plan.environment import Pose

CAMERA_HEIGHT = 1.5
FIELD_OF_VIEW = 90
NEAR = 0.05
PITCH_LIMITS = (-30, 60)  # AI2-THOR clamps the horizon to [-30, 60] degrees


@lru_cache(maxsize=256)
def basis(heading: int, pitch: int) -> np.ndarray:
    """3x3 matrix whose columns are the camera's right, up and forward vectors in world coordinates
    (read-only; cached)."""
    h, p = math.radians(heading), math.radians(pitch)
    forward = np.array([math.sin(h) * math.cos(p), -math.sin(p), math.cos(h) * math.cos(p)])
    right = np.array([math.cos(h), 0.0, -math.sin(h)])
    up = np.cross(forward, right)
    matrix = np.stack([right, up, forward], axis=1)
    matrix.setflags(write=False)
    return matrix


def camera_origin(pose: Pose) -> np.ndarray:
    return np.array([pose.x, CAMERA_HEIGHT, pose.z])


@lru_cache(maxsize=64)
def pixel_rays(height: int, width: int, heading: int, pitch: int) -> tuple[np.ndarray, tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """World directions (h, w, 3) of the rays through the pixel centres, and the inverses of their x, y and z
    components as three contiguous (h, w) arrays (zeros made tiny so the slab test never divides by zero).
    Cached: poses repeat."""
    f = height / 2
    u = (np.arange(width) + 0.5 - width / 2) / f
    v = (np.arange(height) + 0.5 - height / 2) / f
    uu, vv = np.meshgrid(u, v)
    camera = np.stack([uu, -vv, np.ones_like(uu)], axis=-1)
    directions = camera @ basis(heading, pitch).T
    safe = np.where(np.abs(directions) < 1e-12, 1e-12, directions)
    directions.setflags(write=False)
    inverse = tuple(np.ascontiguousarray(1.0 / safe[..., k], dtype=np.float32) for k in range(3))
    for part in inverse:
        part.setflags(write=False)
    return directions, inverse  # type: ignore[return-value]


def unproject(pose: Pose, depth: np.ndarray) -> np.ndarray:
    """World points (h, w, 3) seen at each pixel of a planar depth frame taken from `pose`."""
    directions, _ = pixel_rays(depth.shape[0], depth.shape[1], pose.heading, pose.pitch)
    return directions * depth[..., None] + camera_origin(pose)


def point_ray(pose: Pose, point: tuple[float, float], aspect: float = 1.0) -> np.ndarray:
    """The world direction (forward component 1) through a view point (y, x) in [0, 1]; `aspect` is w / h."""
    y, x = point
    u, v = (2 * x - 1) * aspect, 2 * y - 1
    return basis(pose.heading, pose.pitch) @ np.array([u, -v, 1.0])


def to_camera(pose: Pose, points: np.ndarray) -> np.ndarray:
    """World points (..., 3) in the camera frame (x right, y up, z forward)."""
    return (points - camera_origin(pose)) @ basis(pose.heading, pose.pitch)


def project(pose: Pose, points: np.ndarray, aspect: float = 1.0) -> tuple[np.ndarray, np.ndarray]:
    """View points (..., 2) as (y, x) in [0, 1] (inside the view when both are), and the depth (..., )."""
    c = to_camera(pose, points)
    z = c[..., 2]
    safe = np.where(z > NEAR, z, NEAR)
    x = (c[..., 0] / safe / aspect + 1) / 2
    y = (1 - c[..., 1] / safe) / 2
    return np.stack([y, x], axis=-1), z


_CORNERS = np.array([(a, b, c) for a in (0.0, 1.0) for b in (0.0, 1.0) for c in (0.0, 1.0)])
# The box's 12 edges as pairs of corner indices (corners differ in one coordinate).
_EDGES = np.array([(i, j) for i in range(8) for j in range(i + 1, 8) if (i ^ j).bit_count() == 1])


def box_view_rects(pose: Pose, lo: np.ndarray, hi: np.ndarray, aspect: float = 1.0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """For boxes (n, 3): whether each may appear in view; its rectangle (n, 4) = (y0, x0, y1, x1) in view
    coordinates, the bounds of its image (of its corners in front of the camera and of the points where its
    edges cross the near plane); and the least planar depth of any of its points (n,)."""
    points = lo[:, None, :] + (hi - lo)[:, None, :] * _CORNERS[None, :, :]
    c = to_camera(pose, points)
    a, b = c[:, _EDGES[:, 0]], c[:, _EDGES[:, 1]]  # (n, 12, 3)
    za, zb = a[..., 2], b[..., 2]
    crossing = (za > NEAR) != (zb > NEAR)
    t = np.where(crossing, (NEAR - za) / np.where(crossing, zb - za, 1.0), 0.0)
    cut = a + (b - a) * t[..., None]
    candidates = np.concatenate([c, cut], axis=1)  # (n, 20, 3)
    valid = np.concatenate([c[..., 2] > NEAR, crossing], axis=1)
    z = np.maximum(candidates[..., 2], NEAR)
    x = (candidates[..., 0] / z / aspect + 1) / 2
    y = (1 - candidates[..., 1] / z) / 2
    inf = np.inf
    y0, y1 = np.where(valid, y, inf).min(axis=1), np.where(valid, y, -inf).max(axis=1)
    x0, x1 = np.where(valid, x, inf).min(axis=1), np.where(valid, x, -inf).max(axis=1)
    rects = np.stack([y0, x0, y1, x1], axis=1)
    in_view = valid.any(axis=1) & (y1 >= 0) & (y0 <= 1) & (x1 >= 0) & (x0 <= 1)
    return in_view, rects, c[..., 2].min(axis=1)
