"""The output vocabularies of the structure-out decoder: predicates, patients and destinations of a domain.

The predicate head has two extra symbols: `[FUTURE]` (the completed subgoals end, the future ones begin) and
`[END]`. The destination head has `[NONE]` for predicates without a destination. Every choice the heads can
make, masked as `SubgoalVocabulary.allowed` says, is a subgoal that `check_subgoal` accepts.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass

from danli_plan.domain import DomainSpec
from danli_plan.subgoal import Subgoal

FUTURE = "[FUTURE]"
END = "[END]"
NONE = "[NONE]"


@dataclass(frozen=True)
class SubgoalVocabulary:
    """Names in a fixed order; the index of a name is its class in the corresponding head."""

    predicates: tuple[str, ...]
    patients: tuple[str, ...]
    destinations: tuple[str, ...]
    with_destination: frozenset[str]

    @staticmethod
    def of(domain: DomainSpec) -> SubgoalVocabulary:
        """The domain's subgoal predicates (not the recovery-only ones), every class, semantic class and special
        patient as a patient, and every receptacle class or group with a receptacle member as a destination."""
        ontology = domain.ontology
        predicates = tuple(n for n, p in domain.predicates.items() if not p.recovery_only)
        patients = tuple(sorted([*ontology.classes, *ontology.semantic_classes, *domain.special_patients]))
        groups = [*ontology.classes, *ontology.semantic_classes]
        destinations = tuple(sorted(n for n in groups if any(ontology.affords(c, "receptacle") for c in ontology.members(n))))
        return SubgoalVocabulary((*predicates, FUTURE, END), patients, (NONE, *destinations),
                                 frozenset(n for n in predicates if domain.predicates[n].destination))

    def fingerprint(self) -> str:
        """A hash of the three vocabularies: a model works only with the ontology it was trained on."""
        text = json.dumps([self.predicates, self.patients, self.destinations, sorted(self.with_destination)])
        return hashlib.sha256(text.encode()).hexdigest()[:16]

    def to_dict(self) -> dict[str, list[str]]:
        return {"predicates": list(self.predicates), "patients": list(self.patients),
                "destinations": list(self.destinations), "with_destination": sorted(self.with_destination)}

    def labels(self, subgoal: Subgoal) -> tuple[int, int, int]:
        """(predicate, patient, destination) class indices of a checked subgoal."""
        return (self.predicates.index(subgoal.predicate), self.patients.index(subgoal.patient),
                self.destinations.index(subgoal.destination or NONE))

    def subgoal(self, predicate: int, patient: int, destination: int) -> Subgoal:
        name = self.predicates[predicate]
        place = self.destinations[destination] if name in self.with_destination else None
        return Subgoal(self.patients[patient], name, place)

    def knows(self, subgoal: Subgoal) -> bool:
        return (subgoal.predicate in self.predicates[:-2] and subgoal.patient in self.patients
                and (subgoal.destination or NONE) in self.destinations)
