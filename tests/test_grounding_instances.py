"""The instance table: registration, per-class grouping, and the union of voxel masks."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from grounding.instances import InstanceTable, sorted_union


def test_by_class_groups_the_accepted_instances_in_the_tables_order() -> None:
    table = InstanceTable()
    first, other, second, gone = (table.register(c) for c in ("Mug", "Cup", "Mug", "Mug"))
    gone.gone = True
    groups = table.by_class(lambda i: not i.gone)
    assert groups == {"Mug": [first, second], "Cup": [other]}
    assert [i.id for i in groups["Mug"]] == ["Mug_0", "Mug_1"]


@settings(max_examples=200, deadline=None)
@given(st.lists(st.integers(0, 60), max_size=30), st.lists(st.integers(0, 60), max_size=30))
def test_the_sorted_union_is_numpys_union(a, b) -> None:
    first, second = np.unique(np.array(a, dtype=np.int64)), np.unique(np.array(b, dtype=np.int64))
    union = sorted_union(first, second)
    assert union.dtype == np.int64 and np.array_equal(union, np.union1d(first, second))
