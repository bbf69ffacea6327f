"""Subgoal coreference: predicted subgoals name classes (`Plate isClean`, then `BreadSliced
parentReceptacles Plate`), but a person means the plate just rinsed and the slice just toasted. The agent
remembers which instances achieved its earlier subgoals and binds later mentions of their classes to them.

A patient binds to an instance that achieved an earlier subgoal of another predicate (the same predicate
again means "another one": clean all mugs); each instance serves one later subgoal of a predicate and
destination. A destination binds to the latest instance of its classes that achieved an earlier subgoal,
or else to the receptacle an earlier placement of the same destination used (put all forks in one drawer).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from danli_plan.agent.memory import WorldMemory
from danli_plan.domain import DomainSpec
from danli_plan.subgoal import Subgoal, instance_class


@dataclass
class Coreference:
    """The agent's record of which instances achieved which subgoals, in order."""

    domain: DomainSpec
    achieved: list[tuple[Subgoal, str]] = field(default_factory=list)
    used: set[tuple[str, str | None, str]] = field(default_factory=set)
    placed_in: dict[str, str] = field(default_factory=dict)
    """Destination name -> the receptacle instance an earlier placement used."""

    def record(self, subgoal: Subgoal, instances: frozenset[str], memory: WorldMemory) -> None:
        for ident in sorted(instances):
            self.achieved.append((subgoal, ident))
            if subgoal.destination and not instance_class(subgoal.destination):
                parents = memory.instances[ident].parents if ident in memory.instances else ()
                if parents:
                    self.placed_in[subgoal.destination] = parents[0]

    def bind(self, subgoal: Subgoal, memory: WorldMemory) -> Subgoal:
        """The subgoal with its patient and destination bound to instances where the history says so."""
        patient = self._patient(subgoal, memory)
        destination = self._destination(subgoal, memory)
        return Subgoal(patient, subgoal.predicate, destination)

    def _classes(self, name: str) -> frozenset[str]:
        special = self.domain.special_patients.get(name)
        if special is not None and name not in self.domain.ontology.classes:
            return frozenset({special[0].class_name})
        if name in self.domain.ontology.classes or name in self.domain.ontology.semantic_classes:
            return frozenset(self.domain.ontology.members(name))
        return frozenset()

    def _alive(self, ident: str, memory: WorldMemory) -> bool:
        return ident in memory.instances and ident not in memory.excluded

    def _patient(self, subgoal: Subgoal, memory: WorldMemory) -> str:
        if instance_class(subgoal.patient) or subgoal.predicate == "isClear":
            return subgoal.patient
        classes = self._classes(subgoal.patient)
        special = self.domain.special_patients.get(subgoal.patient)
        if special is not None and len(special) > 1:
            return subgoal.patient
        for earlier, ident in reversed(self.achieved):
            key = (subgoal.predicate, subgoal.destination, ident)
            if (earlier.predicate != subgoal.predicate and key not in self.used and self._alive(ident, memory)
                    and memory.instances[ident].class_name in classes):
                self.used.add(key)
                return ident
        return subgoal.patient

    def _destination(self, subgoal: Subgoal, memory: WorldMemory) -> str | None:
        destination = subgoal.destination
        if destination is None or instance_class(destination):
            return destination
        classes = self._classes(destination)
        for _, ident in reversed(self.achieved):
            if self._alive(ident, memory) and memory.instances[ident].class_name in classes:
                return ident
        earlier = self.placed_in.get(destination)
        if earlier is None or not self._alive(earlier, memory) or memory.instances[earlier].class_name in self.single_slot:
            return destination
        return earlier

    @property
    def single_slot(self) -> frozenset[str]:
        return self.domain.class_facts.get(self.domain.facts.get("single_slot", ""), frozenset())
