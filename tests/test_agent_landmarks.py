"""The dialog's landmarks (danli_plan.agent.landmarks): where an utterance says an object is, for that object's
class only; an answer to the other speaker's question is about the object asked for; an instruction names none."""

from __future__ import annotations

from typing import Any

from danli_plan.agent.landmarks import dialog_landmarks, landmarks_for, prior_for, whereabouts
from danli_plan.agent.location_prior import LocationPrior


def test_a_place_is_a_landmark_for_the_object_named_with_it_only(teach: Any) -> None:
    dialog = [("Commander", "there's a knife in the drawer"), ("Commander", "oh and make toast in the toaster"),
              ("Commander", "the plates are in the cabinet near the fridge")]
    landmarks = dialog_landmarks(dialog, teach.ontology)
    assert landmarks == {"Knife": ("Drawer",), "Plate": ("Cabinet", "Fridge")}
    assert landmarks_for(whereabouts(landmarks), {"Knife", "Plate"}) == ("Drawer", "Cabinet", "Fridge")
    assert landmarks_for(whereabouts(landmarks), {"Mug"}) == ()


def test_an_answer_is_about_the_object_the_other_speaker_asked_for(teach: Any) -> None:
    dialog = [("Driver", "where is the bowl?"), ("Commander", "on the dining table"), ("Commander", "check the sink too")]
    assert dialog_landmarks(dialog, teach.ontology) == {"Bowl": ("DiningTable",)}


def test_an_instruction_says_where_an_object_goes_not_where_it_is(teach: Any) -> None:
    dialog = [("Commander", "put the bread slice on the plate"), ("Commander", "cook the potato in the microwave"),
              ("Commander", "all the candles should go on the dining table")]
    assert dialog_landmarks(dialog, teach.ontology) == {}


def test_the_whereabouts_join_the_dialogs_places_and_the_priors_chances(teach: Any) -> None:
    prior = LocationPrior({"Knife": {"Drawer": 3, "CounterTop": 1}, "ButterKnife": {"Drawer": 1, "CounterTop": 3}}, smoothing=0)
    found = whereabouts({"Knife": ("Cabinet",)}, prior)
    assert found["Knife"].named == ("Cabinet",) and found["Knife"].prior == {"CounterTop": 0.25, "Drawer": 0.75}
    assert prior_for(found, {"Knife", "ButterKnife"}) == {"CounterTop": 0.5, "Drawer": 0.5}
    assert prior_for(found, {"Mug"}) == {}
