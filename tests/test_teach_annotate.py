"""DANLI subgoals of the EDH fixture, and the annotation rules one by one on small change sets."""

from __future__ import annotations

from danli_plan.domain import DomainSpec
from danli_plan.subgoal import Subgoal
from danli_plan.teach.annotate import annotate_edh, subgoals_from_changes
from danli_plan.teach.edh import ActionRecord, edh_from_dict, load_edh
from tests.helpers.teach_edh import KITCHEN, MUG, PLATE, TOMATO, room_edh


def _triples(subgoals: list[Subgoal] | tuple[Subgoal, ...]) -> list[tuple[str, str, str | None]]:
    return [(s.patient, s.predicate, s.destination) for s in subgoals]


def test_the_fixture_s_subgoals(teach: DomainSpec) -> None:
    annotation = annotate_edh(load_edh(KITCHEN, teach.ontology), teach)
    assert _triples(annotation.completed) == [("Bread", "isSliced", None), ("Knife", "isPickedUp", None)]
    assert _triples(annotation.future) == [
        ("Tomato", "isSliced", None),                          # slicing first
        ("Mug", "isClean", None),                              # then cleaning
        ("Mug", "simbotIsFilledWithCoffee", None),             # coffee, not water: the rinse's water is replaced
        ("Knife", "parentReceptacles", "CounterTop"),          # placements, in the order the driver touches them
        ("Mug", "parentReceptacles", "CoffeeMachine"),
        ("TomatoSliced", "parentReceptacles", "Plate"),
    ]
    assert annotation.skipped == ("Faucet|-01.00|+01.10|-01.20: isToggled -> False: DANLI has no subgoal predicate for switching on or off",)
    assert annotation.to_dict()["future"][5] == ["TomatoSliced", "parentReceptacles", "Plate"]
    assert annotation.to_dict()["completed"][0] == ["Bread", "isSliced", None]


def test_rules_for_single_changes(teach: DomainSpec) -> None:
    cases = {
        "Potato|+00.00|+00.90|+00.00": ({"simbotIsBoiled": 1, "isCooked": True}, [("Potato", "simbotIsBoiled", None)]),
        "Pot|+00.00|+00.90|+00.00": ({"isFilledWithLiquid": False}, [("Pot", "isEmptied", None)]),
        "HousePlant|+00.00|+00.90|+00.00": ({"isFilledWithLiquid": True}, [("HousePlant", "isFilledWithLiquid", None)]),
        "Egg|+00.00|+00.90|+00.00": ({"isCooked": True, "simbotIsCooked": True}, [("Egg", "isCooked", None)]),
        "Spoon|+00.00|+00.90|+00.00": ({"isPickedUp": True, "simbotLastParentReceptacle": None}, [("Spoon", "isPickedUp", None)]),
        "Mug|+00.00|+00.90|+00.00": ({"isDirty": True}, []),
    }
    for oid, (props, expected) in cases.items():
        found, _ = subgoals_from_changes({oid: props}, {}, (), teach)
        assert _triples(found) == expected, oid


def test_the_receptacle_moves_before_what_goes_into_it(teach: DomainSpec) -> None:
    changes = {f"{TOMATO}|TomatoSliced_2": {"simbotPickedUp": 1, "simbotLastParentReceptacle": PLATE},
               PLATE: {"simbotPickedUp": 1, "simbotLastParentReceptacle": "DiningTable|+01.00|+00.00|+01.00"}}
    actions = (ActionRecord("Pickup", f"{TOMATO}|TomatoSliced_2"), ActionRecord("Place", PLATE),
               ActionRecord("Pickup", PLATE), ActionRecord("Place", "DiningTable|+01.00|+00.00|+01.00"))
    found, _ = subgoals_from_changes(changes, {}, actions, teach)
    assert _triples(found) == [("Plate", "parentReceptacles", "DiningTable"), ("TomatoSliced", "parentReceptacles", "Plate")]


def test_a_slice_never_picked_up_keeps_its_whole_s_place(teach: DomainSpec) -> None:
    counter = "CounterTop|+00.00|+00.95|+00.00"
    changes = {TOMATO: {"simbotPickedUp": 1, "simbotLastParentReceptacle": counter},
               f"{TOMATO}|TomatoSliced_0": {"objectType": "TomatoSliced", "simbotLastParentReceptacle": counter}}
    actions = (ActionRecord("Pickup", TOMATO), ActionRecord("Place", counter), ActionRecord("Slice", TOMATO))
    found, skipped = subgoals_from_changes(changes, {}, actions, teach)
    assert _triples(found) == [("Tomato", "parentReceptacles", "CounterTop"), ("Tomato", "isSliced", None)]
    assert skipped == [f"{TOMATO}|TomatoSliced_0: placement inherited from the whole it was sliced from (the slice is never picked up)"]


def test_completed_subgoals_count_only_what_the_history_touched(teach: DomainSpec) -> None:
    changes = {MUG: {"isDirty": False}, "Cup|+00.00|+00.90|+00.00": {"isFilledWithLiquid": True}}
    found, _ = subgoals_from_changes(changes, {}, (ActionRecord("Pickup", MUG),), teach, only_touched=True)
    assert _triples(found) == [("Mug", "isClean", None)]


def test_a_destination_that_is_no_receptacle_is_skipped_with_the_reason(teach: DomainSpec) -> None:
    found, skipped = subgoals_from_changes({MUG: {"simbotLastParentReceptacle": "Window|+00.00|+01.00|+00.00"}}, {}, (), teach)
    assert found == [] and "destination `Window` is not a receptacle" in skipped[0]


def test_a_sink_destination_is_its_basin_and_a_whole_sliced_later_is_placed_first(teach: DomainSpec) -> None:
    apple, counter = "Apple|+00.20|+00.97|-01.00", "CounterTop|+00.00|+00.90|-01.00"
    future = [{"action_name": "Pickup", "oid": apple}, {"action_name": "Place", "oid": counter},
              {"action_name": "Pickup", "oid": "Knife|-00.50|+01.10|+01.20"}, {"action_name": "Slice", "oid": apple}]
    slices = {f"{apple}|AppleSliced_{n}": {"objectType": "AppleSliced", "simbotPickedUp": 1, "simbotLastParentReceptacle": counter}
              for n in range(2)}
    changes = {"agents": {}, "objects": {**slices, "Mug|-00.20|+00.90|-01.00": {"simbotLastParentReceptacle": "Sink|-01.50|+00.90|-01.00"}}}
    edh = edh_from_dict(room_edh(driver_actions_future=future, state_changes=changes), teach.ontology, "room.json")
    assert [str(s) for s in annotate_edh(edh, teach).future] == [
        "Apple parentReceptacles CounterTop", "Apple isSliced", "Mug parentReceptacles SinkBasin"]
