"""Fixed receptacles the dialog says one instance takes for all (`gather the vases in one cabinet`, `a single
drawer`, `the same shelf`), and what it says that instance is near (`the cabinet is next to the coffee machine`).

Coreference sends every placement to such a class where the first one went, and the first to the instance near
what the dialog names; a class-level destination the dialog does not say this of takes any instance (`place
every book on any countertop`), so an object already on one stays where it is.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping

from danli_plan.agent.landmarks import named_at
from danli_plan.ontology import Ontology

ONE = re.compile(r"\b(?:one|single|same)\s+(?:\w+\s+)?$")
"""What comes just before a receptacle's name when one instance takes everything (`one cabinet`, `the same big box`)."""
NEAR = re.compile(r"\b(?:next to|near|by|beside|close to|left of|right of|above|below|under)\b")
"""Words after a receptacle's name that place it by another object."""

Shared = Mapping[str, tuple[str, ...]]
"""Receptacle class the dialog says one instance of takes everything -> the classes it is said to be near."""


def shared_destinations(dialog: Iterable[tuple[str, str]], ontology: Ontology) -> dict[str, tuple[str, ...]]:
    """The receptacle classes the dialog says one instance takes everything, each with the classes named after
    a word of nearness in the same utterance as the class (any utterance of the dialog)."""
    utterances = [(text, named_at(text, ontology)) for text in (utterance.lower() for _, utterance in dialog)]
    shared: dict[str, list[str]] = {cls: [] for text, named in utterances for start, cls in named
              if ontology.affords(cls, "receptacle") and ONE.search(text[:start])}
    for text, named in utterances:
        for index, (start, cls) in enumerate(named):
            if cls not in shared:
                continue
            for later_start, later in named[index + 1:]:
                if later != cls and later not in shared[cls] and NEAR.search(text[start:later_start]):
                    shared[cls].append(later)
    return {cls: tuple(near) for cls, near in shared.items()}
