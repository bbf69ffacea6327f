"""The instance table: registration, per-class grouping, and the union of voxel masks."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from grounding.instances import PARTS, ROBUST_POINTS, TRIM, InstanceTable, Sighting, TrackedInstance, boxes


def test_by_class_groups_the_accepted_instances_in_the_tables_order() -> None:
    table = InstanceTable()
    first, other, second, gone = (table.register(c) for c in ("Mug", "Cup", "Mug", "Mug"))
    gone.gone = True
    groups = table.by_class(lambda i: not i.gone)
    assert groups == {"Mug": [first, second], "Cup": [other]}
    assert [i.id for i in groups["Mug"]] == ["Mug_0", "Mug_1"]


@settings(max_examples=200, deadline=None)
@given(st.lists(st.lists(st.integers(0, 60), max_size=30), max_size=2 * PARTS + 3), st.integers(0, 2 * PARTS + 3))
def test_the_voxel_mask_is_the_union_of_the_sightings_masks(masks, moved) -> None:
    instance, twin = TrackedInstance("Mug_0", "Mug"), TrackedInstance("Mug_1", "Mug")
    union = np.zeros(0, dtype=np.int64)
    for n, mask in enumerate(masks):
        if n == moved:
            instance.moved(None)
            union = np.zeros(0, dtype=np.int64)
        voxels = np.unique(np.array(mask, dtype=np.int64))
        seen = Sighting(np.zeros(3), np.ones(3), voxels, len(mask))
        (twin if n % 5 == 4 else instance).merge(seen, n, n)
        if n % 5 != 4:
            union = np.union1d(union, voxels)
        if n % 7 == 6:  # asked now and then: the parts are joined when asked and every PARTS sightings
            assert instance.voxels.dtype == np.int64 and np.array_equal(instance.voxels, union)
    assert np.array_equal(instance.voxels, union)
    instance.absorb(twin)
    assert np.array_equal(instance.voxels, np.union1d(union, twin.voxels))


@settings(max_examples=200, deadline=None)
@given(st.lists(st.integers(0, 160), max_size=8), st.integers(0, 2**32 - 1))
def test_the_boxes_of_a_frame_are_each_detections_trimmed_bounds(sizes, seed) -> None:
    rng = np.random.default_rng(seed)
    columns = rng.uniform(-3, 3, (3, 400)).round(2)  # rounded: ties among the values
    pixels = [np.sort(rng.choice(400, n, replace=False)) for n in sizes]
    for p, box in zip(pixels, boxes(columns, pixels), strict=True):
        if not len(p):
            assert box is None
            continue
        points, n = columns[:, p].T, len(p)
        k = int(n * TRIM) if n >= ROBUST_POINTS else 0
        lo, hi = np.partition(points, k, axis=0)[k], np.partition(points, n - 1 - k, axis=0)[n - 1 - k]
        assert box is not None and np.array_equal(box[0], lo) and np.array_equal(box[1], hi)

