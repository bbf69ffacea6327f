"""The copy bonus: the classes a text names (by their words, plurals and the commander's words), a bonus that
starts as a no-op (so fine-tuning an old model starts from its predictions), old folders load and predict as
before, and a tiny training with the bonus saves, loads and moves it."""

from __future__ import annotations

import json
import shutil
from dataclasses import replace
from pathlib import Path

import pytest

torch = pytest.importorskip("torch")

from danli_plan.domain import DomainSpec
from learned.config import PRESETS
from learned.mentions import Mentions
from learned.model import Codec, SubgoalModel, decode
from learned.model_folder import CONFIG, load_folder
from learned.predictor import load_predictor
from learned.text_tokenizer import train_tokenizer
from learned.training import TrainRequest, train_subgoal_model
from learned.vocabulary import SubgoalVocabulary

TEXTS = ["Commander: put the two Newspapers onto the counter. Driver: ok", "Commander: rinse the mug please",
         "Commander: hello. Driver: what should I do today?"]


@pytest.fixture(scope="module")
def old_model(toy_data: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A tiny model trained without the bonus, its config.json as models before the bonus wrote it."""
    out = tmp_path_factory.mktemp("old") / "m"
    train_subgoal_model(TrainRequest((toy_data,), out, replace(PRESETS["tiny"], steps=60), progress=False, held_out_percent=0))
    document = json.loads((out / CONFIG).read_text())
    del document["model"]["copy"]
    (out / CONFIG).write_text(json.dumps(document))
    return out


def test_a_text_names_the_classes_of_its_words_plurals_and_the_commanders_words(teach: DomainSpec) -> None:
    vocabulary = SubgoalVocabulary.of(teach)
    mentions = Mentions.of(teach, vocabulary)
    assert [mentions.named(t) for t in TEXTS] == [{"Newspaper", "CounterTop"}, {"Mug"}, set()]
    patients, destinations = mentions.vectors(TEXTS)
    assert {vocabulary.patients[k] for k in patients[0].nonzero().flatten().tolist()} == {"Newspaper", "CounterTop"}
    assert {vocabulary.destinations[k] for k in destinations[0].nonzero().flatten().tolist()} == {"CounterTop"}
    assert {vocabulary.destinations[k] for k in destinations[1].nonzero().flatten().tolist()} == {"Mug"}  # a receptacle too
    assert patients[2].sum() == 0 and destinations[2].sum() == 0


def _models(teach: DomainSpec) -> tuple[SubgoalModel, Codec, SubgoalModel, Codec]:
    """A tiny random model without the bonus and the same weights with it, each with its codec."""
    tokenizer = train_tokenizer(TEXTS, 200)
    vocabulary = SubgoalVocabulary.of(teach)
    config = replace(PRESETS["tiny"], vocab_size=tokenizer.get_vocab_size(), max_subgoals=5)
    torch.manual_seed(0)
    plain = SubgoalModel(config, vocabulary)
    copying = SubgoalModel(replace(config, copy=True), vocabulary)
    missing, _ = copying.load_state_dict(plain.state_dict(), strict=False)
    assert sorted(missing) == ["copy_gate.bias", "copy_gate.weight"]
    return (plain, Codec(tokenizer, vocabulary, teach, config, False), copying,
            Codec(tokenizer, vocabulary, teach, copying.config, False))


def test_the_bonus_starts_as_a_no_op_and_then_raises_the_named_classes(teach: DomainSpec) -> None:
    plain, plain_codec, copying, codec = _models(teach)
    assert decode(copying, codec, TEXTS) == decode(plain, plain_codec, TEXTS)
    assert decode(copying, codec, TEXTS, cached=False) == decode(plain, plain_codec, TEXTS, cached=False)
    with torch.no_grad():
        copying.copy_gate.bias.fill_(100.0)
    for completed, future in decode(copying, codec, TEXTS[:1]):
        assert {s.patient for s in (*completed, *future)} <= {"Newspaper", "CounterTop"}
    assert decode(copying, codec, TEXTS[2:]) == decode(plain, plain_codec, TEXTS[2:])


def test_an_old_folder_without_the_bonus_loads_and_predicts_as_before(old_model: Path, toy_data: Path, tmp_path: Path) -> None:
    loaded = load_folder(old_model)
    assert not loaded.config.copy and not hasattr(loaded.model, "copy_gate")
    written = tmp_path / "written"
    shutil.copytree(old_model, written)
    document = json.loads((written / CONFIG).read_text())
    document["model"]["copy"] = False
    (written / CONFIG).write_text(json.dumps(document))
    instances = [json.loads(f.read_text()) for f in sorted(toy_data.glob("*.json"))[:8]]
    assert load_predictor(old_model).predict_many(instances) == load_predictor(written).predict_many(instances)


def test_fine_tuning_an_old_model_with_the_bonus_starts_from_its_predictions_and_trains_the_gate(
        old_model: Path, toy_data: Path, tmp_path: Path) -> None:
    texts = [load_predictor(old_model).text(json.loads(f.read_text())) for f in sorted(toy_data.glob("*.json"))[:8]]
    base = load_folder(old_model)
    base_codec = Codec(base.tokenizer, base.vocabulary, base.domain, base.config, False)
    train_subgoal_model(TrainRequest((toy_data,), tmp_path / "still", PRESETS["tiny"], steps=1, progress=False,
                                     held_out_percent=0, init_from=old_model, learning_rate=1e-12, copy=True))
    still = load_folder(tmp_path / "still")
    assert still.config.copy and json.loads((tmp_path / "still" / CONFIG).read_text())["model"]["copy"]
    still_codec = Codec(still.tokenizer, still.vocabulary, still.domain, still.config, False)
    assert decode(still.model, still_codec, texts) == decode(base.model, base_codec, texts)
    train_subgoal_model(TrainRequest((toy_data,), tmp_path / "moved", PRESETS["tiny"], steps=20, progress=False,
                                     held_out_percent=0, init_from=old_model, learning_rate=1e-2, copy=True))
    moved = load_folder(tmp_path / "moved")
    assert moved.model.copy_gate.weight.abs().sum() > 0


def test_a_model_trained_from_scratch_with_the_bonus_learns_the_toy_mapping(toy_data: Path, tmp_path: Path) -> None:
    out = tmp_path / "m"
    train_subgoal_model(TrainRequest((toy_data,), out, PRESETS["tiny"], progress=False, held_out_percent=0, copy=True))
    instance = json.loads((toy_data / "toy_1_0000.json").read_text())
    prediction = load_predictor(out).predict(instance)
    assert [[s.patient, s.predicate, s.destination] for s in prediction.future] == instance["danli_subgoals"]["future"]
