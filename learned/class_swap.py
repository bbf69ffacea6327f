"""A training-time class swap: object classes of a generated example replaced by other classes of the domain, in
its text and its gold subgoals alike, so the model must copy the class from the dialog (docs/subgoal-predictor.md,
Round 11).

The rule, all from the domain's data: a class named by the example's subgoals is swapped when the text names it
too (a class only the future holds, such as an incidental placement, cannot be copied from the text) and it is a
plain class (no semantic class or special patient anywhere in the subgoals: such examples stay as they are), neither a
tool of a predicate (knives, sinks, pans, appliances, the watering vessels) nor a whole or slice of the slicing
table, and every subgoal naming it as a patient has a predicate of one state (`isPickedUp`, `isClean`, filling,
emptying, cooking) or is the placement. Its replacement is drawn among the classes of the same kind (pickupable
for pickupable, a fixture for a fixture) that the example's text does not name, that afford each such state, and
that fit every placement of the example with the other replacements (the destination is one of the patient's
receptacles, and the subgoal passes `check_subgoal` and the model's vocabulary). Every word form of a swapped class
in the text (the ontology's words, their plural, the commander's synonyms in `dialog_words.json`) becomes the
replacement's, in the same number and capitalisation.
"""

from __future__ import annotations

import logging
import random
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from danli_plan.agent.dialog_rules import dialog_words, object_words
from danli_plan.domain import DomainSpec
from danli_plan.errors import DanliError
from danli_plan.subgoal import Subgoal, check_subgoal
from danli_plan.verbalise import plural
from learned.examples import Example
from learned.vocabulary import SubgoalVocabulary

log = logging.getLogger(__name__)
KINDS = ("pickupable", "receptacle")
"""A swappable class affords one of these; its replacement affords pickupable exactly when it does."""


@dataclass(frozen=True)
class ClassWords:
    """Each word form of the domain's classes in text: form -> (class, plural), matched longest first."""

    forms: Mapping[str, tuple[str, bool]]
    pattern: re.Pattern[str]

    def classes_in(self, text: str) -> set[str]:
        return {self.forms[m.group(0).lower()][0] for m in self.pattern.finditer(text)}

    def replaced(self, text: str, mapping: Mapping[str, str], domain: DomainSpec) -> str:
        """`text` with every form of a class of `mapping` written as its replacement's, in the same number."""
        def swap(match: re.Match[str]) -> str:
            found = match.group(0)
            name, many = self.forms[found.lower()]
            if name not in mapping:
                return found
            words = domain.ontology.classes[mapping[name]].words
            words = plural(words) if many else words
            return words[0].upper() + words[1:] if found[0].isupper() else words
        return self.pattern.sub(swap, text)


def class_words(domain: DomainSpec) -> ClassWords:
    classes = domain.ontology.classes
    forms = {word: (name, word != classes[name].words) for word, name in object_words(domain).items()}
    for word, name in dialog_words(domain).items():
        if name in domain.ontology.classes:
            singular = {w for w, (n, many) in forms.items() if n == name and not many}
            forms.setdefault(word, (name, any(word == plural(w) for w in singular)))
    alternatives = "|".join(re.escape(w) for w in sorted(forms, key=len, reverse=True))
    return ClassWords(forms, re.compile(rf"(?<![a-z0-9])(?:{alternatives})(?![a-z0-9])", re.IGNORECASE))


def swappable_classes(domain: DomainSpec) -> tuple[str, ...]:
    """The classes the swap may replace or use, sorted: not tools, not slicing wholes or slices, of a kind."""
    tools = {t for spec in domain.predicates.values() for t in (*spec.tools, *(x for ts in spec.tools_for.values() for x in ts))}
    sliced = {name for spec in domain.slices.values() for name in (spec.whole, spec.slice)}
    return tuple(sorted(name for name, cls in domain.ontology.classes.items()
                        if not cls.structural and cls.words and name not in tools | sliced and cls.affordances & set(KINDS)))


def _state_affordance(predicate: str, domain: DomainSpec) -> str | None:
    """The affordance a patient of `predicate` needs, when the predicate is one state (or the placement)."""
    if predicate == domain.fact("parent"):
        return "pickupable"
    spec = domain.predicates[predicate]
    if len(spec.goal) != 1 or spec.recovery_only:
        return None
    return domain.ontology.state_affordances.get(spec.goal[0].predicate)


def _mapped(subgoal: Subgoal, mapping: Mapping[str, str]) -> Subgoal:
    destination = mapping.get(subgoal.destination, subgoal.destination) if subgoal.destination else None
    return Subgoal(mapping.get(subgoal.patient, subgoal.patient), subgoal.predicate, destination)


@dataclass(frozen=True)
class ClassSwap:
    """The swap of one domain: its word forms and the classes it may replace or use."""

    domain: DomainSpec
    vocabulary: SubgoalVocabulary
    words: ClassWords
    pool: tuple[str, ...]

    @classmethod
    def of(cls, domain: DomainSpec, vocabulary: SubgoalVocabulary) -> ClassSwap:
        return cls(domain, vocabulary, class_words(domain), swappable_classes(domain))

    def mapping(self, example: Example, rng: random.Random) -> dict[str, str]:
        """The classes of `example` to replace and their replacements, by the rule of the module's docstring."""
        ontology = self.domain.ontology
        subgoals = (*example.completed, *example.future)
        names = list(dict.fromkeys(n for s in subgoals for n in (s.patient, s.destination) if n))
        if any(n not in ontology.classes for n in names):
            return {}
        named = self.words.classes_in(example.text)
        taken = named | set(names)
        mapping: dict[str, str] = {}
        for name in names:
            involved = [s for s in subgoals if name in (s.patient, s.destination)]
            if name not in self.pool or name not in named or not all(self._fits(_mapped(s, mapping)) for s in involved):
                continue
            kind = ontology.affords(name, "pickupable")
            options = [c for c in self.pool if c not in taken and ontology.affords(c, "pickupable") == kind
                       and all(self._fits(_mapped(s, {**mapping, name: c})) for s in involved)]
            if options:
                mapping[name] = rng.choice(options)
                taken.add(mapping[name])
        return mapping

    def swapped(self, example: Example, mapping: Mapping[str, str]) -> Example:
        """The example with the classes of `mapping` replaced in its text and its subgoals."""
        if not mapping:
            return example
        return Example(example.source, self.words.replaced(example.text, mapping, self.domain),
                       tuple(_mapped(s, mapping) for s in example.completed), tuple(_mapped(s, mapping) for s in example.future))

    def _fits(self, subgoal: Subgoal) -> bool:
        """Whether a swapped subgoal is one the data could hold: valid, nameable, its patient affords its state
        and its destination is one of the patient's receptacles."""
        try:
            check_subgoal(subgoal, self.domain)
        except DanliError:
            return False
        ontology = self.domain.ontology
        need = _state_affordance(subgoal.predicate, self.domain)
        patient_ok = need is not None and ontology.affords(subgoal.patient, need)
        placed_ok = subgoal.destination is None or subgoal.destination in ontology.classes[subgoal.patient].receptacles
        return self.vocabulary.knows(subgoal) and patient_ok and placed_ok


def swap_classes(examples: Sequence[Example], probability: float, seed: int | str, domain: DomainSpec,
                 vocabulary: SubgoalVocabulary) -> list[Example]:
    """Each example swapped with `probability`, by a draw seeded by (seed, its file, its copy number), so the same
    data and seed give the same swaps (training seeds each epoch's draw by the run's seed and the epoch); the
    others are returned as they are."""
    if probability <= 0:
        return list(examples)
    swap = ClassSwap.of(domain, vocabulary)
    copies: dict[str, int] = {}
    out = []
    for example in examples:
        copies[example.source] = copies.get(example.source, -1) + 1
        rng = random.Random(f"{seed}:{example.source}:{copies[example.source]}")
        out.append(swap.swapped(example, swap.mapping(example, rng)) if rng.random() < probability else example)
    log.info("class swap: %d of %d training examples swapped", sum(a is not b for a, b in zip(out, examples, strict=True)), len(out))
    return out
