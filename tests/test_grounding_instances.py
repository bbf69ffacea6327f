"""The instance table: registration and per-class grouping."""

from __future__ import annotations

from grounding.instances import InstanceTable


def test_by_class_groups_the_accepted_instances_in_the_tables_order() -> None:
    table = InstanceTable()
    first, other, second, gone = (table.register(c) for c in ("Mug", "Cup", "Mug", "Mug"))
    gone.gone = True
    groups = table.by_class(lambda i: not i.gone)
    assert groups == {"Mug": [first, second], "Cup": [other]}
    assert [i.id for i in groups["Mug"]] == ["Mug_0", "Mug_1"]
