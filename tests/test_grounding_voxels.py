"""The 0.25 m semantic voxel map: binning, alignment with the agent's cells, hits, free space, classes."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from danli_plan.environment import Observation, Pose
from grounding.camera import frame_camera
from grounding.pointcloud import point_cloud
from grounding.voxels import PENDING_FRAMES, VoxelMap, add_counts, mask_voxels, sorted_unique


def test_points_fall_in_the_voxel_that_contains_them() -> None:
    grid = VoxelMap((0.0, 0.0, 0.0), (4, 4, 4))
    flat, inside = grid.index(np.array([[0.3, 0.1, 0.6], [0.99, 0.99, 0.99], [1.0, 0.0, 0.0], [-0.01, 0.5, 0.5]]))
    assert inside.tolist() == [True, True, False, False]
    assert [c.tolist() for c in np.unravel_index(flat, grid.shape)] == [[1, 3], [0, 3], [2, 3]]
    assert np.allclose(grid.centres(flat[:1]), [[0.375, 0.125, 0.625]])


def test_the_map_around_a_pose_puts_the_pose_at_a_voxel_column_centre() -> None:
    grid = VoxelMap.around(Pose(4.125, 1.625), half_extent=2.0)
    (flat,), _ = grid.index(np.array([[4.125, 0.1, 1.625]]))
    assert np.allclose(grid.centres(np.array([flat]))[0, [0, 2]], (4.125, 1.625))
    assert grid.shape == (17, 12, 17)


def test_a_frame_adds_hits_free_space_and_class_votes() -> None:
    pose = Pose(0.125, 0.125, heading=0, pitch=0)
    depth = np.full((4, 4), 1.0, dtype=np.float32)  # a wall 1 m ahead (z = 1.125)
    cloud = point_cloud(frame_camera(Observation(pose, None), depth.shape), depth)
    grid = VoxelMap.around(pose, half_extent=3.0)
    voxels = grid.pixel_voxels(cloud)
    mask = np.zeros((4, 4), dtype=bool)
    mask[:2, :2] = True
    grid.update(cloud, voxels, [("Mug", cloud.pixels(mask))])
    occupied = grid.occupied()
    assert occupied.sum() == len(np.unique(voxels))
    hit = np.unravel_index(voxels[0, 0], grid.shape)
    assert occupied[hit] and not grid.free.reshape(grid.shape)[hit]
    # the voxel the camera is in was crossed by every ray and holds no surface
    (camera,), _ = grid.index(np.array([[0.125, 1.5, 0.375]]))
    assert grid.free[camera] > 0 and grid.hits[camera] == 0
    label, names = grid.semantic()
    assert names == ["Mug"] and label[hit] == 0 and (label == 0).sum() == len(np.unique(voxels[mask]))
    assert grid.observed().sum() > occupied.sum()


def test_pixel_voxels_are_the_voxels_of_the_points_and_minus_one_without_a_reading_or_outside() -> None:
    pose = Pose(0.125, 0.125, heading=0, pitch=0)
    depth = np.full((4, 4), 1.0, dtype=np.float32)
    depth[0, 0] = 0.0  # no reading
    depth[3, 3] = 9.0  # beyond the map's 3 m
    cloud = point_cloud(frame_camera(Observation(pose, None), depth.shape), depth)
    grid = VoxelMap.around(pose, half_extent=3.0)
    voxels = grid.pixel_voxels(cloud)
    assert voxels[0, 0] == -1 and voxels[3, 3] == -1
    inside = (voxels >= 0)
    assert inside.sum() == 14
    flat, _ = grid.index(cloud.points[inside])
    assert (voxels[inside] == flat).all()


@settings(max_examples=200, deadline=None)
@given(st.integers(1, 40), st.lists(st.lists(st.integers(0, 59), max_size=25), max_size=6), st.integers(0, 2**32 - 1))
def test_mask_voxels_counts_the_voxels_of_each_mask_as_a_unique_of_each_mask_does(span, masks, seed) -> None:
    rng = np.random.default_rng(seed)
    voxels = rng.integers(-1, span, (6, 10))  # -1: no reading
    pixels = [np.unique(np.array(m, dtype=np.int64)) for m in masks]
    result = mask_voxels(voxels, pixels)
    assert len(result) == len(pixels)
    for p, (cells, counts) in zip(pixels, result, strict=True):
        seen = voxels.reshape(-1)[p]
        want_cells, want_counts = np.unique(seen[seen >= 0], return_counts=True)
        assert np.array_equal(cells, want_cells) and np.array_equal(counts, want_counts)


def test_counts_read_at_the_end_are_those_read_after_every_frame() -> None:
    rng = np.random.default_rng(7)
    maps = [VoxelMap.around(Pose(0.125, 0.125), half_extent=3.0) for _ in range(2)]
    for frame in range(PENDING_FRAMES + 5):  # past the frames that may wait
        pose = Pose(0.125 + 0.25 * (frame % 3), 0.125, heading=90 * (frame % 4), pitch=30 * (frame % 2))
        depth = rng.uniform(0.0, 4.0, (8, 8)).astype(np.float32)
        cloud = point_cloud(frame_camera(Observation(pose, None), depth.shape), depth)
        masks = [(name, cloud.pixels(rng.random((8, 8)) < 0.3)) for name in ("Mug", ["Cup", "Bowl"][frame % 2])]
        for grid in maps:
            covered = grid.update(cloud, grid.pixel_voxels(cloud), masks)
            assert len(covered) == 2
        maps[0].hits  # noqa: B018 - read after every frame
    eager, lazy = maps
    assert np.array_equal(eager.hits, lazy.hits) and np.array_equal(eager.free, lazy.free)
    assert list(eager.channels) == list(lazy.channels) == ["Mug", "Cup", "Bowl"]
    assert all(np.array_equal(eager.channels[c], lazy.channels[c]) for c in eager.channels)
    assert lazy.hits.sum() > 0 and lazy.free.sum() > 0


@settings(max_examples=100, deadline=None)
@given(st.lists(st.integers(0, 49), max_size=40), st.integers(0, 3))
def test_counts_are_added_once_per_index_repeats_included(indices, start) -> None:
    counts = np.full(50, start, dtype=np.uint32)
    expected = counts + np.bincount(np.array(indices, dtype=np.int64), minlength=50).astype(np.uint32)
    add_counts(counts, np.array(indices, dtype=np.int32))
    assert counts.dtype == np.uint32 and np.array_equal(counts, expected)


@settings(max_examples=200, deadline=None)
@given(st.lists(st.integers(-5, 40), max_size=60))
def test_sorted_unique_is_numpys_unique_with_counts(values) -> None:
    unique, counts = sorted_unique(np.array(values, dtype=np.int64))
    expected, expected_counts = np.unique(np.array(values, dtype=np.int64), return_counts=True)
    np.testing.assert_array_equal(unique, expected)
    np.testing.assert_array_equal(counts, expected_counts)
