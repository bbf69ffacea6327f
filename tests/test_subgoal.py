"""Subgoal parsing and checking against the teach domain."""

from __future__ import annotations

import pytest

from danli_plan.errors import SubgoalError
from danli_plan.subgoal import Subgoal, check_subgoal, parse_subgoal


@pytest.mark.parametrize("text, expected", [
    ("Mug isClean", Subgoal("Mug", "isClean")),
    ("BreadSliced parentReceptacles Plate", Subgoal("BreadSliced", "parentReceptacles", "Plate")),
    ("(BreadSliced, parentReceptacles, Plate)", Subgoal("BreadSliced", "parentReceptacles", "Plate")),
    ("(Mug, isClean, None)", Subgoal("Mug", "isClean")),
])
def test_forms(text: str, expected: Subgoal) -> None:
    assert parse_subgoal(text) == [expected]


def test_count_repeats() -> None:
    assert parse_subgoal("2 BreadSliced isCooked") == [Subgoal("BreadSliced", "isCooked")] * 2


def test_wrong_word_count() -> None:
    with pytest.raises(SubgoalError, match="expected `Patient predicate"):
        parse_subgoal("Mug")


def test_every_reference_predicate_is_known(teach) -> None:
    for predicate in ("isCooked", "isClean", "isPickedUp", "isFilledWithLiquid", "isEmptied", "isSliced",
                      "simbotIsBoiled", "simbotIsFilledWithCoffee", "isClear"):
        assert check_subgoal(Subgoal("Mug", predicate), teach).predicate == predicate
    assert check_subgoal(Subgoal("Apple", "parentReceptacles", "Plate"), teach).destination == "Plate"


def test_alias_is_canonicalised(teach) -> None:
    assert check_subgoal(Subgoal("Mug", "isFilledWithCoffee"), teach).predicate == "simbotIsFilledWithCoffee"


def test_unknown_predicate_hint(teach) -> None:
    with pytest.raises(SubgoalError, match=r"unknown predicate `isCookd`.*did you mean `isCooked`"):
        check_subgoal(Subgoal("Potato", "isCookd"), teach)


def test_destination_on_unary_predicate(teach) -> None:
    with pytest.raises(SubgoalError, match="`isClean` takes no destination, found `Sink`"):
        check_subgoal(Subgoal("Mug", "isClean", "Sink"), teach)


def test_missing_destination(teach) -> None:
    with pytest.raises(SubgoalError, match="`parentReceptacles` needs a destination"):
        check_subgoal(Subgoal("Mug", "parentReceptacles"), teach)


def test_destination_must_be_a_receptacle(teach) -> None:
    with pytest.raises(SubgoalError, match="destination `Apple` is not a receptacle"):
        check_subgoal(Subgoal("Mug", "parentReceptacles", "Apple"), teach)


def test_semantic_special_and_instance_patients(teach) -> None:
    check_subgoal(Subgoal("Tableware", "isClean"), teach)
    check_subgoal(Subgoal("Sandwich", "parentReceptacles", "DiningTable"), teach)
    check_subgoal(Subgoal("SinkBasin_0", "isClear"), teach)
    check_subgoal(Subgoal("Apple", "parentReceptacles", "Tables"), teach)
    with pytest.raises(SubgoalError, match=r"unknown patient `Sandwhich`.*did you mean `Sandwich`"):
        check_subgoal(Subgoal("Sandwhich", "isClean"), teach)
