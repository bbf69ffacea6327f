"""BART's encoder and decoder run for one text at a time at inference, from their own weights: the encoder once,
the decoder step by step with every layer's keys and values kept, so that greedy decoding feeds only the words
of the newest subgoal and the cross-attention's keys and values of the text are computed once.

The arithmetic is that of transformers' `BartEncoder` and `BartDecoder` in eval mode (post-layer norm, learned
positions offset by 2, no padding since a text is alone), without those modules' per-call work (mask building,
output capture, configuration look-ups), which outweighs the arithmetic at the subgoal model's size.
`tests/test_learned_model.py` checks both against the modules. `Stack.of` holds the modules' own weight
tensors (no copies), so a model that is still training is decoded with its current weights.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import cast

import torch
from torch import nn
from torch.nn import functional
from transformers.models.bart.modeling_bart import BartAttention, BartDecoder, BartDecoderLayer, BartEncoder, BartEncoderLayer

Linear = tuple[torch.Tensor, torch.Tensor | None]
Norm = tuple[torch.Tensor, torch.Tensor, float]


@dataclass(frozen=True)
class Attention:
    """A layer's self- or cross-attention: its projections, number of heads and the layer norm that follows it."""

    heads: int
    scale: float
    query: Linear
    key: Linear
    value: Linear
    out: Linear
    norm: Norm
    """The layer norm after the residual sum."""

    @staticmethod
    def of(attention: BartAttention, norm: nn.LayerNorm) -> Attention:
        return Attention(attention.num_heads, attention.scaling, _linear(attention.q_proj), _linear(attention.k_proj),
                         _linear(attention.v_proj), _linear(attention.out_proj), _norm(norm))

    def keys_and_values(self, states: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """Per-head keys and values of `states` ([tokens, width]): [1, heads, tokens, head width] each (with a
        batch dimension: scaled_dot_product_attention is several times faster on 4-d inputs)."""
        return self._heads(functional.linear(states, *self.key)), self._heads(functional.linear(states, *self.value))

    def _heads(self, states: torch.Tensor) -> torch.Tensor:
        return states.view(1, states.size(0), self.heads, -1).transpose(1, 2)

    def __call__(self, hidden: torch.Tensor, keys: torch.Tensor, values: torch.Tensor, mask: torch.Tensor | None) -> torch.Tensor:
        """The layer-normed residual sum of `hidden` ([tokens, width]) and its attention over the keys and values."""
        query = self._heads(functional.linear(hidden, *self.query))
        mixed = functional.scaled_dot_product_attention(query, keys, values, attn_mask=mask, scale=self.scale)
        return _normed(self.norm, hidden + functional.linear(mixed.transpose(1, 2).reshape(hidden.shape), *self.out))


@dataclass(frozen=True)
class Layer:
    """An encoder layer (self-attention, feed-forward) or a decoder layer (with cross-attention between them)."""

    attention: Attention
    cross: Attention | None
    inner: Linear
    outer: Linear
    activation: Callable[[torch.Tensor], torch.Tensor]
    norm: Norm

    @staticmethod
    def of(layer: BartEncoderLayer | BartDecoderLayer) -> Layer:
        cross = Attention.of(layer.encoder_attn, layer.encoder_attn_layer_norm) if isinstance(layer, BartDecoderLayer) else None
        return Layer(Attention.of(layer.self_attn, layer.self_attn_layer_norm), cross, _linear(layer.fc1),
                     _linear(layer.fc2), layer.activation_fn, _norm(layer.final_layer_norm))

    def feed_forward(self, hidden: torch.Tensor) -> torch.Tensor:
        inner = self.activation(functional.linear(hidden, *self.inner))
        return _normed(self.norm, hidden + functional.linear(inner, *self.outer))


@dataclass(frozen=True)
class Stack:
    """Embeddings and layers of a BART encoder or decoder."""

    tokens: torch.Tensor
    scale: float
    positions: torch.Tensor
    """The learned positions from position 0 (BART's offset of 2 cut off)."""
    norm: Norm
    layers: tuple[Layer, ...]

    @staticmethod
    def of(module: BartEncoder | BartDecoder) -> Stack:
        positions, scale = module.embed_positions, module.embed_tokens.embed_scale
        layers = tuple(Layer.of(cast(BartEncoderLayer | BartDecoderLayer, layer)) for layer in module.layers)
        return Stack(module.embed_tokens.weight, 1.0 if scale is None else scale, positions.weight[positions.offset:],
                     _norm(module.layernorm_embedding), layers)

    def embed(self, ids: Sequence[int], start: int) -> torch.Tensor:
        tokens = self.tokens[torch.tensor(ids, dtype=torch.long)] * self.scale
        return _normed(self.norm, tokens + self.positions[start:start + len(ids)])


def encode_text(stack: Stack, ids: Sequence[int]) -> torch.Tensor:
    """The encoder's states ([tokens, width]) of one text's token ids; `stack`: the encoder's (`Stack.of(encoder)`,
    shared by a batch's texts)."""
    hidden = stack.embed(ids, 0)
    for layer in stack.layers:
        hidden = layer.feed_forward(layer.attention(hidden, *layer.attention.keys_and_values(hidden), None))
    return hidden


class CachedDecoder:
    """One text's decoder: `feed(ids)` appends tokens and returns the last one's hidden state."""

    def __init__(self, stack: Stack, encoded: torch.Tensor) -> None:
        """`stack`: the decoder's (`Stack.of(decoder)`, shared by a batch's texts); `encoded`: the encoder's
        states of the text alone ([tokens, width])."""
        self.stack = stack
        self.length = 0
        self.cross = [layer.cross.keys_and_values(encoded) for layer in stack.layers if layer.cross is not None]
        self.past: list[tuple[torch.Tensor, torch.Tensor]] = []

    def feed(self, ids: Sequence[int]) -> torch.Tensor:
        """The decoder's hidden state ([width]) at the last of `ids`, fed after everything fed before."""
        count = len(ids)
        hidden = self.stack.embed(ids, self.length)
        causal = None if count == 1 else torch.ones(count, self.length + count, dtype=torch.bool).tril(self.length)
        for n, layer in enumerate(self.stack.layers):
            assert layer.cross is not None
            keys, values = layer.attention.keys_and_values(hidden)
            if n < len(self.past):
                keys, values = torch.cat([self.past[n][0], keys], 2), torch.cat([self.past[n][1], values], 2)
                self.past[n] = (keys, values)
            else:
                self.past.append((keys, values))
            hidden = layer.attention(hidden, keys, values, causal)
            hidden = layer.feed_forward(layer.cross(hidden, *self.cross[n], None))
        self.length += count
        return hidden[-1]


def _linear(linear: nn.Linear) -> Linear:
    return linear.weight, linear.bias


def _norm(norm: nn.LayerNorm) -> Norm:
    return norm.weight, norm.bias, norm.eps


def _normed(norm: Norm, hidden: torch.Tensor) -> torch.Tensor:
    return functional.layer_norm(hidden, hidden.shape[-1:], norm[0], norm[1], norm[2])
