"""The world model's derived views: children and ancestors."""

from danli_plan.world import Instance, WorldState, ancestors


def test_ancestors_walk_every_chain_nearest_first() -> None:
    world = WorldState((Instance("CounterTop_0", "CounterTop"),
                        Instance("Plate_0", "Plate", parents=("CounterTop_0",)),
                        Instance("Apple_0", "Apple", parents=("Plate_0",))))
    assert world.ancestors("Apple_0") == ["Plate_0", "CounterTop_0"]
    assert world.ancestors("CounterTop_0") == []
    assert world.children["Plate_0"] == ("Apple_0",)


def test_ancestors_stop_at_unknown_ids_and_cycles() -> None:
    parents = {"a": ("b",), "b": ("a", "ghost")}
    assert ancestors("a", lambda i: parents.get(i, ())) == ["b", "ghost", "a"]
    world = WorldState((Instance("Mug_0", "Mug", parents=("Gone_0",)),))
    assert world.ancestors("Mug_0") == ["Gone_0"]
