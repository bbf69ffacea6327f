"""Verbalisation: class names, actions and subgoals to words and back; the dialog and history as one text."""

from __future__ import annotations

import pytest

from danli_plan.domain import DomainSpec
from danli_plan.errors import InstanceTextError, SubgoalError
from danli_plan.subgoal import Subgoal
from danli_plan.verbalise import (
    ActionClause,
    action_clauses,
    clause_text,
    instance_text,
    lexicon,
    object_class,
    parse_clause_text,
    parse_subgoal_text,
    subgoal_text,
)


def act(name: str, oid: str | None = None) -> dict[str, object]:
    return {"action_name": name, "oid": oid, "x": 0.5 if oid else None, "y": 0.5 if oid else None}


def test_every_name_round_trips_through_its_words(teach: DomainSpec) -> None:
    lex = lexicon(teach)
    names = [*teach.ontology.classes, *teach.ontology.semantic_classes, *teach.special_patients]
    assert {lex.symbol(lex.words(name)) for name in names} == set(names)
    assert lex.words("CoffeeMachine") == "coffee machine" and lex.symbol("Coffee  Machine") == "CoffeeMachine"
    assert lex.words("PlateOfToast") == "plate of toast"
    assert lex.symbol(lex.words("SinkBasin_0")) == "SinkBasin_0"


def test_subgoal_texts_read_as_danli_wrote_them_and_parse_back(teach: DomainSpec) -> None:
    assert subgoal_text(Subgoal("Cup", "isPickedUp"), teach) == "get cup"
    assert subgoal_text(Subgoal("Mug", "isClean"), teach) == "rinse mug"
    assert subgoal_text(Subgoal("Toast", "parentReceptacles", "Plate"), teach) == "place toast to plate"
    samples = [Subgoal(p, pred) for p in ("Mug", "Tableware", "Potato", "BreadSliced") for pred in teach.predicates
               if not teach.predicates[pred].destination and not teach.predicates[pred].recovery_only]
    samples += [Subgoal("BowlOfAppleSlices", "parentReceptacles", "DiningTable"), Subgoal("SinkBasin_0", "isClear"),
                Subgoal("TomatoSliced", "parentReceptacles", "Plate"), Subgoal("Coffee", "parentReceptacles", "Tables")]
    for subgoal in samples:
        assert parse_subgoal_text(subgoal_text(subgoal, teach), teach) == subgoal


def test_unreadable_subgoal_text_names_the_words(teach: DomainSpec) -> None:
    with pytest.raises(SubgoalError, match=r"coffe machine.*did you mean `coffee machine`"):
        parse_subgoal_text("place mug to coffe machine", teach)
    with pytest.raises(SubgoalError, match="expected a verb"):
        parse_subgoal_text("juggle mug", teach)
    with pytest.raises(SubgoalError, match="did you mean `mug`"):
        parse_subgoal_text("rinse mugg", teach)


def test_actions_get_per_class_numbers_in_order_of_first_mention(teach: DomainSpec) -> None:
    history = [act("Forward"), act("Pickup", "Mug_3"), act("Turn Left"), act("Place", "SinkBasin_1"),
               act("ToggleOn", "Faucet_0"), act("Pickup", "Mug_3"), act("Pour", "SinkBasin_1"), act("Pickup", "Mug_1")]
    texts = [clause_text(c, teach) for c in action_clauses(history, teach)]
    assert texts == ["go for mug 0", "pick up mug 0", "go for sink basin 0", "place mug 0 to sink basin 0",
                     "toggle on faucet 0", "pick up mug 0", "pour mug 0 to sink basin 0", "pick up mug 1"]
    assert [parse_clause_text(t, teach) for t in texts[:4]] == [
        ActionClause("Goto", "Mug_0"), ActionClause("Pickup", "Mug_0"), ActionClause("Goto", "SinkBasin_0"),
        ActionClause("Place", "Mug_0", "SinkBasin_0")]
    assert clause_text(ActionClause("Place", "Mug_0", "SinkBasin_0"), teach, symbolic=True) == "Place Mug_0 SinkBasin_0"


def test_ai2thor_object_ids_name_their_class(teach: DomainSpec) -> None:
    classes = teach.ontology.classes
    assert object_class("Mug|+01.20|+00.90|-02.10", classes) == "Mug"
    assert object_class("Bread|-03.22|+00.90|-03.34|BreadSliced_6", classes) == "BreadSliced"
    assert object_class("Sink|-01.99|+01.14|-00.98|SinkBasin", classes) == "SinkBasin"


def test_instance_text_interleaves_dialog_and_actions_by_the_drivers_turns(teach: DomainSpec) -> None:
    instance = {
        "dialog_history": [["Driver", "what should i do"], ["Commander", "rinse the mug"], ["Commander", "then make coffee"],
                           ["Driver", "done"], ["Commander", "thanks"]],
        "driver_action_history": [act("Text"), act("Forward"), act("Pickup", "Mug_2"), act("Place", "Sink_0"),
                                  act("Text"), act("Pickup", "Mug_2")],
    }
    assert instance_text(instance, teach) == (
        "Follower: What should i do? Commander: Rinse the mug. Then make coffee. Follower go for mug 0, pick up mug 0, "
        "place mug 0 to sink 0. Follower: Done. Commander: Thanks. Follower pick up mug 0.")
    assert instance_text(instance, teach, history=False) == (
        "Follower: What should i do? Commander: Rinse the mug. Then make coffee. Follower: Done. Commander: Thanks.")
    assert "Pickup Mug_0, Place Mug_0 Sink_0" in instance_text(instance, teach, symbolic_actions=True)


def test_without_text_actions_the_dialog_comes_first(teach: DomainSpec) -> None:
    instance = {"dialog_history": [["Commander", "get the apple"]], "driver_action_history": [act("Pickup", "Apple_0")]}
    assert instance_text(instance, teach) == "Commander: Get the apple. Follower pick up apple 0."


def test_an_instance_without_dialog_is_one_clear_error(teach: DomainSpec) -> None:
    with pytest.raises(InstanceTextError, match=r"ep.json: dialog_history: expected a non-empty list"):
        instance_text({"dialog_history": [], "driver_action_history": []}, teach, where="ep.json")
    with pytest.raises(InstanceTextError, match=r"dialog_history\[0\]: expected \[speaker, utterance\]"):
        instance_text({"dialog_history": ["hello"]}, teach)
