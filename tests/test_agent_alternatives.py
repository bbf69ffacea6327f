"""The classes a search for a plan's dummy takes (danli_plan.agent.alternatives)."""

from __future__ import annotations

from danli_plan.agent.alternatives import serving
from danli_plan.subgoal import Subgoal


def test_a_tool_of_a_group_of_alternatives_takes_the_groups_other_classes(teach) -> None:
    assert serving(teach, Subgoal("Apple", "isSliced"), "Knife") == {"Knife", "ButterKnife"}
    assert serving(teach, Subgoal("AppleSliced", "parentReceptacles", "Plate"), "Knife") == {"Knife", "ButterKnife"}
    assert serving(teach, Subgoal("Potato", "simbotIsBoiled"), "Pot") == {"Pot", "Bowl"}


def test_the_patient_and_the_destination_are_only_themselves(teach) -> None:
    assert serving(teach, Subgoal("Mug", "isClean"), "Mug") == {"Mug"}
    assert serving(teach, Subgoal("AppleSliced", "parentReceptacles", "Plate"), "Plate") == {"Plate"}
    assert serving(teach, Subgoal("Pot", "isClean"), "Pot") == {"Pot"}


def test_a_subgoal_the_domain_does_not_know_searches_for_the_class_alone(teach) -> None:
    assert serving(teach, Subgoal("Mug", "isNotAPredicate"), "Knife") == {"Knife"}
