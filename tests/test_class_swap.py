"""The training-time class swap: classes replaced in text and targets alike, by kind, seeded, and where it must not."""

from __future__ import annotations

import json
import random
import re
from pathlib import Path

import pytest

from danli_plan.domain import DomainSpec
from danli_plan.subgoal import Subgoal, check_subgoal
from learned.class_swap import ClassSwap, swap_classes, swappable_classes
from learned.examples import Example
from learned.vocabulary import SubgoalVocabulary

PLACE = "parentReceptacles"
PENCILS = Example(
    "pencils.json",
    "Goal: the whole task. Commander: Put all the pencils on the dining table. Pencil 0 is by the sink. Follower go "
    "for pencil 0, pick up pencil 0, go for dining table 0, place pencil 0 to dining table 0.",
    (Subgoal("Pencil", PLACE, "DiningTable"),),
    (Subgoal("Pencil", PLACE, "DiningTable"), Subgoal("Pencil", "isPickedUp")))


@pytest.fixture(scope="module")
def swap(teach: DomainSpec) -> ClassSwap:
    return ClassSwap.of(teach, SubgoalVocabulary.of(teach))


def test_a_swap_renames_the_classes_in_the_text_and_the_targets_alike(swap: ClassSwap, teach: DomainSpec) -> None:
    for seed in range(10):
        mapping = swap.mapping(PENCILS, random.Random(seed))
        assert set(mapping) == {"Pencil", "DiningTable"}
        out = swap.swapped(PENCILS, mapping)
        assert not re.search(r"pencil|dining table", out.text, re.IGNORECASE)
        new = teach.ontology.classes[mapping["Pencil"]].words
        assert f"{new[0].upper()}{new[1:]} 0 is by the sink" in out.text and "sink" in out.text
        # Putting the old classes back gives the text it came from: every form moved, nothing else.
        back = {b: a for a, b in mapping.items()}
        assert swap.words.replaced(out.text, back, teach) == PENCILS.text
        for subgoal in (*out.completed, *out.future):
            assert check_subgoal(subgoal, teach) == subgoal and swap.vocabulary.knows(subgoal)
            assert teach.ontology.affords(subgoal.patient, "pickupable")
            if subgoal.destination:
                assert subgoal.destination in teach.ontology.classes[subgoal.patient].receptacles
                assert not teach.ontology.affords(subgoal.destination, "pickupable")
        assert out.future[0] == Subgoal(mapping["Pencil"], PLACE, mapping["DiningTable"])
        assert out.future[1] == Subgoal(mapping["Pencil"], "isPickedUp")


def test_a_replacement_is_never_a_class_the_text_already_names(swap: ClassSwap) -> None:
    text = PENCILS.text + " Commander: the newspapers, the desk, the pens and the side table stay where they are."
    example = Example("busy.json", text, PENCILS.completed, PENCILS.future)
    named = swap.words.classes_in(text)
    assert {"Newspaper", "Desk", "Pen", "SideTable", "Sink", "Pencil", "DiningTable"} <= named
    for seed in range(20):
        assert not set(swap.mapping(example, random.Random(seed)).values()) & named


def test_tools_foods_groups_and_unnamed_classes_stay(swap: ClassSwap, teach: DomainSpec) -> None:
    pool = swappable_classes(teach)
    assert not {"Knife", "Mug", "SinkBasin", "Pan", "Toaster", "Bread", "BreadSliced"} & set(pool)
    assert {"Newspaper", "AlarmClock", "RemoteControl", "Pillow", "Bed", "CounterTop"} <= set(pool)
    kitchen = Example("toast.json", "Commander: slice the bread with the knife, rinse the mug.", (),
                      (Subgoal("Bread", "isSliced"), Subgoal("Knife", "isPickedUp"), Subgoal("Mug", "isClean")))
    fruit = Example("fruit.json", "Commander: put the fruit and the pencil on the dining table.", (),
                    (Subgoal("Fruit", PLACE, "DiningTable"), Subgoal("Pencil", PLACE, "DiningTable")))
    unnamed = Example("fork.json", "Commander: put the pencil on the dining table.", (),
                      (Subgoal("Fork", PLACE, "CounterTop"), Subgoal("Pencil", PLACE, "DiningTable")))
    for seed in range(5):
        assert swap.mapping(kitchen, random.Random(seed)) == {}
        assert swap.mapping(fruit, random.Random(seed)) == {}
        assert set(swap.mapping(unnamed, random.Random(seed))) == {"Pencil", "DiningTable"}


def test_the_mixing_is_seeded_and_leaves_the_other_examples_as_they_are(swap: ClassSwap, teach: DomainSpec) -> None:
    examples = [Example(f"e{n}.json", PENCILS.text, PENCILS.completed, PENCILS.future) for n in range(40)]
    assert swap_classes(examples, 0.0, 0, teach, swap.vocabulary) == examples
    everything = swap_classes(examples, 1.0, 0, teach, swap.vocabulary)
    assert all("pencil" not in e.text for e in everything)
    half = swap_classes(examples, 0.5, 3, teach, swap.vocabulary)
    assert half == swap_classes(examples, 0.5, 3, teach, swap.vocabulary)
    kept = [a is b for a, b in zip(half, examples, strict=True)]
    assert 0 < sum(kept) < len(examples)
    assert all(e.source == o.source for e, o in zip(half, examples, strict=True))


def test_training_with_the_swap_records_it(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    pytest.importorskip("torch")
    from cli.main import main
    from tests.helpers.edh_toy import write_toy_episodes

    data = write_toy_episodes(tmp_path / "toy", 8, seed=2)
    assert main(["train", "subgoals", "--data", str(data), "--out", str(tmp_path / "m"), "--config", "tiny", "--steps",
                 "2", "--class-swap", "0.5", "--no-progress"]) == 0
    assert json.loads((tmp_path / "m" / "config.json").read_text())["training"]["class_swap"] == 0.5
    capsys.readouterr()
    with pytest.raises(SystemExit) as stop:
        main(["train", "subgoals", "--data", str(data), "--out", str(tmp_path / "n"), "--class-swap", "1.5"])
    assert stop.value.code == 2
    assert "--class-swap: `1.5`: expected a probability between 0 and 1" in capsys.readouterr().err.splitlines()[-1]
