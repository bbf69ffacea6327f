"""The classes a text names, as entries of the patient and destination heads: the copy bonus's input
(`learned.model`, docs/subgoal-predictor.md, Round 12).

A class is named when one of its word forms occurs in the text: the ontology's words, their plural, the
commander's words in `dialog_words.json` (the forms `learned.class_swap.class_words` finds). Semantic classes and
special patients have no words and are never named.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import torch

from danli_plan.domain import DomainSpec
from learned.class_swap import ClassWords, class_words
from learned.vocabulary import SubgoalVocabulary


@dataclass(frozen=True)
class Mentions:
    """The word forms of a domain and the head index of each class (absent from a head: not in it)."""

    words: ClassWords
    patients: dict[str, int]
    destinations: dict[str, int]
    sizes: tuple[int, int]

    @classmethod
    def of(cls, domain: DomainSpec, vocabulary: SubgoalVocabulary) -> Mentions:
        return cls(class_words(domain), {n: k for k, n in enumerate(vocabulary.patients)},
                   {n: k for k, n in enumerate(vocabulary.destinations)},
                   (len(vocabulary.patients), len(vocabulary.destinations)))

    def named(self, text: str) -> set[str]:
        """The classes `text` names."""
        return self.words.classes_in(text)

    def vectors(self, texts: Sequence[str]) -> tuple[torch.Tensor, torch.Tensor]:
        """[texts, patients] and [texts, destinations]: 1.0 where the text names the entry's class, else 0.0."""
        patients = torch.zeros(len(texts), self.sizes[0])
        destinations = torch.zeros(len(texts), self.sizes[1])
        for row, text in enumerate(texts):
            for name in self.named(text):
                if name in self.patients:
                    patients[row, self.patients[name]] = 1.0
                if name in self.destinations:
                    destinations[row, self.destinations[name]] = 1.0
        return patients, destinations
