"""Where the dialog says an object is: per object class, the receptacle classes named with it, searched first.

`there's a knife in the drawer` makes the drawer a landmark for a knife, not for the plate searched later; an
answer that names no object (`it's in the cabinet near the fridge`) is about the object of the other speaker's
question before it (`where is the plate?`). An instruction (`put the bread slice on the plate`, `cook the potato
in the microwave`) says where an object goes, not where it is: it names no landmark. The search (`search.py`)
goes to the named receptacles the class may be placed in, in the order named, and takes a later one as where
to look near (`in the cabinet near the fridge`). What the search gets per class (`Whereabouts`) is these
named places and the learned prior's chance of each receptacle class (`location_prior.py`).
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field

from danli_plan.agent.location_prior import LocationPrior
from danli_plan.ontology import Ontology

INSTRUCTION = re.compile(r"\b(put|place|move|bring|set|go|goes|cook|boil|toast|pour|fill|water|make|serve|slice|cut|clean|wash|rinse)\b")
"""Verbs of an instruction: its receptacles are destinations."""

Named = Mapping[str, tuple[str, ...]]
"""Object class -> receptacle classes the dialog names with it, in the order named."""


@dataclass(frozen=True)
class Whereabouts:
    """Where the agent expects an object class: the receptacle classes the dialog names with it, in order, and
    the learned prior's P(receptacle class) ({} without a prior)."""

    named: tuple[str, ...] = ()
    prior: Mapping[str, float] = field(default_factory=dict)


Landmarks = Mapping[str, Whereabouts]
"""Object class -> its whereabouts."""


def dialog_landmarks(dialog: Iterable[tuple[str, str]], ontology: Ontology) -> dict[str, tuple[str, ...]]:
    """The landmarks of every object class the dialog says something about where it is."""
    found: dict[str, list[str]] = {}
    previous: tuple[str, list[str]] = ("", [])
    for speaker, utterance in dialog:
        text = utterance.lower()
        named = named_classes(text, ontology)
        objects = [name for name in named if ontology.affords(name, "pickupable")]
        places = [name for name in named if ontology.affords(name, "receptacle")]
        asked = previous[1] if previous[0] not in ("", speaker) else []
        if not INSTRUCTION.search(text):
            for subject in objects or asked:
                known = found.setdefault(subject, [])
                known.extend(p for p in places if p != subject and p not in known)
        previous = (speaker, objects)
    return {subject: tuple(places) for subject, places in found.items() if places}


def whereabouts(named: Named, prior: LocationPrior | None = None) -> dict[str, Whereabouts]:
    """The dialog's named places with the prior's distribution, for every class either knows of."""
    known = prior.counts if prior is not None else {}
    return {cls: Whereabouts(named.get(cls, ()), prior.distribution([cls]) if prior is not None else {})
            for cls in sorted({*named, *known})}


def landmarks_for(landmarks: Landmarks, classes: Iterable[str]) -> tuple[str, ...]:
    """The places the dialog named for any of the classes, in order, each once."""
    return tuple(dict.fromkeys(place for cls in sorted(classes) if cls in landmarks for place in landmarks[cls].named))


def prior_for(landmarks: Landmarks, classes: Iterable[str]) -> dict[str, float]:
    """The prior's P(receptacle class) for an object of one of the classes (their distributions averaged); {}
    when the prior knows none of them."""
    known = [landmarks[cls].prior for cls in sorted(classes) if cls in landmarks and landmarks[cls].prior]
    places = {place for distribution in known for place in distribution}
    return {place: sum(d.get(place, 0.0) for d in known) / len(known) for place in sorted(places)}


def named_classes(text: str, ontology: Ontology) -> list[str]:
    """The classes whose words the (lower-case) text holds, in the order they come (a longer name first where two
    start together)."""
    return [name for _, name in named_at(text, ontology)]


def named_at(text: str, ontology: Ontology) -> list[tuple[int, str]]:
    """Each class the text names, with where its words start, in that order."""
    hits = []
    for name, cls in ontology.classes.items():
        if cls.words:
            match = re.search(rf"\b{re.escape(cls.words)}s?\b", text)
            if match:
                hits.append((match.start(), -len(cls.words), name))
    return [(start, name) for start, _, name in sorted(hits)]
