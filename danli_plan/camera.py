"""The egocentric pinhole camera an environment describes in its observations: its pose from the agent's,
pixel rays, unprojection of depth frames, projection of points and boxes.

Conventions (AI2-THOR's): y is up, heading 0 looks along +z and 90 along +x, positive pitch looks down. Pixels
are square and the field of view is vertical, so the focal length is half the image height over the tangent of
half the field of view. Ray directions have a forward component of 1, so the distance along a ray is the planar
depth that AI2-THOR's depth frames hold. The agent's layer takes the camera from the observation, never from a
simulator.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property, lru_cache
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from danli_plan.environment import Pose


@dataclass(frozen=True)
class Camera:
    """A pinhole camera on the agent: vertical field of view (degrees), height of its centre above the floor
    (metres), the pitches it may take (degrees, positive looks down), the (height, width) of its frames (None
    when the environment renders none; the view is then square), and the nearest depth it sees (metres).
    The defaults are AI2-THOR's as TEACh uses it."""

    field_of_view: float = 90.0
    height: float = 1.5
    pitch_limits: tuple[int, int] = (-30, 60)
    image_size: tuple[int, int] | None = None
    near: float = 0.05

    @property
    def aspect(self) -> float:
        """Width over height of the view."""
        return 1.0 if self.image_size is None else self.image_size[1] / self.image_size[0]

    @cached_property
    def tan_half(self) -> float:
        """The tangent of half the vertical field of view: the view's half height at depth 1. Rounded to 12
        digits, so that a 90 degree view is exactly 1 and its rays exactly the pixel offsets."""
        return round(math.tan(math.radians(self.field_of_view / 2)), 12)

    @property
    def half_extent(self) -> tuple[float, float]:
        """(half width, half height) of the view at depth 1: a camera-frame point (x, y, z) is in view when
        |x| <= half width * z and |y| <= half height * z."""
        return self.aspect * self.tan_half, self.tan_half

    def origin(self, pose: Pose) -> np.ndarray:
        """The camera's centre in the world."""
        return np.array([pose.x, self.height, pose.z])

    def pixel_rays(self, height: int, width: int, pose: Pose) -> tuple[np.ndarray, tuple[np.ndarray, np.ndarray, np.ndarray]]:
        """World directions (h, w, 3) of the rays through the pixel centres of an h x w frame, and the inverses
        of their x, y and z components as three contiguous (h, w) arrays (zeros made tiny so that a slab test
        never divides by zero). Read-only and cached: poses repeat."""
        return _pixel_rays(height, width, pose.heading, pose.pitch, self.tan_half)

    def unproject(self, pose: Pose, depth: np.ndarray) -> np.ndarray:
        """World points (h, w, 3) seen at each pixel of a planar depth frame taken from `pose`."""
        directions, _ = self.pixel_rays(depth.shape[0], depth.shape[1], pose)
        return directions * depth[..., None] + self.origin(pose)

    def point_ray(self, pose: Pose, point: tuple[float, float]) -> np.ndarray:
        """The world direction (forward component 1) through a view point (y, x) in [0, 1]."""
        y, x = point
        u, v = (2 * x - 1) * self.aspect * self.tan_half, (2 * y - 1) * self.tan_half
        return basis(pose.heading, pose.pitch) @ np.array([u, -v, 1.0])

    def to_camera(self, pose: Pose, points: np.ndarray) -> np.ndarray:
        """World points (..., 3) in the camera frame (x right, y up, z forward)."""
        return (points - self.origin(pose)) @ basis(pose.heading, pose.pitch)

    def project(self, pose: Pose, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """View points (..., 2) as (y, x) in [0, 1] (inside the view when both are), and the depth (...)."""
        c = self.to_camera(pose, points)
        z = c[..., 2]
        y, x = self._view(c, np.where(z > self.near, z, self.near))
        return np.stack([y, x], axis=-1), z

    def box_view_rects(self, pose: Pose, lo: np.ndarray, hi: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """For boxes (n, 3): whether each may appear in view; its rectangle (n, 4) = (y0, x0, y1, x1) in view
        coordinates, the bounds of its image (of its corners in front of the camera and of the points where its
        edges cross the near plane); and the least planar depth of any of its points (n,)."""
        near = self.near
        points = lo[:, None, :] + (hi - lo)[:, None, :] * _CORNERS[None, :, :]
        c = self.to_camera(pose, points)
        a, b = c[:, _EDGES[:, 0]], c[:, _EDGES[:, 1]]  # (n, 12, 3)
        za, zb = a[..., 2], b[..., 2]
        crossing = (za > near) != (zb > near)
        t = np.where(crossing, (near - za) / np.where(crossing, zb - za, 1.0), 0.0)
        cut = a + (b - a) * t[..., None]
        candidates = np.concatenate([c, cut], axis=1)  # (n, 20, 3)
        valid = np.concatenate([c[..., 2] > near, crossing], axis=1)
        y, x = self._view(candidates, np.maximum(candidates[..., 2], near))
        inf = np.inf
        y0, y1 = np.where(valid, y, inf).min(axis=1), np.where(valid, y, -inf).max(axis=1)
        x0, x1 = np.where(valid, x, inf).min(axis=1), np.where(valid, x, -inf).max(axis=1)
        rects = np.stack([y0, x0, y1, x1], axis=1)
        in_view = valid.any(axis=1) & (y1 >= 0) & (y0 <= 1) & (x1 >= 0) & (x0 <= 1)
        return in_view, rects, c[..., 2].min(axis=1)

    def spheres_near_view(self, pose: Pose, centre: np.ndarray, radius: np.ndarray) -> np.ndarray:
        """For spheres (n, 3), (n,): whether each may reach into the view (False only for those wholly behind
        the camera or wholly beyond one side of the view): a cheap cull before finer tests."""
        half_width, half_height = self.half_extent
        b = (centre - self.origin(pose)) @ basis(pose.heading, pose.pitch)
        return ((b[:, 2] > -radius) & (np.abs(b[:, 0]) - half_width * b[:, 2] <= radius * math.sqrt(1 + half_width ** 2))
                & (np.abs(b[:, 1]) - half_height * b[:, 2] <= radius * math.sqrt(1 + half_height ** 2)))

    def _view(self, c: np.ndarray, z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """View coordinates (y, x) of camera-frame points (..., 3) at (clamped) depths z."""
        x = (c[..., 0] / z / self.tan_half / self.aspect + 1) / 2
        y = (1 - c[..., 1] / z / self.tan_half) / 2
        return y, x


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


@lru_cache(maxsize=64)
def _pixel_rays(height: int, width: int, heading: int, pitch: int,
                tan_half: float) -> tuple[np.ndarray, tuple[np.ndarray, np.ndarray, np.ndarray]]:
    f = height / 2 / tan_half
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


_CORNERS = np.array([(a, b, c) for a in (0.0, 1.0) for b in (0.0, 1.0) for c in (0.0, 1.0)])
# The box's 12 edges as pairs of corner indices (corners differ in one coordinate).
_EDGES = np.array([(i, j) for i in range(8) for j in range(i + 1, 8) if (i ^ j).bit_count() == 1])
