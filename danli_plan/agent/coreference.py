"""Subgoal coreference: predicted subgoals name classes (`PotatoSliced isCooked`, `Bowl isClean`, then
`PotatoSliced parentReceptacles Bowl`), but a person means the slices just cooked and the bowl just rinsed.
The agent remembers which instances achieved earlier subgoals (its own, and those the action history shows
done) and binds later mentions to them.

- A patient binds to an instance that achieved an earlier subgoal of another predicate (the same predicate
  again means "another one": clean all the mugs); each instance serves one later subgoal. Without such an
  instance in view, a patient whose class had an earlier subgoal becomes the domain's special patient for
  that state (`PotatoSliced` after `PotatoSliced isCooked` is `CookedPotatoSlice`), so the planner picks a
  cooked one.
- A destination binds to the latest instance of its classes that achieved an earlier subgoal, else to the
  receptacle an earlier placement of the same destination used where one instance takes all: a dish the parts
  are gathered on (a salad's plate), or a fixed receptacle the dialog says so of (`put all forks in one
  drawer`; `shared_destinations.py`), the first of them to the one near what the dialog names (`the cabinet
  next to the coffee machine`); else, for dishes, to the nearest one the agent knows is clean (food is served
  on a clean plate). Any other class-level destination takes any instance (`every book on any countertop`):
  an object already on one is not moved.
- The history's ids are the environment's. With a perception whose ids are its own (frames), each touched id
  stands for the perceived instance of its class nearest where the environment's object was at the start
  (within MATCH_M), once the agent has seen one there; until then it binds nothing.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field

from danli_plan.agent.memory import WorldMemory
from danli_plan.agent.shared_destinations import Shared
from danli_plan.agent.subgoal_status import achieved_by
from danli_plan.domain import DomainSpec
from danli_plan.subgoal import Subgoal, instance_class
from danli_plan.world import Instance, horizontal_distance

PLACE = "parentReceptacles"
MATCH_M = 0.5
"""How far from where the history's object was a perceived instance of its class may be to stand for it (the
distance within which the grounding's own figures count an instance as found)."""
HISTORY = "history:"
"""The mark of a history id not matched yet: no perceived instance has an id that starts so."""


@dataclass
class Coreference:
    """The agent's record of which instances achieved which subgoals, in order."""

    domain: DomainSpec
    shared: Shared = field(default_factory=dict)
    """Fixed receptacle classes the dialog says one instance takes everything, with the classes it is near."""
    achieved: list[tuple[Subgoal, str]] = field(default_factory=list)
    earlier: list[Subgoal] = field(default_factory=list)
    """Every subgoal done before, achieved instance known or not."""
    used: set[tuple[str, str | None, str]] = field(default_factory=set)
    placed_in: dict[str, str] = field(default_factory=dict)
    """Destination name -> the receptacle instance an earlier placement used."""
    pending: dict[str, Instance] = field(default_factory=dict)
    """The history's ids not matched to the agent's yet (marked with HISTORY, so that none is taken for one of
    the agent's) -> the environment's instance at the start."""

    def seed(self, completed: Sequence[Subgoal], touched: Sequence[str], at: Mapping[str, Instance] | None = None) -> None:
        """Subgoals the history shows done, with the instances the driver acted on (in the order of its last
        action on each) standing for those that achieved them. With `at` (the environment's instances at the
        start, by its ids), the touched ids are not the agent's: each is matched to a perceived instance later."""
        if at is not None:
            self.pending = {HISTORY + t: at[t] for t in touched if t in at}
            touched = list(self.pending)

        def class_of(ident: str) -> str | None:
            return self.pending[ident].class_name if ident in self.pending else instance_class(ident)
        for subgoal in completed:
            classes = self.classes(subgoal.patient)
            self.earlier.append(subgoal)
            if subgoal.predicate == PLACE and subgoal.destination:
                receptacles = [t for t in touched if class_of(t) in self.classes(subgoal.destination)]
                if receptacles:
                    self.placed_in[subgoal.destination] = receptacles[-1]
                continue
            for ident in touched:
                if class_of(ident) in classes:
                    self.achieved.append((subgoal, ident))

    def match(self, memory: WorldMemory) -> None:
        """Replace each pending history id by the perceived instance of its class nearest where it was (within
        MATCH_M), nearest pairs first, each perceived instance for one history id."""
        if not self.pending:
            return
        pairs = sorted((math.dist(i.centroid, thing.centroid), ident, i.id) for ident, thing in self.pending.items()
                       if thing.centroid is not None for i in memory.of_class((thing.class_name,))
                       if i.centroid is not None and math.dist(i.centroid, thing.centroid) <= MATCH_M)
        taken: set[str] = set()
        found: dict[str, str] = {}
        for _, ident, mine in pairs:
            if ident not in found and mine not in taken:
                found[ident] = mine
                taken.add(mine)
        if not found:
            return
        self.achieved = [(subgoal, found.get(ident, ident)) for subgoal, ident in self.achieved]
        self.placed_in = {name: found.get(ident, ident) for name, ident in self.placed_in.items()}
        for ident in found:
            del self.pending[ident]

    def record(self, subgoal: Subgoal, instances: frozenset[str], memory: WorldMemory) -> None:
        self.earlier.append(subgoal)
        for ident in sorted(instances):
            self.achieved.append((subgoal, ident))
            if subgoal.destination and not instance_class(subgoal.destination):
                parents = memory.instances[ident].parents if ident in memory.instances else ()
                if parents:
                    self.placed_in[subgoal.destination] = parents[0]

    def bind(self, subgoal: Subgoal, memory: WorldMemory, holds: Callable[[Subgoal], bool] = lambda s: False) -> Subgoal:
        """The subgoal with its patient and destination bound to instances where the history says so; a
        patient for which the bound subgoal `holds` already, or that a placement's destination holds already, is passed
        over."""
        self.match(memory)
        destination = self._destination(subgoal, memory)
        return Subgoal(self._patient(subgoal, destination, memory, holds), subgoal.predicate, destination)

    def needed_state(self, subgoal: Subgoal, upcoming: Sequence[Subgoal]) -> Subgoal | None:
        """For a class-level placement of something a later placement puts things on, the state subgoal that
        later one needs of it (food is served on a clean plate: `Plate parentReceptacles DiningTable` before
        `LettuceSliced parentReceptacles Plate` needs `Plate isClean`), read from the domain's goal literals."""
        if subgoal.predicate != PLACE or subgoal.patient not in self.domain.ontology.classes:
            return None
        classes, ontology = self.classes(subgoal.patient), self.domain.ontology
        for later in upcoming:
            if later.predicate != PLACE or not later.destination or self.classes(later.destination) != classes:
                continue
            wanted = {(t.predicate, t.negated) for t in self.domain.predicates[PLACE].goal_of(self.classes(later.patient), ontology)
                      if t.args == ("?d",)}
            for name, spec in self.domain.predicates.items():
                if wanted and not spec.destination and not spec.recovery_only and wanted == {(t.predicate, t.negated) for t in spec.goal}:
                    return Subgoal(subgoal.patient, name)
        return None

    def ready(self, need: Subgoal, memory: WorldMemory) -> bool:
        """Whether an instance the agent knows is in the needed state, as achieved earlier or as seen (the
        nearest seen is recorded as achieving it)."""
        self.match(memory)
        classes = self.classes(need.patient)
        if any(earlier.predicate == need.predicate and self._alive(ident, memory) and instance_class(ident) in classes
               for earlier, ident in self.achieved):
            return True
        states = {t.predicate for t in self.domain.predicates[need.predicate].goal}
        known = [memory.instances[i] for i in sorted(achieved_by(self.domain, memory.world_state(self.domain.name), need))
                 if i in memory.instances and all(memory.knows(i, state, goal=True) for state in states)]
        if known:
            self.record(need, frozenset({memory.nearest(known).id}), memory)
        return bool(known)

    def classes(self, name: str) -> frozenset[str]:
        """The classes a subgoal's patient or destination names (a class, a semantic class, a special patient, an instance)."""
        special = self.domain.special_patients.get(name)
        if special is not None and name not in self.domain.ontology.classes:
            return frozenset({special[0].class_name})
        if name in self.domain.ontology.classes or name in self.domain.ontology.semantic_classes:
            return frozenset(self.domain.ontology.members(name))
        cls = instance_class(name)
        return frozenset({cls}) if cls else frozenset()

    def _alive(self, ident: str, memory: WorldMemory) -> bool:
        return ident in memory.instances and ident not in memory.excluded

    def _patient(self, subgoal: Subgoal, destination: str | None, memory: WorldMemory, holds: Callable[[Subgoal], bool]) -> str:
        if instance_class(subgoal.patient) or subgoal.predicate == "isClear":
            return subgoal.patient
        special = self.domain.special_patients.get(subgoal.patient)
        if special is not None and len(special) > 1:
            return subgoal.patient
        classes = self.classes(subgoal.patient)
        for earlier, ident in reversed(self.achieved):
            key = (subgoal.predicate, subgoal.destination, ident)
            if (earlier.predicate != subgoal.predicate and key not in self.used and self._alive(ident, memory)
                    and memory.instances[ident].class_name in classes and not holds(Subgoal(ident, subgoal.predicate, destination))
                    and not self._placed(ident, subgoal.predicate, destination, memory)):
                self.used.add(key)
                return ident
        return self._done_before(subgoal) if special is None else subgoal.patient

    def _placed(self, ident: str, predicate: str, destination: str | None, memory: WorldMemory) -> bool:
        """Whether the instance lies in or on what a placement names already, whatever the states the placement asks
        of that (the toast the history put on the plate is done, though a noisy frame shows the plate dirty)."""
        if predicate != PLACE or destination is None:
            return False
        classes = self.classes(destination)
        return any(p == destination or (p in memory.instances and memory.instances[p].class_name in classes)
                   for p in memory.instances[ident].parents)

    def loose(self, subgoal: Subgoal) -> Subgoal:
        """The subgoal for any instance of what it names that has the earlier subgoals of its class done (the
        toast, not any slice of bread, when the toasted slice the agent meant is lost from view)."""
        if instance_class(subgoal.patient) or subgoal.predicate == "isClear" or subgoal.patient in self.domain.special_patients:
            return subgoal
        return Subgoal(self._done_before(subgoal), subgoal.predicate, subgoal.destination)

    def _done_before(self, subgoal: Subgoal) -> str:
        """The special patient of the latest earlier subgoal of another predicate on the patient's classes (the
        patient itself when there is none)."""
        classes = self.classes(subgoal.patient)
        for earlier in reversed(self.earlier):
            name = self._special_for(earlier)
            if (name and earlier.predicate != subgoal.predicate and self.classes(earlier.patient) == classes
                    and subgoal.patient in self.domain.ontology.classes):
                return name
        return subgoal.patient

    def _special_for(self, subgoal: Subgoal) -> str | None:
        """The one-part special patient meaning "an instance of this class with this subgoal done"."""
        classes = self.classes(subgoal.patient)
        for name, parts in self.domain.special_patients.items():
            if len(parts) == 1 and parts[0].class_name in classes and parts[0].predicate == subgoal.predicate:
                return name
        return None

    def _destination(self, subgoal: Subgoal, memory: WorldMemory) -> str | None:
        destination = subgoal.destination
        if destination is None or instance_class(destination):
            return destination
        classes = self.classes(destination)
        for _, ident in reversed(self.achieved):
            if self._alive(ident, memory) and memory.instances[ident].class_name in classes:
                return ident
        earlier_place = self.placed_in.get(destination)
        one = any(self.domain.ontology.affords(c, "pickupable") for c in classes) or bool(classes & set(self.shared))
        if (one and earlier_place is not None and self._alive(earlier_place, memory)
                and memory.instances[earlier_place].class_name not in self.single_slot):
            return earlier_place
        if near := self._near(classes, memory):
            return near
        if any(self.domain.ontology.affords(c, "dirtyable") for c in classes):
            clean = [i for i in memory.of_class(classes) if memory.knows(i.id, "isDirty", goal=True) and not i.states["isDirty"]]
            if clean:
                return memory.nearest(clean).id
        return destination

    def _near(self, classes: frozenset[str], memory: WorldMemory) -> str | None:
        """The known instance of the classes nearest an instance of what the dialog says their shared one is near."""
        near = {n for cls in classes & set(self.shared) for n in self.shared[cls]}
        anchors = [i.centroid for i in memory.of_class(frozenset(near)) if i.centroid is not None]
        candidates = [i for i in memory.of_class(classes) if i.centroid is not None and i.id not in memory.excluded]
        if not anchors or not candidates:
            return None
        return min(candidates, key=lambda i: min(horizontal_distance(i.centroid, a) for a in anchors)).id  # type: ignore[arg-type]

    @property
    def single_slot(self) -> frozenset[str]:
        return self.domain.classes_of("single_slot")
