"""The subgoal model: a BART encoder-decoder (from a config, trained from scratch) with a structure-out decoder.

The encoder reads the instance's text. The decoder reads `[BOS]`, then the words of every subgoal chosen so far,
each followed by `[SEP]` (the `[FUTURE]` step is the single token `[FUTURE]`). At `[BOS]` and at every `[SEP]`
three heads classify the next step: predicate (with `[FUTURE]` and `[END]`), patient and destination. Greedy
decoding masks the heads so that every step is a valid subgoal of the ontology: a destination exactly when the
predicate takes one, `[FUTURE]` once and only before the future subgoals, `[END]` only after `[FUTURE]`.
With the copy bonus (`ModelConfig.copy`), the patient and destination heads add `COPY_SCALE * g(h)` to the logits
of the classes the text names (`learned.mentions`), `g` a linear layer of the decoder state that starts at zero,
so a model given the bonus predicts as before until it is trained.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import torch
from tokenizers import Tokenizer
from torch import nn
from transformers import BartConfig, BartModel
from transformers.models.bart.modeling_bart import BartDecoder

from danli_plan.domain import DomainSpec
from danli_plan.subgoal import Subgoal
from danli_plan.verbalise import subgoal_text
from learned.bart_inference import CachedDecoder, Stack, encode_text
from learned.config import ModelConfig
from learned.mentions import Mentions
from learned.pretrained import FrozenEncoder
from learned.text_tokenizer import BOS, FUTURE_TOKEN, PAD, SEP, encode, special_id
from learned.vocabulary import END, FUTURE, NONE, SubgoalVocabulary

IGNORE = -100
COPY_SCALE = 10.0
"""The copy bonus's gate is this times a linear layer: Adam moves it this much faster than the heads' weights,
so a fine-tuning run of a few hundred steps at a small learning rate can make it large."""
Step = Subgoal | str
"""A decoder step: a subgoal, or FUTURE / END."""
Mentioned = tuple[torch.Tensor, torch.Tensor]
"""The classes texts name, as patient and destination entries (`learned.mentions.Mentions.vectors`)."""


class SubgoalModel(nn.Module):
    """An encoder, a BART decoder and the three heads. The encoder is BART's, trained from scratch, or a frozen
    pretrained one (`learned.pretrained`) whose states a linear layer projects to the decoder's width; the
    frozen encoder is not a registered submodule, so it is neither trained nor saved with the weights."""

    frozen: FrozenEncoder | None

    def __init__(self, config: ModelConfig, vocabulary: SubgoalVocabulary, frozen: FrozenEncoder | None = None) -> None:
        super().__init__()
        self.config = config
        bart = BartConfig(
            vocab_size=config.vocab_size, d_model=config.d_model, encoder_layers=config.layers,
            decoder_layers=config.layers, encoder_attention_heads=config.heads, decoder_attention_heads=config.heads,
            encoder_ffn_dim=config.ffn, decoder_ffn_dim=config.ffn, max_position_embeddings=config.max_length,
            dropout=config.dropout, attention_dropout=config.dropout, pad_token_id=0, bos_token_id=2, eos_token_id=3,
            decoder_start_token_id=2, forced_eos_token_id=None)
        if frozen is None:
            self.bart = BartModel(bart)
        else:
            self.projection = nn.Linear(frozen.width, config.d_model)
            self.decoder = BartDecoder(bart)
        object.__setattr__(self, "frozen", frozen)
        self.predicate = nn.Linear(config.d_model, len(vocabulary.predicates))
        self.patient = nn.Linear(config.d_model, len(vocabulary.patients))
        self.destination = nn.Linear(config.d_model, len(vocabulary.destinations))
        if config.copy:
            self.copy_gate = nn.Linear(config.d_model, 2)
            nn.init.zeros_(self.copy_gate.weight)
            nn.init.zeros_(self.copy_gate.bias)

    def encode(self, input_ids: torch.Tensor, attention_mask: torch.Tensor, states: torch.Tensor | None = None) -> torch.Tensor:
        """Encoder states of a batch; with a frozen encoder, `states` may hold its (cached) output already."""
        if self.frozen is None:
            return self.bart.encoder(input_ids=input_ids, attention_mask=attention_mask).last_hidden_state
        return self.projection(self.frozen(input_ids, attention_mask) if states is None else states)

    def heads(self, encoded: torch.Tensor, attention_mask: torch.Tensor, decoder_ids: torch.Tensor,
              queries: torch.Tensor, mentioned: Mentioned | None = None) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """Logits of the three heads at the decoder positions `queries` ([batch, steps] indices); `mentioned`:
        the classes each text names ([batch, patients], [batch, destinations]), for the copy bonus."""
        hidden = self.text_decoder()(input_ids=decoder_ids, attention_mask=(decoder_ids != 0).long(),
                         encoder_hidden_states=encoded, encoder_attention_mask=attention_mask,
                         use_cache=False).last_hidden_state
        picked = torch.gather(hidden, 1, queries.unsqueeze(-1).expand(-1, -1, hidden.size(-1)))
        return self.classify(picked, None if mentioned is None else (mentioned[0][:, None], mentioned[1][:, None]))

    def text_decoder(self) -> BartDecoder:
        """The BART decoder (BART's own, or the one beside a frozen encoder)."""
        return self.bart.decoder if self.frozen is None else self.decoder

    def classify(self, hidden: torch.Tensor, mentioned: Mentioned | None = None) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """The three heads' logits of decoder states, with the copy bonus on the named classes when the model
        has it (`mentioned` broadcast against the heads' logits)."""
        patient, destination = self.patient(hidden), self.destination(hidden)
        if self.config.copy:
            assert mentioned is not None, "a model with the copy bonus needs the classes each text names"
            gate = COPY_SCALE * self.copy_gate(hidden)
            patient = patient + gate[..., 0:1] * mentioned[0]
            destination = destination + gate[..., 1:2] * mentioned[1]
        return self.predicate(hidden), patient, destination


@dataclass
class Batch:
    input_ids: torch.Tensor
    attention_mask: torch.Tensor
    decoder_ids: torch.Tensor
    queries: torch.Tensor
    labels: tuple[torch.Tensor, torch.Tensor, torch.Tensor]
    states: torch.Tensor | None = None
    """A frozen encoder's cached output for `input_ids`, when there is one."""
    mentioned: Mentioned | None = None
    """The classes each text names, for a model with the copy bonus."""


class Codec:
    """Texts and subgoal sequences to tensors and back, for one tokenizer, vocabulary and domain."""

    def __init__(self, tokenizer: Tokenizer, vocabulary: SubgoalVocabulary, domain: DomainSpec, config: ModelConfig,
                 future_only: bool) -> None:
        self.tokenizer, self.vocabulary, self.domain, self.config = tokenizer, vocabulary, domain, config
        self.future_only = future_only
        self.pad, self.bos, self.sep, self.future_id = (special_id(tokenizer, t) for t in (PAD, BOS, SEP, FUTURE_TOKEN))
        self._words: dict[Subgoal, list[int]] = {}
        self._masks: dict[tuple[bool, bool], torch.Tensor] = {}
        self.mentions = Mentions.of(domain, vocabulary) if config.copy else None
        pretrained = config.encoder != "scratch"
        self._wrap = ([special_id(tokenizer, "[CLS]")], [self.sep]) if pretrained else ([], [])

    def steps(self, completed: Sequence[Subgoal], future: Sequence[Subgoal]) -> list[Step]:
        """What the decoder must produce: completed, FUTURE, future, END (future and END alone with `future_only`)."""
        return [*future, END] if self.future_only else [*completed, FUTURE, *future, END]

    def text_ids(self, text: str) -> list[int]:
        """The encoder's ids of a text (between `[CLS]` and `[SEP]` for the pretrained encoder, which was
        trained so); a text longer than `max_length` keeps its first quarter and its end."""
        ids = encode(self.tokenizer, text)
        first, last = self._wrap
        keep = self.config.max_length - len(first) - len(last)
        if len(ids) > keep:
            head = keep // 4
            ids = ids[:head] + ids[len(ids) - (keep - head):]
        return first + ids + last

    def mentioned(self, texts: Sequence[str]) -> Mentioned | None:
        """The classes each text names, for a model with the copy bonus (None without it)."""
        return None if self.mentions is None else self.mentions.vectors(texts)

    def step_ids(self, step: Step) -> list[int]:
        """The words fed back for a step: the subgoal's target text (`rinse mug`), then `[SEP]`."""
        if step == FUTURE:
            return [self.future_id, self.sep]
        assert isinstance(step, Subgoal)
        if step not in self._words:
            self._words[step] = [*encode(self.tokenizer, subgoal_text(step, self.domain)), self.sep]
        return self._words[step]

    def decoder_input(self, steps: Sequence[Step]) -> tuple[list[int], list[int]]:
        """Decoder ids for predicting after `steps`, and the query positions ([BOS] and each [SEP])."""
        ids, queries = [self.bos], [0]
        for step in steps:
            ids.extend(self.step_ids(step))
            queries.append(len(ids) - 1)
        return ids, queries

    def labels(self, step: Step) -> tuple[int, int, int]:
        if isinstance(step, Subgoal):
            return self.vocabulary.labels(step)
        return self.vocabulary.predicates.index(step), IGNORE, IGNORE

    def batch(self, texts: Sequence[str], targets: Sequence[list[Step]],
              states: Sequence[torch.Tensor] | None = None) -> Batch:
        """Teacher-forced tensors: for each example, the decoder input of all but its last step (and the frozen
        encoder's cached states of each text, padded, when given)."""
        inputs = [self.text_ids(t) for t in texts]
        decoded = [self.decoder_input(steps[:-1]) for steps in targets]
        input_ids, attention = pad_rows(inputs, self.pad)
        decoder_ids, _ = pad_rows([d for d, _ in decoded], self.pad)
        queries, _ = pad_rows([q for _, q in decoded], 0)
        columns = [pad_rows([[self.labels(s)[k] for s in steps] for steps in targets], IGNORE)[0] for k in range(3)]
        padded = None
        if states is not None:
            padded = torch.zeros(len(states), input_ids.size(1), states[0].size(-1))
            for n, state in enumerate(states):
                padded[n, :state.size(0)] = state.float()
        return Batch(input_ids, attention, decoder_ids, queries, (columns[0], columns[1], columns[2]), padded,
                     self.mentioned(texts))

    def masks(self, steps: Sequence[Step]) -> torch.Tensor:
        """The predicate choices allowed after `steps` (True = allowed); one tensor per kind of position, built once."""
        seen_future = self.future_only or FUTURE in steps
        full = len(steps) >= self.config.max_subgoals
        if (seen_future, full) not in self._masks:
            vocab = self.vocabulary
            allowed = torch.ones(len(vocab.predicates), dtype=torch.bool)
            allowed[vocab.predicates.index(FUTURE)] = not seen_future
            allowed[vocab.predicates.index(END)] = seen_future
            if full:
                allowed[:] = False
                allowed[vocab.predicates.index(END if seen_future else FUTURE)] = True
            self._masks[seen_future, full] = allowed
        return self._masks[seen_future, full]


def pad_rows(rows: Sequence[Sequence[int]], value: int) -> tuple[torch.Tensor, torch.Tensor]:
    width = max(1, max(len(r) for r in rows))
    data = torch.full((len(rows), width), value, dtype=torch.long)
    mask = torch.zeros((len(rows), width), dtype=torch.long)
    for n, row in enumerate(rows):
        data[n, :len(row)] = torch.tensor(row, dtype=torch.long)
        mask[n, :len(row)] = 1
    return data, mask


def loss(model: SubgoalModel, batch: Batch) -> torch.Tensor:
    """The sum of the three heads' cross-entropies over every step (patient and destination on subgoals only)."""
    encoded = model.encode(batch.input_ids, batch.attention_mask, batch.states)
    logits = model.heads(encoded, batch.attention_mask, batch.decoder_ids, batch.queries, batch.mentioned)
    total = torch.zeros(())
    for head, labels in zip(logits, batch.labels, strict=False):
        total = total + nn.functional.cross_entropy(head.reshape(-1, head.size(-1)), labels.reshape(-1), ignore_index=IGNORE)
    return total


StepLogits = Callable[[Sequence[int], Sequence[Sequence[Step]]], tuple[torch.Tensor, torch.Tensor, torch.Tensor]]
"""The heads' logits ([rows, classes] each) for the next step of the texts `live`, given each text's steps."""


def decode(model: SubgoalModel, codec: Codec, texts: Sequence[str], cached: bool = True) -> list[tuple[tuple[Subgoal, ...], tuple[Subgoal, ...]]]:
    """Greedy structure-out decoding of a batch: (completed, future) per text, every subgoal valid. `cached`
    encodes each text alone and feeds the decoder only each new step's words, the earlier ones' keys and values
    kept (learned.bart_inference); without it transformers' encoder reads the padded batch and its decoder
    decodes the whole sequence again every step: the reference the cached decoding is tested against."""
    if model.training:
        model.eval()
    with torch.inference_mode():
        logits = _step_logits(model, codec, [codec.text_ids(t) for t in texts], codec.mentioned(texts), cached)
        steps = _greedy(codec, len(texts), logits)
    results = []
    for sequence in steps:
        cut = sequence.index(FUTURE) if FUTURE in sequence else 0
        completed = tuple(s for s in sequence[:cut] if isinstance(s, Subgoal))
        future = tuple(s for s in sequence[cut:] if isinstance(s, Subgoal))
        results.append((completed, future))
    return results


def _step_logits(model: SubgoalModel, codec: Codec, ids: Sequence[list[int]], mentioned: Mentioned | None,
                 cached: bool) -> StepLogits:
    """The texts encoded (ours alone each, a frozen encoder's as a padded batch) and their decoding steps."""
    if cached and model.frozen is None:
        encoder = Stack.of(model.bart.encoder)
        return _cached_logits(model, codec, [encode_text(encoder, row) for row in ids], mentioned)
    input_ids, attention = pad_rows(ids, codec.pad)
    encoded = model.encode(input_ids, attention)
    if cached:
        return _cached_logits(model, codec, [encoded[n, :len(row)] for n, row in enumerate(ids)], mentioned)
    return _full_logits(model, codec, encoded, attention, mentioned)


def _live(mentioned: Mentioned | None, live: Sequence[int]) -> Mentioned | None:
    """The rows of the live texts."""
    rows = list(live)
    return None if mentioned is None else (mentioned[0][rows], mentioned[1][rows])


def _full_logits(model: SubgoalModel, codec: Codec, encoded: torch.Tensor, attention: torch.Tensor,
                 mentioned: Mentioned | None) -> StepLogits:
    """Each step decodes every live text's whole sequence again (transformers' decoder, padded)."""
    def logits(live: Sequence[int], steps: Sequence[Sequence[Step]]) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        decoded = [codec.decoder_input(steps[n]) for n in live]
        decoder_ids, _ = pad_rows([d for d, _ in decoded], codec.pad)
        last = torch.tensor([[q[-1]] for _, q in decoded])
        rows = list(live)
        predicate, patient, destination = model.heads(encoded[rows], attention[rows], decoder_ids, last, _live(mentioned, live))
        return predicate[:, 0], patient[:, 0], destination[:, 0]
    return logits


def _cached_logits(model: SubgoalModel, codec: Codec, encoded: Sequence[torch.Tensor], mentioned: Mentioned | None) -> StepLogits:
    """Each step feeds every live text's decoder the words of its steps since the last ([BOS] first)."""
    stack = Stack.of(model.text_decoder())
    decoders = [CachedDecoder(stack, states) for states in encoded]
    fed = [0] * len(encoded)

    def logits(live: Sequence[int], steps: Sequence[Sequence[Step]]) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        hidden = []
        for n in live:
            new = [] if decoders[n].length else [codec.bos]
            for step in steps[n][fed[n]:]:
                new.extend(codec.step_ids(step))
            fed[n] = len(steps[n])
            hidden.append(decoders[n].feed(new))
        return model.classify(torch.stack(hidden), _live(mentioned, live))
    return logits


def _greedy(codec: Codec, count: int, logits: StepLogits) -> list[list[Step]]:
    """Each text's steps, chosen greedily under the ontology's masks until [END]."""
    vocab = codec.vocabulary
    steps: list[list[Step]] = [[] for _ in range(count)]
    live = list(range(count))
    none_index = vocab.destinations.index(NONE)
    with_destination = [p in vocab.with_destination for p in vocab.predicates]
    while live:
        predicate, patient, destination = logits(live, steps)
        masks = torch.stack([codec.masks(steps[n]) for n in live])
        chosen = predicate.masked_fill(~masks, float("-inf")).argmax(-1).tolist()
        patients = patient.argmax(-1).tolist()
        places = destination.clone()
        places[:, none_index] = float("-inf")
        place_of = places.argmax(-1).tolist()
        still = []
        for row, n in enumerate(live):
            name = vocab.predicates[chosen[row]]
            if name == END:
                continue
            if name == FUTURE:
                steps[n].append(FUTURE)
            else:
                place = place_of[row] if with_destination[chosen[row]] else none_index
                steps[n].append(vocab.subgoal(chosen[row], patients[row], place))
            still.append(n)
        live = still
    return steps
