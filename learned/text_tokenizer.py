"""The model's tokenizer: WordPiece trained here with `tokenizers` on the training texts and the subgoal words."""

from __future__ import annotations

from collections.abc import Iterable

from tokenizers import Tokenizer, models, normalizers, pre_tokenizers, trainers

PAD, UNK, BOS, SEP, FUTURE_TOKEN = "[PAD]", "[UNK]", "[BOS]", "[SEP]", "[FUTURE]"
SPECIAL_TOKENS = (PAD, UNK, BOS, SEP, FUTURE_TOKEN)
"""Ids 0..4: padding, unknown, decoder start, end of a fed-back subgoal, start of the future subgoals."""


def train_tokenizer(texts: Iterable[str], vocab_size: int) -> Tokenizer:
    """Lower-cased WordPiece over whitespace and punctuation; `texts` should include every subgoal's words so
    that fed-back subgoals never contain unknown tokens."""
    tokenizer = Tokenizer(models.WordPiece(unk_token=UNK))
    tokenizer.normalizer = normalizers.Sequence([normalizers.NFD(), normalizers.Lowercase(), normalizers.StripAccents()])
    tokenizer.pre_tokenizer = pre_tokenizers.Whitespace()
    trainer = trainers.WordPieceTrainer(vocab_size=vocab_size, special_tokens=list(SPECIAL_TOKENS), show_progress=False)
    tokenizer.train_from_iterator(texts, trainer)
    return tokenizer


def encode(tokenizer: Tokenizer, text: str) -> list[int]:
    return list(tokenizer.encode(text, add_special_tokens=False).ids)


def special_id(tokenizer: Tokenizer, token: str) -> int:
    ident = tokenizer.token_to_id(token)
    assert ident is not None, f"tokenizer without {token}"
    return int(ident)
