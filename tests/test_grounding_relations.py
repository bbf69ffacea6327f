"""Relations from 3D boxes: on and in the smallest compatible receptacle, nothing for what floats; many items at
once as one item at a time."""

from __future__ import annotations

import numpy as np

from grounding.relations import FLOOR_REACH, HIDDEN_BOTTOM, ON_MARGIN, SIDE_MARGIN, Box, Boxes, parent_of


def box(ident: str, lo: tuple[float, float, float], hi: tuple[float, float, float]) -> Box:
    return Box(ident, ident.split("_")[0], np.array(lo), np.array(hi))


COUNTER = box("CounterTop_0", (0.0, 0.85, 0.0), (3.0, 0.9, 0.6))
CABINET = box("Cabinet_0", (1.0, 0.05, 0.0), (1.5, 0.65, 0.58))
SINK = box("Sink_0", (2.0, 0.5, 0.05), (2.8, 0.92, 0.55))
BASIN = box("SinkBasin_0", (2.1, 0.7, 0.1), (2.7, 0.87, 0.5))
TABLE = box("DiningTable_0", (5.0, 0.0, 2.0), (6.0, 0.75, 3.0))


def test_a_mug_on_the_counter(teach) -> None:
    mug = box("Mug_0", (0.5, 0.9, 0.2), (0.6, 1.0, 0.3))
    assert parent_of(mug, [COUNTER, CABINET, TABLE, mug], teach.ontology) == "CounterTop_0"


def test_in_the_smallest_receptacle_that_holds_it(teach) -> None:
    mug = box("Mug_0", (2.3, 0.72, 0.2), (2.4, 0.82, 0.3))
    assert parent_of(mug, [COUNTER, SINK, BASIN], teach.ontology) == "SinkBasin_0"
    plate = box("Plate_0", (1.1, 0.06, 0.1), (1.35, 0.09, 0.35))
    assert parent_of(plate, [COUNTER, CABINET], teach.ontology) == "Cabinet_0"


def test_what_lies_on_the_counter_is_not_in_the_drawer_below(teach) -> None:
    drawer = box("Drawer_0", (0.1, 0.7, 0.05), (0.6, 0.86, 0.55))  # its top just under the counter's slab
    knife = box("Knife_0", (0.2, 0.9, 0.2), (0.45, 0.92, 0.25))
    assert parent_of(knife, [COUNTER, drawer], teach.ontology) == "CounterTop_0"
    fork = box("Fork_0", (0.2, 0.72, 0.2), (0.4, 0.74, 0.25))
    assert parent_of(fork, [COUNTER, drawer], teach.ontology) == "Drawer_0"


def test_nothing_holds_what_floats_above_or_stands_beside(teach) -> None:
    high = box("Mug_0", (0.5, 1.2, 0.2), (0.6, 1.3, 0.3))
    beside = box("Mug_1", (3.2, 0.9, 0.2), (3.3, 1.0, 0.3))
    assert parent_of(high, [COUNTER], teach.ontology) is None
    assert parent_of(beside, [COUNTER], teach.ontology) is None


def test_what_shows_only_its_upper_part_rests_on_what_is_under_it(teach) -> None:
    """A bottle whose lower part a shelf's lip hides: its seen bottom 0.2 m above the shelf's top, nothing nearer holds
    it; what floats higher still stands on nothing, and nothing rests on a closed container's lid."""
    shelf = box("Shelf_0", (0.0, 1.18, 0.0), (0.3, 1.23, 1.0))
    bottle = box("Bottle_0", (0.05, 1.43, 0.4), (0.12, 1.5, 0.47))
    assert parent_of(bottle, [COUNTER, shelf], teach.ontology) == "Shelf_0"
    shelf_above = box("Shelf_1", (0.0, 1.3, 0.0), (0.3, 1.35, 1.0))
    assert parent_of(bottle, [shelf, shelf_above], teach.ontology) == "Shelf_1", "the highest top under it"
    assert parent_of(box("Bottle_1", (0.05, 1.6, 0.4), (0.12, 1.7, 0.47)), [shelf], teach.ontology) is None
    drawer = box("Drawer_0", (2.0, 0.6, 2.0), (2.5, 0.8, 2.5))
    assert parent_of(box("Knife_0", (2.2, 0.95, 2.2), (2.4, 0.97, 2.25)), [drawer], teach.ontology) is None


def test_a_receptacle_seen_down_to_near_the_floor_reaches_it(teach) -> None:
    """An egg on the fridge's bottom shelf lies below the lowest part of the fridge the frames showed."""
    fridge = box("Fridge_0", (0.0, 0.09, 2.0), (0.9, 1.8, 2.8))
    egg = box("Egg_0", (0.1, 0.02, 2.6), (0.14, 0.1, 2.65))
    assert parent_of(egg, [fridge], teach.ontology) == "Fridge_0"
    cabinet = box("Cabinet_1", (0.0, 0.4, 4.0), (0.5, 0.9, 4.5))  # a wall cabinet's bottom: no floor under it
    assert parent_of(box("Egg_1", (0.1, 0.3, 4.1), (0.14, 0.36, 4.15)), [cabinet], teach.ontology) is None


def test_only_compatible_receptacles_count(teach) -> None:
    # a mug cannot be placed in a toaster, whatever the boxes say
    toaster = box("Toaster_0", (0.4, 0.9, 0.1), (0.7, 1.1, 0.3))
    mug = box("Mug_0", (0.5, 0.95, 0.15), (0.6, 1.05, 0.25))
    assert parent_of(mug, [toaster, COUNTER], teach.ontology) == "CounterTop_0"


def test_a_faucet_stands_in_nothing(teach) -> None:
    faucet = box("Faucet_0", (2.35, 0.87, 0.45), (2.45, 1.1, 0.52))
    assert parent_of(faucet, [COUNTER, SINK, BASIN], teach.ontology) is None


def test_an_appliance_stands_on_furniture_its_footprint_fits(teach) -> None:
    machine = box("CoffeeMachine_0", (0.2, 0.9, 0.1), (0.45, 1.25, 0.4))
    assert parent_of(machine, [COUNTER, box("Mug_0", (0.25, 0.85, 0.1), (0.35, 0.9, 0.2))], teach.ontology) == "CounterTop_0"
    wide = box("Microwave_0", (2.9, 0.9, 0.1), (3.4, 1.2, 0.5))
    assert parent_of(wide, [COUNTER], teach.ontology) is None


def test_the_parents_of_many_items_at_once_are_each_items_parent(teach) -> None:
    rng = np.random.default_rng(11)
    classes = ["CounterTop", "Cabinet", "Drawer", "DiningTable", "Mug", "Plate", "Knife", "Toaster", "SinkBasin", "Apple"]
    boxes = []
    for n in range(60):
        lo = rng.uniform(0.0, 2.0, 3).round(1)  # coarse corners: equal volumes and edges that touch
        boxes.append(Box(f"B_{n}", classes[n % len(classes)], lo, lo + rng.uniform(0.1, 1.5, 3).round(1)))
    parents = Boxes.of(boxes, teach.ontology).parents_of(boxes)
    assert parents == [one_by_one(b, boxes, teach.ontology) for b in boxes] and any(parents)


def one_by_one(item: Box, boxes: list[Box], ontology) -> str | None:
    """The rule of the module's docstring, box by box."""
    cls = ontology.classes[item.class_name]
    if cls.structural:
        return None
    holders = cls.receptacles or {r for c, r in ontology.placement.mounts if c == item.class_name}
    centre = (item.lo + item.hi) / 2
    low, high = (item.lo, item.hi) if not cls.receptacles else (centre, centre)
    fits, under = [], []
    for b in boxes:
        closes = b.class_name in ontology.placement.holds_inside and ontology.affords(b.class_name, "openable")
        top = b.hi[1] + (0.0 if closes else ON_MARGIN)
        bottom = 0.0 if b.lo[1] <= FLOOR_REACH else b.lo[1]
        over = all(b.lo[a] - SIDE_MARGIN <= low[a] and high[a] <= b.hi[a] + SIDE_MARGIN for a in (0, 2))
        if b.id == item.id or b.class_name not in holders or not over:
            continue
        volume = float(np.prod(np.maximum(b.hi - b.lo, 0.01)))
        if bottom - SIDE_MARGIN <= item.lo[1] <= top and centre[1] > bottom:
            fits.append((volume, b.id))
        elif not closes and top < item.lo[1] <= b.hi[1] + HIDDEN_BOTTOM:
            under.append((-b.hi[1], volume, b.id))
    if fits:
        return min(fits)[1]
    return min(under)[2] if under else None


def test_the_parents_at_rows_are_the_parents_of_those_boxes(teach) -> None:
    mug = box("Mug_0", (0.4, 0.9, 0.4), (0.5, 1.0, 0.5))
    boxes = Boxes.of([COUNTER, CABINET, mug], teach.ontology)
    assert boxes.parents_at([2, 0]) == boxes.parents_of([mug, COUNTER]) == ["CounterTop_0", None]
