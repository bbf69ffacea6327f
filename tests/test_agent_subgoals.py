"""Subgoal sources (oracle, rules, learned), the rule-based dialog reader, and subgoal coreference."""

from __future__ import annotations

import difflib
import json
import random
import shutil
from pathlib import Path

import pytest

from danli_plan.agent.coreference import Coreference
from danli_plan.agent.dialog_rules import DialogRules
from danli_plan.agent.memory import WorldMemory
from danli_plan.agent.subgoals import (
    SOURCES,
    OracleSubgoals,
    SubgoalSourceError,
    make_subgoal_source,
)
from danli_plan.domain import find_domain, load_domain
from danli_plan.errors import OntologyError
from danli_plan.subgoal import Subgoal
from danli_plan.world import Instance


def _said(*lines: str) -> dict:
    return {"dialog_history": [["Driver", "hi what should i do"], *(["Commander", line] for line in lines)]}


def test_oracle_reads_the_gold_subgoals_and_names_a_bad_entry() -> None:
    episode = {"instance_id": "e1", "danli_subgoals": {"completed": [["Bread", "isSliced", None]],
                                                         "future": [["BreadSliced", "parentReceptacles", "Plate"]]}}
    prediction = OracleSubgoals().predict(episode)
    assert prediction.completed == (Subgoal("Bread", "isSliced"),)
    assert prediction.future == (Subgoal("BreadSliced", "parentReceptacles", "Plate"),)
    with pytest.raises(SubgoalSourceError, match=r"e1: danli_subgoals.future\[0\]: expected \[patient, predicate"):
        OracleSubgoals().predict({"instance_id": "e1", "danli_subgoals": {"future": [["Mug"]]}})


def test_registry_knows_the_sources_and_learned_needs_a_model() -> None:
    assert SOURCES.names() == ("oracle", "rules", "learned", "next-steps", "next-steps-learned", "next-steps-combined")
    assert isinstance(make_subgoal_source("rules"), DialogRules)
    with pytest.raises(SubgoalSourceError, match=r"unknown subgoal source `rule`.*did you mean `rules`"):
        make_subgoal_source("rule")
    with pytest.raises(SubgoalSourceError, match="needs a trained model: add --model DIR"):
        make_subgoal_source("learned")
    for name in ("next-steps-learned", "next-steps-combined"):
        with pytest.raises(SubgoalSourceError, match=f"subgoal source `{name}` needs a trained model: add --model DIR"):
            make_subgoal_source(name)


@pytest.mark.parametrize(("lines", "expected"), [
    (("please make coffee",), ["Mug simbotIsFilledWithCoffee"]),
    (("the plant needs some water",), ["HousePlant isFilledWithLiquid"]),
    (("can you boil a potatoe for me?",), ["Potato simbotIsBoiled"]),
    (("make a plate of toast", "rinse the plate"),
     ["BreadSliced isCooked", "Plate isClean", "BreadSliced parentReceptacles Plate"]),
    (("cook two slices of potato and serve in a bowl",),
     ["PotatoSliced isCooked", "PotatoSliced isCooked", "PotatoSliced parentReceptacles Bowl", "PotatoSliced parentReceptacles Bowl"]),
    (("put all the forks in one drawer",), ["Fork parentReceptacles Drawer"] * 3),
    (("clean all the mugs",), ["Mug isClean"] * 3),
    (("prepare breakfast", "make coffee in the mug", "then put the mug on the dining table"),
     ["Mug simbotIsFilledWithCoffee", "Mug parentReceptacles DiningTable"]),
])
def test_rules_read_the_task_from_the_dialog(lines: tuple[str, ...], expected: list[str]) -> None:
    assert [str(s) for s in DialogRules().predict(_said(*lines)).future] == expected


def test_rules_never_read_gold_subgoals_or_the_task() -> None:
    episode = {**_said("hello"), "task": {"name": "Coffee"}, "danli_subgoals": {"future": [["Mug", "isClean", None]]}}
    assert DialogRules().predict(episode).future == ()


def test_a_typo_is_mended_to_the_object_word_difflib_finds_closest_and_read_as_it() -> None:
    rules = DialogRules()
    rng = random.Random(5)
    letters = "abcdefghijklmnopqrstuvwxyz'"
    for word in sorted(rules.single):
        for _ in range(5):
            at, typo = rng.randrange(len(word)), rng.choice(letters)
            for misspelt in (word[:at] + typo + word[at + 1:], word[:at] + typo + word[at:], word[:at] + word[at + 1:]):
                closest = difflib.get_close_matches(misspelt, rules.single, n=1, cutoff=0.84)
                mended = closest[0] if closest and len(misspelt) >= 5 and misspelt not in rules.single else misspelt
                assert rules._clean(misspelt) == f" {mended} "
    assert [str(s) for s in rules.predict(_said("please make a sandwich", "with a tomatoe")).future][-1] == \
        "TomatoSliced parentReceptacles Plate"


def test_coreference_binds_later_mentions_to_the_instances_earlier_subgoals_achieved(teach) -> None:
    memory = WorldMemory()
    for ident, cls, parents in (("Plate_1", "Plate", ("SinkBasin_0",)), ("Plate_2", "Plate", ()), ("BreadSliced_3", "BreadSliced", ("Toaster_0",)),
                                ("Mug_0", "Mug", ()), ("Mug_1", "Mug", ())):
        memory.instances[ident] = Instance(ident, cls, parents=parents)
    coref = Coreference(teach)
    coref.record(Subgoal("BreadSliced", "isCooked"), frozenset({"BreadSliced_3"}), memory)
    coref.record(Subgoal("Plate", "isClean"), frozenset({"Plate_1"}), memory)
    assert coref.bind(Subgoal("BreadSliced", "parentReceptacles", "Plate"), memory) == Subgoal("BreadSliced_3", "parentReceptacles", "Plate_1")
    assert coref.bind(Subgoal("BreadSliced", "parentReceptacles", "Plate"), memory).patient == "Toast", "each instance serves once; then any toast"
    coref.record(Subgoal("Mug", "isClean"), frozenset({"Mug_0"}), memory)
    assert coref.bind(Subgoal("Mug", "isClean"), memory) == Subgoal("Mug", "isClean"), "the same predicate again means another one"
    assert coref.bind(Subgoal("Mug", "simbotIsFilledWithCoffee"), memory).patient == "Mug_0"


def test_a_source_of_ones_own_is_named_as_a_class_path(tmp_path, monkeypatch: pytest.MonkeyPatch) -> None:
    (tmp_path / "my_source.py").write_text(
        "from danli_plan.subgoal_source import SubgoalPrediction\n"
        "class Fixed:\n"
        "    def __init__(self, model):\n        self.model = model\n"
        "    def predict(self, instance):\n        return SubgoalPrediction((), ())\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    source = make_subgoal_source("my_source:Fixed", tmp_path)
    assert source.predict({}).future == () and source.model == tmp_path
    with pytest.raises(SubgoalSourceError, match=r"subgoal source `my_source:Fxed`: module `my_source` has no `Fxed` \(did you mean `Fixed`\?\)"):
        make_subgoal_source("my_source:Fxed")


def test_the_landmarks_of_a_location_and_the_tools_alone_name_no_step() -> None:
    rules = DialogRules()
    for said in ("there is a mug on the counter near the plant", "check the cabinet above the toaster",
                 "the tomato is by the coffee maker", "use the coffee maker", "using a toaster", "go to the coffee machine"):
        assert rules.read([said]) == [], said
    assert rules.read(["put the mug in the coffee machine"]) == [Subgoal("Mug", "simbotIsFilledWithCoffee")]
    assert rules.read(["put the mug on the counter"]) == [Subgoal("Mug", "parentReceptacles", "CounterTop")]
    assert Subgoal("BreadSliced", "isCooked") in rules.read(["put the bread in the toaster"])


def test_the_places_the_commander_says_are_read_with_the_answers_to_the_driver_s_questions() -> None:
    turns = [("Driver", "where can i find a plate?"), ("Commander", "in the top cabinet above the microwave"),
             ("Commander", "the bread is in the fridge right of the bin"), ("Driver", "and the knife?"),
             ("Commander", "oops, on the counter"), ("Commander", "put the mug in the sink"),
             ("Commander", "there is a bowl on the table near the plant")]
    assert DialogRules().places(turns) == {"Plate": "Cabinet", "Bread": "Fridge", "Knife": "CounterTop", "Bowl": "Tables"}


def test_what_a_step_cuts_cooks_or_rinses_is_the_food_or_dish_it_names_not_the_tool() -> None:
    steps = DialogRules().read(["we need to make breakfast", "grab a knife and slice a lettuce", "use the sink to rinse the mug",
                                "cook the potato slice in the pan", "put the potato slice on the plate"])
    assert steps == [Subgoal("Lettuce", "isSliced"), Subgoal("Mug", "isClean"), Subgoal("PotatoSliced", "isCooked"),
                     Subgoal("PotatoSliced", "parentReceptacles", "Plate")]


def test_the_commander_s_words_come_from_the_domain_folder_and_a_word_for_no_class_is_an_error(tmp_path: Path) -> None:
    assert DialogRules().words["cupboard"] == "Cabinet"
    folder = tmp_path / "teach"
    shutil.copytree(find_domain("teach"), folder)
    (folder / "dialog_words.json").write_text(json.dumps({"synonyms": {"cooker": "Oven"}}))
    with pytest.raises(OntologyError, match=r"dialog_words\.json: synonyms\.cooker: 'Oven' is neither a class"):
        DialogRules(load_domain(folder))
