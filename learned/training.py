"""Training the subgoal model: tokenizer, teacher-forced steps, held-out checks, resumable checkpoints.

Batches are drawn from a per-epoch shuffle seeded by (seed, epoch) and grouped by text length, and the class swap
(`learned.class_swap`) is drawn afresh for each epoch from the same seed, so step k reads the same examples however
often training was interrupted; the optimizer's state and the RNG are saved with the weights. Ctrl-C saves a
checkpoint before it stops.
"""

from __future__ import annotations

import logging
import math
import random
import time
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path

import torch
from tokenizers import Tokenizer

from danli_plan.domain import DomainSpec, load_domain
from danli_plan.errors import InstanceTextError, SubgoalModelError
from danli_plan.jobs import interrupted, termination_as_interrupt
from danli_plan.progress_bar import ProgressBar
from danli_plan.verbalise import PREDICATE_WORDS, lexicon
from learned.class_swap import swap_classes
from learned.config import ModelConfig
from learned.evaluation import SubgoalScores, score
from learned.examples import Example, read_examples, split_held_out
from learned.model import Codec, SubgoalModel, decode, loss, pad_rows
from learned.model_folder import (
    CONFIG,
    SCRATCH,
    LoadedModel,
    ModelOptions,
    TrainingState,
    load_folder,
    load_optimizer,
    save_folder,
)
from learned.pretrained import (
    MINILM,
    FrozenEncoder,
    pretrained_files,
    pretrained_tokenizer,
)
from learned.text_tokenizer import train_tokenizer
from learned.vocabulary import SubgoalVocabulary

log = logging.getLogger(__name__)
HELD_OUT_CHECK = 200
"""Held-out examples decoded at each checkpoint (all of them at the end)."""


@dataclass(frozen=True)
class TrainRequest:
    data: tuple[Path, ...]
    out: Path
    config: ModelConfig
    steps: int | None = None
    """Steps to train in all (the config's by default; on --resume, the folder's)."""
    options: ModelOptions = field(default_factory=ModelOptions)
    seed: int = 0
    held_out_percent: int = 10
    checkpoint_every: int = 200
    resume: bool = False
    progress: bool = True
    threads: int = 2
    upsample: tuple[tuple[Path, int], ...] = ()
    """More episodes, each of whose training examples is repeated the given number of times (real instances
    mixed with many generated ones)."""
    init_from: Path | None = None
    """A trained model folder to start from (fine-tuning): its weights, tokenizer and sizes; the request's
    options, steps and learning rate."""
    learning_rate: float | None = None
    """The peak learning rate (the config's by default; a fine-tuning run usually takes a smaller one)."""
    class_swap: float = 0.0
    """The share of training examples whose classes are swapped in text and targets (`learned.class_swap`)."""
    copy: bool = False
    """Give the model the copy bonus (`ModelConfig.copy`); a fine-tuned model without it gets it, at zero."""


@dataclass(frozen=True)
class TrainReport:
    folder: Path
    steps: int
    examples: int
    held_out: int
    seconds: float
    scores: SubgoalScores | None


def train_subgoal_model(request: TrainRequest) -> TrainReport:
    """Train (or resume) a model on the episodes under `request.data` and save it in `request.out`."""
    torch.set_num_threads(request.threads)
    if not request.resume and (request.out / CONFIG).is_file():
        raise SubgoalModelError(f"{request.out}: already holds a model; continue it with --resume or choose another --out")
    domain = load_domain("teach")
    vocabulary = SubgoalVocabulary.of(domain)
    resuming = request.resume and (request.out / CONFIG).is_file()
    loaded = load_folder(request.out, domain) if resuming else None
    options = loaded.options if loaded else request.options
    text_options = options.text_options()
    train, held = split_held_out(read_examples(request.data, domain, vocabulary, text_options), request.held_out_percent)
    for path, times in request.upsample:
        extra_train, extra_held = split_held_out(read_examples([path], domain, vocabulary, text_options), request.held_out_percent)
        train, held = train + extra_train * max(1, times), held + extra_held
    if not train:
        raise InstanceTextError(f"{', '.join(map(str, request.data))}: no episodes (*.json with dialog_history and "
                                f"danli_subgoals) to train on")
    if loaded is None and request.init_from is not None:
        loaded = _fine_tuned(request, domain, options)
    if loaded is None:
        torch.manual_seed(request.seed)
        frozen, tokenizer = _encoder_and_tokenizer(request.config, train, domain)
        config = replace(request.config, vocab_size=tokenizer.get_vocab_size(), steps=request.steps or request.config.steps,
                         learning_rate=request.learning_rate or request.config.learning_rate,
                         copy=request.copy or request.config.copy,
                         max_length=min(request.config.max_length, frozen.max_length) if frozen else request.config.max_length)
        loaded = LoadedModel(SubgoalModel(config, vocabulary, frozen), tokenizer, vocabulary, config, options, domain,
                             TrainingState(steps=config.steps, seed=request.seed,
                                           data=[*map(str, request.data), *(f"{p} x{n}" for p, n in request.upsample)],
                                           class_swap=request.class_swap))
    else:
        loaded.training.steps = request.steps or loaded.training.steps
        log.info("resuming %s at step %d of %d", request.out, loaded.training.step, loaded.training.steps)
    if loaded.training.class_swap > 0 and loaded.model.frozen is not None:
        raise SubgoalModelError(f"--class-swap {loaded.training.class_swap}: not with the frozen pretrained encoder, whose "
                                "states are computed once for each training text; train without --class-swap")
    codec = Codec(loaded.tokenizer, vocabulary, domain, loaded.config, options.future_only)
    optimizer = torch.optim.AdamW(loaded.model.parameters(), lr=loaded.config.learning_rate, weight_decay=0.01)
    if resuming:
        load_optimizer(request.out, optimizer, loaded.training)
    with termination_as_interrupt():
        _run(loaded, codec, optimizer, train, held, request)
    final = evaluate(loaded, codec, held) if held else None
    if final is not None:
        loaded.training.held_out = final.to_dict()
    save_folder(request.out, loaded, optimizer)
    return TrainReport(request.out, loaded.training.step, len(train), len(held), loaded.training.seconds, final)


def _fine_tuned(request: TrainRequest, domain: DomainSpec, options: ModelOptions) -> LoadedModel:
    """The model of `request.init_from` as the start of a new run: its weights, tokenizer and sizes, with the
    request's options (horizon words may be added), steps and learning rate, the copy bonus added at zero when
    asked for, and a fresh training state."""
    assert request.init_from is not None
    base = load_folder(request.init_from, domain)
    config = replace(base.config, steps=request.steps or base.config.steps,
                     learning_rate=request.learning_rate or base.config.learning_rate, copy=base.config.copy or request.copy)
    model = base.model
    if config.copy and not base.config.copy:
        model = SubgoalModel(config, base.vocabulary, base.model.frozen)
        missing, unexpected = model.load_state_dict(base.model.state_dict(), strict=False)
        assert not unexpected and all(name.startswith("copy_gate.") for name in missing), (missing, unexpected)
    data = [f"init {request.init_from}", *map(str, request.data), *(f"{p} x{n}" for p, n in request.upsample)]
    torch.manual_seed(request.seed)
    return LoadedModel(model, base.tokenizer, base.vocabulary, config, options, domain,
                       TrainingState(steps=config.steps, seed=request.seed, data=data, class_swap=request.class_swap))


def _run(loaded: LoadedModel, codec: Codec, optimizer: torch.optim.Optimizer, train: list[Example],
         held: list[Example], request: TrainRequest) -> None:
    state, config, model = loaded.training, loaded.config, loaded.model
    lengths = [len(codec.text_ids(e.text)) for e in train]
    cached = _frozen_states(model, codec, _unique_texts(train), request.progress)
    states = None if cached is None else dict(zip(_unique_texts(train), cached, strict=True))
    bar = ProgressBar(state.steps, state.step, request.progress, unit="steps", failure="")
    started, base = time.perf_counter(), state.seconds
    epoch_batches: dict[int, list[list[int]]] = {}
    examples = train
    try:
        while state.step < state.steps:
            epoch, offset = _position(state.step, len(train), config.batch_size)
            if epoch not in epoch_batches:
                epoch_batches = {epoch: _batches(lengths, config.batch_size, state.seed, epoch)}
                examples = swap_classes(train, state.class_swap, f"{state.seed}:{epoch}", loaded.domain, loaded.vocabulary)
            rows = epoch_batches[epoch][offset]
            for group in optimizer.param_groups:
                group["lr"] = _learning_rate(config, state.step, state.steps)
            model.train()
            chosen = [examples[i] for i in rows]
            batch = codec.batch([e.text for e in chosen], [codec.steps(e.completed, e.future) for e in chosen],
                                None if states is None else [states[e.text] for e in chosen])
            value = loss(model, batch)
            optimizer.zero_grad()
            value.backward()
            torch.nn.utils.clip_grad_norm_(model.parameters(), 1.0)
            optimizer.step()
            state.step += 1
            state.seconds = base + time.perf_counter() - started
            note = f"loss {value.item():.3f}"
            if state.step % request.checkpoint_every == 0 and state.step < state.steps:
                if held:
                    state.held_out = evaluate(loaded, codec, held[:HELD_OUT_CHECK]).to_dict()
                    note += f", held-out patient {100 * state.held_out['patient']:.0f}%"
                save_folder(request.out, loaded, optimizer)
            bar.step(note=note)
    except KeyboardInterrupt as stop:
        bar.close()
        save_folder(request.out, loaded, optimizer)
        raise interrupted(stop, f"saved step {state.step} in {request.out}; run the same command with --resume to "
                                "continue") from None
    bar.close()


def _encoder_and_tokenizer(config: ModelConfig, train: Sequence[Example], domain: DomainSpec) -> tuple[FrozenEncoder | None, Tokenizer]:
    """The frozen pretrained encoder and its tokenizer, or none and a tokenizer built from the training texts."""
    if config.encoder == SCRATCH:
        return None, train_tokenizer([*(e.text for e in train), *_subgoal_words(domain)], config.vocab_size)
    if config.encoder != MINILM:
        raise SubgoalModelError(f"encoder `{config.encoder}`: expected `{SCRATCH}` or `{MINILM}`")
    files = pretrained_files(f"encoder {config.encoder}")
    return FrozenEncoder(files), pretrained_tokenizer(files)


def _frozen_states(model: SubgoalModel, codec: Codec, texts: Sequence[str], progress: bool) -> list[torch.Tensor] | None:
    """The frozen encoder's output for every text, computed once (half precision, batched by length); None for a
    model whose encoder is trained."""
    if model.frozen is None:
        return None
    ids = [codec.text_ids(t) for t in texts]
    order = sorted(range(len(ids)), key=lambda n: len(ids[n]))
    states: list[torch.Tensor | None] = [None] * len(ids)
    bar = ProgressBar(len(ids), 0, progress, unit="texts encoded", failure="")
    for start in range(0, len(order), 16):
        rows = order[start:start + 16]
        input_ids, attention = pad_rows([ids[n] for n in rows], codec.pad)
        output = model.frozen(input_ids, attention)
        for k, n in enumerate(rows):
            states[n] = output[k, :len(ids[n])].to(torch.bfloat16)
            bar.step()
    bar.close()
    return [s for s in states if s is not None]


def evaluate(loaded: LoadedModel, codec: Codec, examples: Sequence[Example], batch_size: int = 32) -> SubgoalScores:
    """Greedy decoding of `examples`, scored against their gold subgoals."""
    predicted = []
    for start in range(0, len(examples), batch_size):
        chunk = examples[start:start + batch_size]
        predicted.extend(decode(loaded.model, codec, [e.text for e in chunk]))
    return score([(e.completed, e.future) for e in examples], predicted)


def _unique_texts(examples: Sequence[Example]) -> list[str]:
    """The texts of the examples, each once (up-sampled examples repeat theirs)."""
    return list(dict.fromkeys(e.text for e in examples))


def _subgoal_words(domain: DomainSpec) -> list[str]:
    """Every word a fed-back subgoal can contain, so that the tokenizer knows them all."""
    words = list(lexicon(domain).words_of.values())
    return [*words, *PREDICATE_WORDS.values(), "to"]


def _position(step: int, examples: int, batch_size: int) -> tuple[int, int]:
    """(epoch, batch within it) of a step; `_batches` makes full pools of 8 batches and a last partial pool."""
    pool = batch_size * 8
    per_epoch = (examples // pool) * 8 + math.ceil((examples % pool) / batch_size)
    return step // per_epoch, step % per_epoch


def _batches(lengths: Sequence[int], batch_size: int, seed: int, epoch: int) -> list[list[int]]:
    """A shuffled epoch in batches of similar text length (little padding), in shuffled order."""
    rng = random.Random(f"{seed}:{epoch}")
    order = list(range(len(lengths)))
    rng.shuffle(order)
    pool = batch_size * 8
    batches: list[list[int]] = []
    for start in range(0, len(order), pool):
        chunk = sorted(order[start:start + pool], key=lambda i: lengths[i])
        batches.extend(chunk[k:k + batch_size] for k in range(0, len(chunk), batch_size))
    rng.shuffle(batches)
    return batches


def _learning_rate(config: ModelConfig, step: int, steps: int) -> float:
    """Linear warm-up, then cosine decay to a tenth."""
    warm = max(1, int(config.warmup * steps))
    if step < warm:
        return config.learning_rate * (step + 1) / warm
    progress = (step - warm) / max(1, steps - warm)
    return config.learning_rate * (0.1 + 0.9 * 0.5 * (1 + math.cos(math.pi * progress)))
