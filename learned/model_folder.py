"""A model folder: `config.json` (sizes, options, vocabularies, the ontology's fingerprint, training state),
`tokenizer.json`, `model.safetensors` and, while training, `optimizer.safetensors`. Nothing is pickled.

Every file is written to a temporary name and renamed; `config.json` is written last and names the step the
weight files hold, so a folder interrupted mid-save is detected rather than half-loaded.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import torch
from safetensors import SafetensorError, safe_open
from safetensors.torch import load_file, load_model, save_file, save_model
from tokenizers import Tokenizer

from danli_plan.domain import DomainSpec, load_domain
from danli_plan.errors import SubgoalModelError
from danli_plan.files import atomic_replace, atomic_write, read_json, read_text
from learned.config import ModelConfig
from learned.examples import TextOptions
from learned.model import SubgoalModel
from learned.pretrained import FrozenEncoder, check_pretrained, pretrained_files
from learned.vocabulary import SubgoalVocabulary

FORMAT = "danli-subgoal-model"
VERSION = 1
CONFIG, TOKENIZER, WEIGHTS, OPTIMIZER = "config.json", "tokenizer.json", "model.safetensors", "optimizer.safetensors"
SCRATCH = "scratch"


@dataclass(frozen=True)
class ModelOptions:
    """The paper's ablations, fixed at training time and read back by the predictor."""

    history: bool = True
    symbolic_actions: bool = False
    future_only: bool = False
    horizon_words: bool = False
    """The text starts with the horizon the subgoals reach (learned.examples.Horizon); models before it had none."""
    dialog_first: bool = False
    """The driver's `Text` actions are ignored, so the whole dialog comes before the actions (as in generated
    episodes, which have none) instead of interleaved with them."""

    def text_options(self) -> TextOptions:
        return TextOptions(self.history, self.symbolic_actions, self.horizon_words, self.dialog_first)


@dataclass
class TrainingState:
    """Where training stands: steps done of all, the data it read, held-out figures, the optimizer's groups."""

    step: int = 0
    steps: int = 0
    seed: int = 0
    data: list[str] = field(default_factory=list)
    held_out: dict[str, float] = field(default_factory=dict)
    seconds: float = 0.0
    param_groups: list[dict[str, Any]] = field(default_factory=list)
    class_swap: float = 0.0
    """The share of training examples whose classes were swapped (`learned.class_swap`)."""


@dataclass
class LoadedModel:
    model: SubgoalModel
    tokenizer: Tokenizer
    vocabulary: SubgoalVocabulary
    config: ModelConfig
    options: ModelOptions
    domain: DomainSpec
    training: TrainingState


def save_folder(folder: Path, loaded: LoadedModel, optimizer: torch.optim.Optimizer | None = None) -> None:
    """Write the model (and the optimizer's state with the RNG, to resume) into `folder`."""
    folder.mkdir(parents=True, exist_ok=True)
    step = str(loaded.training.step)
    atomic_replace(folder / WEIGHTS, lambda p: save_model(loaded.model, str(p), metadata={"step": step}))
    if optimizer is not None:
        tensors, groups = _flatten_optimizer(optimizer)
        tensors["torch_rng"] = torch.get_rng_state()
        atomic_replace(folder / OPTIMIZER, lambda p: save_file(tensors, str(p), metadata={"step": step}))
        loaded.training.param_groups = groups
    atomic_write(folder / TOKENIZER, loaded.tokenizer.to_str())
    document = {
        "format": FORMAT, "version": VERSION, "domain": loaded.domain.name,
        "ontology_fingerprint": loaded.vocabulary.fingerprint(), "vocabulary": loaded.vocabulary.to_dict(),
        "model": loaded.config.to_dict(), "options": vars(loaded.options), "training": vars(loaded.training),
    }
    if loaded.config.encoder != SCRATCH:
        document["encoder"] = pretrained_files(str(folder / CONFIG)).to_dict()
    atomic_write(folder / CONFIG, json.dumps(document, indent=1) + "\n")


def load_folder(folder: Path, domain: DomainSpec | None = None) -> LoadedModel:
    """Read a model folder for the given domain (the one it names by default); a SubgoalModelError naming the
    file and what is wrong when it is missing, incomplete or made for another ontology."""
    document = _read_config(folder)
    where = str(folder / CONFIG)
    domain = domain or load_domain(str(document.get("domain", "teach")))
    vocabulary = SubgoalVocabulary.of(domain)
    stored = document.get("ontology_fingerprint")
    if stored != vocabulary.fingerprint():
        counts = {k: len(v) for k, v in document.get("vocabulary", {}).items() if k != "with_destination"}
        raise SubgoalModelError(f"{where}: ontology_fingerprint: the model was trained on another ontology "
                                f"({counts or 'no vocabulary'}) than domain `{domain.name}` has "
                                f"({len(vocabulary.predicates)} predicates, {len(vocabulary.patients)} patients, "
                                f"{len(vocabulary.destinations)} destinations); retrain it with `danli train subgoals`")
    config = ModelConfig.from_dict(dict(document.get("model", {})), where)
    try:
        options = ModelOptions(**document.get("options", {}))
        training = TrainingState(**document.get("training", {}))
    except TypeError as error:
        raise SubgoalModelError(f"{where}: options or training: {error}") from None
    if not (folder / TOKENIZER).is_file():
        raise SubgoalModelError(f"{folder / TOKENIZER}: missing; a model folder holds config.json, tokenizer.json "
                                f"and model.safetensors")
    text = read_text(folder / TOKENIZER, SubgoalModelError, "tokenizer")
    try:
        tokenizer = Tokenizer.from_str(text)
    except Exception as error:  # noqa: BLE001 (tokenizers raises a bare Exception on a malformed file)
        raise SubgoalModelError(f"{folder / TOKENIZER}: not a tokenizer file ({str(error)[:80]})") from None
    frozen = None if config.encoder == SCRATCH else FrozenEncoder(check_pretrained(document.get("encoder"), where))
    model = SubgoalModel(config, vocabulary, frozen)
    _load_weights(model, folder / WEIGHTS, training.step)
    return LoadedModel(model, tokenizer, vocabulary, config, options, domain, training)


def load_optimizer(folder: Path, optimizer: torch.optim.Optimizer, training: TrainingState) -> None:
    """Restore the optimizer's state and the RNG saved with the weights of the same step."""
    path = folder / OPTIMIZER
    try:
        tensors = load_file(str(path))
        step = _metadata(path).get("step")
    except (OSError, SafetensorError) as error:
        raise SubgoalModelError(f"{path}: cannot resume from it ({str(error)[:80]}); train again without --resume") from None
    if step != str(training.step):
        raise SubgoalModelError(f"{path}: holds step {step} but config.json says step {training.step}; train again without --resume")
    rng = tensors.pop("torch_rng")
    state: dict[int, dict[str, torch.Tensor]] = {}
    for name, tensor in tensors.items():
        index, key = name.split(".", 1)
        state.setdefault(int(index), {})[key] = tensor
    optimizer.load_state_dict({"state": state, "param_groups": training.param_groups})
    torch.set_rng_state(rng)


def _flatten_optimizer(optimizer: torch.optim.Optimizer) -> tuple[dict[str, torch.Tensor], list[dict[str, Any]]]:
    saved = optimizer.state_dict()
    tensors = {f"{index}.{key}": value.detach().clone() for index, entry in saved["state"].items()
               for key, value in entry.items() if isinstance(value, torch.Tensor)}
    return tensors, saved["param_groups"]


def _read_config(folder: Path) -> dict[str, Any]:
    path = folder / CONFIG
    if not folder.is_dir():
        raise SubgoalModelError(f"{folder}: no such model folder; train one with `danli train subgoals --data DIR --out {folder}`")
    if not path.exists():
        raise SubgoalModelError(f"{path}: missing; {folder} is not a subgoal-model folder (train one with "
                                f"`danli train subgoals`)")
    document = read_json(path, SubgoalModelError, "model configuration")
    if not isinstance(document, dict) or document.get("format") != FORMAT:
        found = document.get("format") if isinstance(document, dict) else type(document).__name__
        raise SubgoalModelError(f"{path}: format: expected `{FORMAT}`, found {found!r}; not a subgoal-model folder")
    if document.get("version") != VERSION:
        raise SubgoalModelError(f"{path}: version: expected {VERSION}, found {document.get('version')!r}; "
                                f"retrain the model with this version of danli")
    return document


def _load_weights(model: SubgoalModel, path: Path, step: int) -> None:
    if not path.is_file():
        raise SubgoalModelError(f"{path}: missing; a model folder holds config.json, tokenizer.json and model.safetensors")
    try:
        _metadata(path)
    except (OSError, SafetensorError) as error:
        raise SubgoalModelError(f"{path}: not a complete safetensors file ({str(error).splitlines()[0][:80]}); the "
                                f"file is truncated or damaged: copy it again or retrain the model") from None
    try:
        missing, unexpected = load_model(model, str(path), strict=False)
    except (OSError, SafetensorError, RuntimeError) as error:
        raise SubgoalModelError(f"{path}: does not fit the model in config.json ({str(error).splitlines()[0][:120]})") from None
    if missing or unexpected:
        names = sorted(missing or unexpected)
        raise SubgoalModelError(f"{path}: {'missing' if missing else 'unexpected'} tensor `{names[0]}`; the weights "
                                f"do not belong to the model in config.json")
    saved = _metadata(path).get("step")
    if saved != str(step):
        raise SubgoalModelError(f"{path}: holds step {saved} but config.json says step {step}; the "
                                f"save was interrupted: resume training with --resume")


def _metadata(path: Path) -> dict[str, str]:
    with safe_open(str(path), framework="pt") as handle:
        return dict(handle.metadata() or {})


