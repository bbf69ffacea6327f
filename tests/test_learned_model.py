"""The learned subgoal model: a tiny configuration learns a toy mapping; save and load keep predictions;
decoding always yields valid subgoals, and with the cache the sequences of decoding everything again; training
resumes where it stopped."""

from __future__ import annotations

import json
import random
from dataclasses import replace
from pathlib import Path

import pytest

torch = pytest.importorskip("torch")

from danli_plan.domain import DomainSpec
from danli_plan.errors import RunInterrupted
from danli_plan.subgoal import check_subgoal
from danli_plan.subgoal_source import BatchSubgoalPredictor, Horizon, SubgoalPredictor, predict_all
from learned import training
from learned.bart_inference import CachedDecoder, Stack, encode_text
from learned.config import PRESETS
from learned.examples import TextOptions, read_examples
from learned.model import Codec, SubgoalModel, decode
from learned.model_folder import load_folder, save_folder
from learned.predictor import load_predictor
from learned.text_tokenizer import train_tokenizer
from learned.training import TrainRequest, evaluate, train_subgoal_model
from learned.vocabulary import END, SubgoalVocabulary


@pytest.fixture(scope="module")
def trained(toy_data: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("model") / "m"
    train_subgoal_model(TrainRequest((toy_data,), out, PRESETS["tiny"], progress=False, held_out_percent=0))
    return out


def test_tiny_model_learns_the_toy_mapping(trained: Path, toy_data: Path) -> None:
    loaded = load_folder(trained)
    examples = read_examples([toy_data], loaded.domain, loaded.vocabulary, TextOptions())
    codec = Codec(loaded.tokenizer, loaded.vocabulary, loaded.domain, loaded.config, future_only=False)
    scores = evaluate(loaded, codec, examples)
    assert scores.exact_future >= 0.9 and scores.exact_completed >= 0.9 and scores.patient >= 0.9


def test_predictor_implements_the_protocol_and_names_the_subgoals(trained: Path, toy_data: Path) -> None:
    predictor = load_predictor(trained)
    assert isinstance(predictor, SubgoalPredictor)
    instance = json.loads((toy_data / "toy_1_0000.json").read_text())
    prediction = predictor.predict(instance)
    gold = instance["danli_subgoals"]
    assert [[s.patient, s.predicate, s.destination] for s in prediction.future] == gold["future"]
    assert [[s.patient, s.predicate, s.destination] for s in prediction.completed] == gold["completed"]


def test_one_batched_call_predicts_each_instance_to_its_own_horizon_as_one_by_one(trained: Path, toy_data: Path,
                                                                                  tmp_path: Path) -> None:
    from learned.model_folder import ModelOptions

    out = tmp_path / "horizons"
    train_subgoal_model(TrainRequest((toy_data,), out, PRESETS["tiny"], steps=1, progress=False, held_out_percent=0,
                                     init_from=trained, learning_rate=1e-12, options=ModelOptions(horizon_words=True)))
    predictor = load_predictor(out)
    assert isinstance(predictor, BatchSubgoalPredictor)
    instances = [json.loads(p.read_text()) for p in sorted(toy_data.glob("*.json"))[:6]]
    asked = [{**i, "danli_horizon": h.value} for i in instances for h in (Horizon.TASK, Horizon.SEGMENT)]
    assert predictor.text(asked[0]) != predictor.text(asked[1])
    assert predict_all(predictor, asked) == [predictor.predict(i) for i in asked]


def test_save_and_load_give_identical_predictions(trained: Path, toy_data: Path, tmp_path: Path) -> None:
    instances = [json.loads(p.read_text()) for p in sorted(toy_data.glob("*.json"))]
    first = load_predictor(trained)
    save_folder(tmp_path / "copy", first.loaded)
    second = load_predictor(tmp_path / "copy")
    assert first.predict_many(instances) == second.predict_many(instances)
    weights = first.loaded.model.state_dict()
    assert all(torch.equal(weights[k], v) for k, v in second.loaded.model.state_dict().items())


def test_decoding_always_yields_valid_subgoals_of_the_ontology(teach: DomainSpec) -> None:
    vocabulary = SubgoalVocabulary.of(teach)
    rng = random.Random(3)
    words = ["mug", "place", "the", "sink", "coffee", "to", "slice", "bread", "Follower", "pick", "up", "0"]
    texts = [" ".join(rng.choice(words) for _ in range(rng.randrange(1, 40))) for _ in range(12)]
    tokenizer = train_tokenizer(texts, 200)
    for seed, future_only in ((0, False), (1, True), (2, False)):
        torch.manual_seed(seed)
        config = replace(PRESETS["tiny"], vocab_size=tokenizer.get_vocab_size(), max_subgoals=6)
        codec = Codec(tokenizer, vocabulary, teach, config, future_only)
        for completed, future in decode(SubgoalModel(config, vocabulary), codec, texts):
            assert len(completed) + len(future) <= config.max_subgoals
            assert not (future_only and completed)
            for subgoal in (*completed, *future):
                assert check_subgoal(subgoal, teach) == subgoal


def _random_model(teach: DomainSpec, seed: int, future_only: bool, layers: int) -> tuple[SubgoalModel, Codec, list[str]]:
    """A tiny untrained model whose decoding runs to `max_subgoals` ([END] made unlikely), its codec and texts."""
    rng = random.Random(seed)
    words = ["mug", "place", "the", "sink", "coffee", "to", "slice", "bread", "Follower", "pick", "up", "0", "knife"]
    texts = [" ".join(rng.choice(words) for _ in range(rng.randrange(1, 90))) for _ in range(9)]
    tokenizer = train_tokenizer(texts, 200)
    vocabulary = SubgoalVocabulary.of(teach)
    torch.manual_seed(seed)
    config = replace(PRESETS["tiny"], vocab_size=tokenizer.get_vocab_size(), max_subgoals=7, layers=layers)
    model = SubgoalModel(config, vocabulary)
    with torch.no_grad():
        model.predicate.bias[vocabulary.predicates.index(END)] -= 3.0
    return model, Codec(tokenizer, vocabulary, teach, config, future_only), texts


@pytest.mark.parametrize(("seed", "future_only", "layers"), [(0, False, 1), (1, True, 2), (2, False, 2), (3, False, 1)])
def test_cached_decoding_gives_the_sequences_of_decoding_everything_again(teach: DomainSpec, seed: int, future_only: bool,
                                                                        layers: int) -> None:
    model, codec, texts = _random_model(teach, seed, future_only, layers)
    cached = decode(model, codec, texts)
    assert cached == decode(model, codec, texts, cached=False)
    assert cached == [decode(model, codec, [text])[0] for text in texts]
    assert max(len(c) + len(f) for c, f in cached) >= 4


def test_the_lean_encoder_and_cached_decoder_compute_what_transformers_modules_do(teach: DomainSpec) -> None:
    model, codec, texts = _random_model(teach, 4, False, 2)
    model.eval()
    ids = codec.text_ids(texts[0])
    steps = [[codec.bos], [5, 6, codec.sep], [7], [8, 9, 10, codec.sep]]
    with torch.inference_mode():
        expected = model.bart.encoder(input_ids=torch.tensor([ids])).last_hidden_state[0]
        encoded = encode_text(Stack.of(model.bart.encoder), ids)
        flat = torch.tensor([[t for step in steps for t in step]])
        full = model.bart.decoder(input_ids=flat, encoder_hidden_states=expected[None], use_cache=False).last_hidden_state[0]
        decoder = CachedDecoder(Stack.of(model.bart.decoder), encoded)
        fed = [decoder.feed(step) for step in steps]
    assert torch.allclose(encoded, expected, atol=1e-5)
    ends = [sum(len(s) for s in steps[:n + 1]) - 1 for n in range(len(steps))]
    assert all(torch.allclose(hidden, full[end], atol=1e-5) for hidden, end in zip(fed, ends, strict=True))


@pytest.mark.parametrize("class_swap", [0.0, 1.0])
def test_training_interrupted_by_ctrl_c_resumes_to_the_same_weights(toy_data: Path, tmp_path: Path, class_swap: float,
                                                                     monkeypatch: pytest.MonkeyPatch) -> None:
    config = replace(PRESETS["tiny"], steps=24)
    straight = tmp_path / "straight"
    train_subgoal_model(TrainRequest((toy_data,), straight, config, progress=False, class_swap=class_swap))
    calls = []

    def interrupted_loss(*args: object) -> object:
        calls.append(1)
        if len(calls) > 10:
            raise KeyboardInterrupt
        return real_loss(*args)

    real_loss = training.loss
    monkeypatch.setattr(training, "loss", interrupted_loss)
    resumed = tmp_path / "resumed"
    with pytest.raises(RunInterrupted, match=r"interrupted by SIGINT: saved step 10 in .*; run the same command with --resume") as stop:
        train_subgoal_model(TrainRequest((toy_data,), resumed, config, progress=False, class_swap=class_swap))
    assert stop.value.exit_status == 130
    assert load_folder(resumed).training.step == 10
    monkeypatch.setattr(training, "loss", real_loss)
    report = train_subgoal_model(TrainRequest((toy_data,), resumed, config, resume=True, progress=False))
    assert report.steps == 24
    a, b = load_folder(straight).model.state_dict(), load_folder(resumed).model.state_dict()
    assert all(torch.allclose(a[k], b[k], atol=1e-6) for k in a)


def test_ablation_flags_are_kept_with_the_model(toy_data: Path, tmp_path: Path) -> None:
    from learned.model_folder import ModelOptions

    options = ModelOptions(history=False, symbolic_actions=False, future_only=True)
    train_subgoal_model(TrainRequest((toy_data,), tmp_path / "m", PRESETS["tiny"], steps=5, options=options, progress=False))
    predictor = load_predictor(tmp_path / "m")
    instance = json.loads(next(toy_data.glob("*.json")).read_text())
    assert predictor.loaded.options == options
    assert "Follower go for" not in predictor.text(instance) and predictor.predict(instance).completed == ()


def test_fine_tuning_starts_from_the_base_model_and_keeps_its_tokenizer(trained: Path, toy_data: Path, tmp_path: Path) -> None:
    from learned.model_folder import ModelOptions

    out = tmp_path / "tuned"
    untouched = train_subgoal_model(TrainRequest((toy_data,), out, PRESETS["small"], steps=1, progress=False, held_out_percent=0,
                                                 init_from=trained, learning_rate=1e-12, options=ModelOptions(horizon_words=True)))
    base, tuned = load_folder(trained), load_folder(out)
    assert untouched.steps == 1 and tuned.config.learning_rate == 1e-12
    assert tuned.config.d_model == base.config.d_model  # the base's sizes, not the config asked for
    assert tuned.tokenizer.to_str() == base.tokenizer.to_str() and tuned.options.horizon_words
    assert tuned.training.data[0] == f"init {trained}"
    a, b = base.model.state_dict(), tuned.model.state_dict()
    assert all(torch.allclose(a[k], b[k], atol=1e-6) for k in a)
    train_subgoal_model(TrainRequest((toy_data,), tmp_path / "moved", PRESETS["tiny"], steps=3, progress=False,
                                     held_out_percent=0, init_from=trained, learning_rate=1e-2))
    c = load_folder(tmp_path / "moved").model.state_dict()
    assert any(not torch.allclose(a[k], c[k]) for k in a)
