"""Pictures for people: PNG files written with zlib and struct, a top-down map of a scene with the agent and
its path, and an observation's segmentation and depth side by side."""

from __future__ import annotations

import itertools
import struct
import zlib
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from danli_plan.environment import Observation, Pose
from danli_plan.files import atomic_write
from danli_plan.floor_plan import FloorPlan
from danli_plan.sim.scene import Scene
from danli_plan.world import WorldState

if TYPE_CHECKING:
    from danli_plan.sim.simulator import Simulator

FLOOR = (236, 232, 224)
OUTSIDE = (70, 70, 70)
PATH = (40, 110, 230)
AGENT = (220, 30, 30)
OUTLINE = (20, 20, 20)


def png_bytes(rgb: np.ndarray) -> bytes:
    """An 8-bit RGB image (h, w, 3) as PNG bytes."""
    image = np.ascontiguousarray(rgb, dtype=np.uint8)
    height, width, _ = image.shape
    raw = b"".join(b"\x00" + image[row].tobytes() for row in range(height))

    def chunk(kind: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw, 6)) + chunk(b"IEND", b"")


def write_png(path: Path, rgb: np.ndarray) -> None:
    atomic_write(Path(path), png_bytes(rgb))


def class_colour(name: str) -> tuple[int, int, int]:
    """A stable, fairly bright colour for a class name."""
    h = zlib.crc32(name.encode())
    return (60 + h % 180, 60 + (h >> 8) % 180, 60 + (h >> 16) % 180)


def map_image(floor_plan: FloorPlan, world: WorldState, poses: Sequence[Pose] = (), scale: int = 48) -> np.ndarray:
    """Top-down RGB map: floor and walls, each instance's footprint (furniture first, small things on
    top), the path through `poses` and the agent at the last one, an arrow for its heading. North (z = 0)
    is at the top."""
    x0, z0, x1, z1 = floor_plan.extent
    width, height = round((x1 - x0) * scale), round((z1 - z0) * scale)
    image = np.empty((height, width, 3), dtype=np.uint8)
    image[:] = OUTSIDE
    cell = floor_plan.cell * scale
    for r, row in enumerate(floor_plan.rows):
        for c, char in enumerate(row):
            if char == ".":
                image[int(r * cell):int((r + 1) * cell), int(c * cell):int((c + 1) * cell)] = FLOOR

    def pixel(x: float, z: float) -> tuple[int, int]:
        return int((z - z0) * scale), int((x - x0) * scale)

    boxes = [i for i in world.instances if i.centroid is not None and i.size is not None]
    boxes.sort(key=lambda i: (-(i.size[0] * i.size[2]), i.centroid[1]))  # type: ignore[index]
    for instance in boxes:
        (x, _, z), (sx, _, sz) = instance.centroid, instance.size  # type: ignore[misc]
        r0, c0 = pixel(x - sx / 2, z - sz / 2)
        r1, c1 = pixel(x + sx / 2, z + sz / 2)
        r1, c1 = max(r1, r0 + 2), max(c1, c0 + 2)
        image[max(r0, 0):max(r1, 0), max(c0, 0):max(c1, 0)] = class_colour(instance.class_name)
    for a, b in itertools.pairwise(poses):
        (ra, ca), (rb, cb) = pixel(a.x, a.z), pixel(b.x, b.z)
        for t in np.linspace(0.0, 1.0, max(abs(ra - rb), abs(ca - cb)) + 1).tolist():
            r, c = round(ra + (rb - ra) * t), round(ca + (cb - ca) * t)
            image[max(r - 1, 0):r + 2, max(c - 1, 0):c + 2] = PATH
    if poses:
        pose = poses[-1]
        r, c = pixel(pose.x, pose.z)
        k = max(3, scale // 10)
        image[max(r - k, 0):r + k + 1, max(c - k, 0):c + k + 1] = AGENT
        dz, dx = round(np.cos(np.radians(pose.heading))), round(np.sin(np.radians(pose.heading)))
        for step in range(k, 3 * k):
            rr, cc = r + int(dz * step), c + int(dx * step)
            if 0 <= rr < height and 0 <= cc < width:
                image[max(rr - 1, 0):rr + 2, max(cc - 1, 0):cc + 2] = AGENT
    return image


def write_map_png(scene_or_sim: Scene | Simulator, path: Path, path_poses: Sequence[Pose] | None = None, scale: int = 48) -> None:
    """Write the top-down map of a Scene or of a Simulator's current state; a simulator's own path is drawn
    unless `path_poses` is given."""
    if not isinstance(scene_or_sim, Scene):
        floor_plan, world = scene_or_sim.scene.floor_plan, scene_or_sim.world()
        poses = list(path_poses) if path_poses is not None else scene_or_sim.path
    else:
        floor_plan, world = scene_or_sim.floor_plan, scene_or_sim.world
        poses = list(path_poses) if path_poses is not None else [scene_or_sim.start]
    write_png(Path(path), map_image(floor_plan, world, poses, scale))


def segmentation_rgb(observation: Observation, classes: dict[str, str], outlines: bool = False) -> np.ndarray:
    """The segmentation coloured by class (`classes` maps instance ids to class names); with `outlines`, the
    pixels where one instance meets another or the background drawn dark."""
    if observation.segmentation is None:
        raise ValueError("the observation has no frames (the simulator was made with frame_size=None)")
    seg = observation.segmentation
    palette = np.array([class_colour(classes.get(i, i)) for i in observation.segment_ids] + [OUTSIDE], dtype=np.uint8)
    image = palette[np.where(seg < 0, len(observation.segment_ids), seg)]
    if outlines:
        edge = np.zeros(seg.shape, dtype=bool)
        edge[:, 1:] |= (seg[:, 1:] != seg[:, :-1]) & (seg[:, 1:] >= 0)
        edge[1:, :] |= (seg[1:, :] != seg[:-1, :]) & (seg[1:, :] >= 0)
        image[edge] = OUTLINE
    return image


def depth_rgb(observation: Observation, far: float = 5.0) -> np.ndarray:
    """The depth as grey (near is light, `far` metres and beyond black)."""
    if observation.depth is None:
        raise ValueError("the observation has no frames (the simulator was made with frame_size=None)")
    depth = np.clip(observation.depth / far, 0.0, 1.0)
    return np.repeat(((1.0 - depth) * 255).astype(np.uint8)[..., None], 3, axis=2)


def frame_image(observation: Observation, classes: dict[str, str]) -> np.ndarray:
    """The segmentation (coloured by class) and the depth (grey, near is light) side by side; `classes`
    maps instance ids to class names."""
    return np.concatenate([segmentation_rgb(observation, classes), depth_rgb(observation)], axis=1)
