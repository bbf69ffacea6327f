"""Sizes and training settings of the subgoal model: named presets, stored with every model folder."""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields
from typing import Any

from danli_plan.errors import SubgoalModelError


@dataclass(frozen=True)
class ModelConfig:
    """The BART sizes (from scratch), the tokenizer size, and the training schedule."""

    d_model: int
    layers: int
    heads: int
    ffn: int
    max_length: int
    """Encoder tokens kept; a longer text keeps its first quarter and its end (the latest dialog and actions)."""
    vocab_size: int
    dropout: float
    batch_size: int
    steps: int
    learning_rate: float
    warmup: float = 0.05
    max_subgoals: int = 24
    """Decoding stops after this many steps, completed and future together."""
    encoder: str = "scratch"
    """`scratch` (BART's encoder, trained here) or `all-MiniLM-L6-v2` (pretrained and frozen, learned.pretrained);
    with the pretrained encoder, `layers` counts the decoder's layers only and the vocabulary is the encoder's."""
    copy: bool = False
    """The copy bonus: the patient and destination heads add a learned bonus, a linear function of the decoder's
    state, to the classes the text names (`learned.mentions`); models before it had none."""

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    @staticmethod
    def from_dict(data: dict[str, Any], where: str) -> ModelConfig:
        names = {f.name for f in fields(ModelConfig)}
        unknown = sorted(set(data) - names)
        if unknown:
            raise SubgoalModelError(f"{where}: model: unknown setting `{unknown[0]}`; expected {', '.join(sorted(names))}")
        try:
            return ModelConfig(**data)
        except TypeError as error:
            raise SubgoalModelError(f"{where}: model: {error}") from None


PRESETS = {
    # For the tests: trains for a few steps in seconds.
    "tiny": ModelConfig(d_model=48, layers=1, heads=2, ffn=96, max_length=128, vocab_size=400, dropout=0.0,
                        batch_size=8, steps=200, learning_rate=3e-3),
    # At most 10 minutes on a 2-core CPU (benchmarks/subgoal_predictor.py measures it).
    "small": ModelConfig(d_model=128, layers=2, heads=4, ffn=256, max_length=256, vocab_size=2000, dropout=0.1,
                         batch_size=16, steps=1200, learning_rate=2e-3),
    # The pretrained encoder (frozen, its states computed once per example) with a small trained decoder.
    "pretrained": ModelConfig(d_model=256, layers=2, heads=4, ffn=512, max_length=384, vocab_size=0, dropout=0.1,
                              batch_size=16, steps=1200, learning_rate=1e-3, encoder="all-MiniLM-L6-v2"),
    # For users with more time or a GPU: about BART-base's depth at half its width.
    "large": ModelConfig(d_model=384, layers=6, heads=6, ffn=1536, max_length=1024, vocab_size=8000, dropout=0.1,
                         batch_size=32, steps=20000, learning_rate=4e-4),
}
