"""The model's tokenizer, built here with `tokenizers` from the training texts and the subgoal words.

A WordPiece model whose vocabulary is made deterministically (the library's trainers break ties differently
from run to run): the special tokens, every character seen (alone and as a `##` continuation), then the most
frequent words, ties in alphabetical order. A word never seen is spelt from its longest known prefix and
characters (`mugg` -> `mug ##g`).
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterable

from tokenizers import Tokenizer, models, normalizers, pre_tokenizers

PAD, UNK, BOS, SEP, FUTURE_TOKEN = "[PAD]", "[UNK]", "[BOS]", "[SEP]", "[FUTURE]"
SPECIAL_TOKENS = (PAD, UNK, BOS, SEP, FUTURE_TOKEN)
"""Ids 0..4: padding, unknown, decoder start, end of a fed-back subgoal, start of the future subgoals."""


def train_tokenizer(texts: Iterable[str], vocab_size: int) -> Tokenizer:
    """Lower-cased WordPiece over whitespace and punctuation; `texts` should include every subgoal's words so
    that fed-back subgoals are whole tokens."""
    normalizer = normalizers.Sequence([normalizers.NFD(), normalizers.Lowercase(), normalizers.StripAccents()])
    pre_tokenizer = pre_tokenizers.Whitespace()
    words: Counter[str] = Counter()
    for text in texts:
        words.update(piece for piece, _ in pre_tokenizer.pre_tokenize_str(normalizer.normalize_str(text)))
    characters = sorted({c for word in words for c in word})
    vocab = [*SPECIAL_TOKENS, *characters, *(f"##{c}" for c in characters)]
    known = set(vocab)
    for word, _ in sorted(words.items(), key=lambda item: (-item[1], item[0])):
        if len(vocab) >= vocab_size:
            break
        if word not in known:
            vocab.append(word)
            known.add(word)
    tokenizer = Tokenizer(models.WordPiece({token: n for n, token in enumerate(vocab)}, unk_token=UNK))
    tokenizer.normalizer = normalizer
    tokenizer.pre_tokenizer = pre_tokenizer
    return tokenizer


def encode(tokenizer: Tokenizer, text: str) -> list[int]:
    return list(tokenizer.encode(text, add_special_tokens=False).ids)


def special_id(tokenizer: Tokenizer, token: str) -> int:
    ident = tokenizer.token_to_id(token)
    assert ident is not None, f"tokenizer without {token}"
    return int(ident)
