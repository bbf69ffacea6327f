"""Goal conditions of the TEACh task families, against counts worked out by hand from TEACh's rules."""

from __future__ import annotations

import pytest

from danli_plan.tasks.families import FAMILIES, Task, TaskError, check_goal, task_definitions
from tests.helpers.worlds import obj, world

SINK = (obj("Sink_0"), obj("SinkBasin_0", parents=("Sink_0",)))


def breakfast(**overrides: object) -> Task:
    params: dict[str, object] = {"coffees": 0, "plates_of_toast": 0, "potato_dishes": 0, "potato_container": "Plate",
                                 "apple_dishes": 0, "apple_container": "Plate", "sandwiches": 0, "sandwich_lettuce": 1,
                                 "sandwich_tomato": 0, "salads": 0, "salad_lettuce": 1, "salad_tomato": 1, "salad_potato": 0,
                                 "serving_spot": "DiningTable"}
    params.update(overrides)
    return Task("Breakfast", params)  # type: ignore[arg-type]


def test_every_family_is_defined_with_its_teach_id():
    definitions = task_definitions()
    assert set(FAMILIES) <= set(definitions)
    assert definitions["Coffee"].task_id == 102 and definitions["Breakfast"].task_id == 301


def test_coffee_counts_type_clean_and_coffee(teach):
    # objectType + isDirty + simbotIsFilledWithCoffee = 3; a dirty empty mug meets only its type.
    dirty = world(teach, obj("Mug_0", isDirty=True))
    assert (check_goal(Task("Coffee"), dirty).total, check_goal(Task("Coffee"), dirty).satisfied) == (3, 1)
    # The best candidate counts: a clean mug (2 of 3) rather than a dirty one.
    two = world(teach, obj("Mug_0", isDirty=True), obj("Mug_1", isDirty=False))
    assert check_goal(Task("Coffee"), two).satisfied == 2
    done = world(teach, obj("Mug_0", isDirty=True), obj("Mug_1", simbotIsFilledWithCoffee=True))
    status = check_goal(Task("Coffee"), done)
    assert (status.total, status.satisfied, status.success, status.unsatisfied) == (3, 3, True, ())


def test_coffee_problems_name_the_instance(teach):
    status = check_goal(Task("Coffee"), world(teach, obj("Mug_0", isDirty=True)))
    assert not status.success
    assert any("Mug_0" in line and "isDirty" in line for line in status.unsatisfied)


def test_water_plant_and_boil(teach):
    dry = world(teach, obj("HousePlant_0"))
    assert (check_goal(Task("Water Plant"), dry).total, check_goal(Task("Water Plant"), dry).satisfied) == (2, 1)
    wet = world(teach, obj("HousePlant_0", isFilledWithLiquid=True))
    assert check_goal(Task("Water Plant"), wet).success
    boil = Task("Boil X", {"X": "Potato"})
    assert (check_goal(boil, world(teach, obj("Potato_0"))).satisfied, check_goal(boil, world(teach, obj("Potato_0"))).total) == (1, 2)
    assert check_goal(boil, world(teach, obj("Potato_0"), obj("Potato_1", simbotIsBoiled=True))).success


def test_plate_of_toast_by_hand(teach):
    task = Task("Plate Of Toast")
    # toast: BreadSliced + isCooked (2); Clean X Plate: Plate + isDirty (2) and a Sink + receptacle (2); relation: 1.
    start = world(teach, *SINK, obj("Bread_0"), obj("Plate_0", isDirty=True))
    status = check_goal(task, start)
    # The whole bread meets neither toast condition; the dirty plate meets its class; the sink both; no clean plate.
    assert (status.total, status.satisfied, status.success) == (7, 3, False)
    middle = world(teach, *SINK, obj("BreadSliced_0", isCooked=True), obj("Plate_0"))
    assert check_goal(task, middle).satisfied == 6
    done = world(teach, *SINK, obj("Plate_0"), obj("BreadSliced_0", parents=("Plate_0",), isCooked=True))
    assert check_goal(task, done) == check_goal(task, done).__class__(7, 7, True, ())
    on_dirty = world(teach, *SINK, obj("Plate_0", isDirty=True), obj("BreadSliced_0", parents=("Plate_0",), isCooked=True))
    assert not check_goal(task, on_dirty).success


def test_n_slices_whole_object_needs_one_candidate(teach):
    task = Task("N Slices Of X In Y", {"N": 2, "X": "Tomato", "preposition": "on", "Y": "Plate"})
    # Sliced X x2: objectType (1 each) + knife (1: shared, counted once) = 3; Clean X: 4; relation: 2 -> 9.
    start = world(teach, *SINK, obj("Knife_0"), obj("Tomato_0"), obj("Plate_0"))
    status = check_goal(task, start)
    # knife 1, plate 2, sink 2, no tomato slice (the whole tomato meets nothing).
    assert (status.total, status.satisfied) == (9, 5)
    done = world(teach, *SINK, obj("Knife_0"), obj("Plate_0"),
                 obj("TomatoSliced_0", parents=("Plate_0",)), obj("TomatoSliced_1", parents=("Plate_0",)))
    assert check_goal(task, done).success and check_goal(task, done).satisfied == 9
    one = world(teach, *SINK, obj("Knife_0"), obj("Plate_0"),
                obj("TomatoSliced_0", parents=("Plate_0",)), obj("TomatoSliced_1"))
    assert (check_goal(task, one).satisfied, check_goal(task, one).success) == (8, False)


def test_cooked_slices_count_cooking(teach):
    task = Task("N Cooked Slices Of X In Y", {"N": 1, "X": "Potato", "preposition": "in", "Y": "Bowl"})
    raw = world(teach, *SINK, obj("Knife_0"), obj("Bowl_0"), obj("PotatoSliced_0", parents=("Bowl_0",)))
    status = check_goal(task, raw)
    # slice: PotatoSliced + isCooked (2, one met) + knife (1); Clean X Bowl 4; relation needs the cooked one: 0 of 1.
    assert (status.total, status.satisfied, status.success) == (8, 6, False)
    cooked = world(teach, *SINK, obj("Knife_0"), obj("Bowl_0"), obj("PotatoSliced_0", parents=("Bowl_0",), isCooked=True))
    assert check_goal(task, cooked).success


def test_clean_all_counts_every_member_of_the_semantic_class(teach):
    task = Task("Clean All X", {"X": "Tableware"})
    scene = world(teach, *SINK, obj("Mug_0", isDirty=True), obj("Plate_0"), obj("Bowl_0", isDirty=True), obj("Pan_0", isDirty=True))
    status = check_goal(task, scene)
    # three Tableware objects x 2 conditions, two dirty; the sink 2; the pan is not Tableware.
    assert (status.total, status.satisfied, status.success) == (8, 6, False)
    clean = world(teach, *SINK, obj("Mug_0"), obj("Plate_0"))
    assert (check_goal(task, clean).total, check_goal(task, clean).success) == (6, True)


def test_put_all_on_any_counts_only_the_relation_and_the_receptacle(teach):
    task = Task("Put All X On Y", {"X": "Fork", "preposition": "on", "Y": "DiningTable"})
    scene = world(teach, obj("DiningTable_0"), obj("DiningTable_1"), obj("CounterTop_0"), obj("Drawer_0"),
                  obj("Fork_0", parents=("DiningTable_0",)), obj("Fork_1", parents=("DiningTable_1",)),
                  obj("Fork_2", parents=("Drawer_0",)))
    status = check_goal(task, scene)
    # the all-forks component has no conditions to report and is left out; DiningTable + receptacle: 2; forks: 3.
    assert (status.total, status.satisfied, status.success) == (5, 4, False)
    # Inside a bowl on the table counts as on the table (parentReceptacles lists every receptacle above).
    nested = world(teach, obj("DiningTable_0"), obj("Bowl_0", parents=("DiningTable_0",)), obj("Fork_0", parents=("Bowl_0",)))
    assert check_goal(task, nested).success


def test_put_all_in_one_needs_a_single_receptacle(teach):
    task = Task("Put All X In One Y", {"X": "Fork", "preposition": "in", "Y": "Drawer"})
    split = world(teach, obj("Drawer_0"), obj("Drawer_1"), obj("Fork_0", parents=("Drawer_0",)),
                  obj("Fork_1", parents=("Drawer_1",)), obj("Fork_2", parents=("Drawer_1",)))
    status = check_goal(task, split)
    # the best drawer holds 2 of the 3 forks.
    assert (status.total, status.satisfied, status.success) == (5, 4, False)
    together = world(teach, obj("Drawer_0"), obj("Drawer_1"), *(obj(f"Fork_{n}", parents=("Drawer_1",)) for n in range(3)))
    assert check_goal(task, together).success


def test_sandwich_and_salad_by_hand(teach):
    sandwich = Task("Sandwich", {"lettuce": 1, "tomato": 0})
    start = world(teach, *SINK, obj("Knife_0"), obj("Bread_0"), obj("Lettuce_0"), obj("Plate_0", isDirty=True))
    status = check_goal(sandwich, start)
    # 2 toasts x 2 (0 met; the whole bread is the one candidate), lettuce slice 1 + knife 1 (knife met),
    # Clean X 4 (plate type, sink 2), relation 2 + 1 (no clean plate).
    assert (status.total, status.satisfied) == (13, 4)
    done = world(teach, *SINK, obj("Knife_0"), obj("Plate_0"),
                 obj("BreadSliced_0", parents=("Plate_0",), isCooked=True), obj("BreadSliced_1", parents=("Plate_0",), isCooked=True),
                 obj("LettuceSliced_0", parents=("Plate_0",)))
    assert check_goal(sandwich, done).success and check_goal(sandwich, done).satisfied == 13
    salad = Task("Salad", {"lettuce": 1, "tomato": 1, "potato": 0})
    made = world(teach, *SINK, obj("Knife_0"), obj("Plate_0"), obj("LettuceSliced_0", parents=("Plate_0",)),
                 obj("TomatoSliced_0", parents=("Plate_0",)))
    status = check_goal(salad, made)
    assert (status.total, status.satisfied, status.success) == (10, 10, True)


def test_breakfast_relation_puts_items_on_the_serving_spot(teach):
    task = breakfast(coffees=1, plates_of_toast=1)
    scene = world(teach, *SINK, obj("DiningTable_0"), obj("CounterTop_0"), obj("Mug_0", parents=("DiningTable_0",), simbotIsFilledWithCoffee=True),
                  obj("Plate_0", parents=("CounterTop_0",)), obj("BreadSliced_0", parents=("Plate_0",), isCooked=True))
    status = check_goal(task, scene)
    # coffee 3, plate of toast 7, serving spot 2, relation 2 (the plate is on the counter).
    assert (status.total, status.satisfied, status.success) == (14, 13, False)
    moved = world(teach, *SINK, obj("DiningTable_0"), obj("Mug_0", parents=("DiningTable_0",), simbotIsFilledWithCoffee=True),
                  obj("Plate_0", parents=("DiningTable_0",)), obj("BreadSliced_0", parents=("Plate_0",), isCooked=True))
    assert check_goal(task, moved).success


def test_bad_tasks_are_clear_errors(teach):
    with pytest.raises(TaskError, match="did you mean `Coffee`"):
        check_goal(Task("Cofee"), world(teach))
    with pytest.raises(TaskError, match="missing X"):
        check_goal(Task("Boil X"), world(teach))
    with pytest.raises(TaskError, match="unexpected Z"):
        check_goal(Task("Coffee", {"Z": 1}), world(teach))
