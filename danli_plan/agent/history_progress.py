"""What a driver's action history achieved, as subgoals, read from the action records alone (no world state):
the objects sliced, cleaned, cooked, filled with coffee or water, where each object was last placed, and what
is held at the end.

An object gains a predicate's state when an appliance that is a tool of the predicate (danli's domain,
`predicates.*.tools`) is switched on while the object sits in a receptacle that is such a tool (a plate in the
sink basin when a faucet runs, a bread slice in the toaster, a potato slice in a pan on a burner), or when it
is taken out of a switchable receptacle tool again (a toaster that was already on). It approximates what
TEACh's state changes record, for instances that carry no world state.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from danli_plan.domain import DomainSpec
from danli_plan.environment import INTERACTION_ACTIONS
from danli_plan.errors import InstanceTextError
from danli_plan.subgoal import Subgoal
from danli_plan.teach.goals import BASINS
from danli_plan.verbalise import object_class

EFFECT_PREDICATES = ("isClean", "simbotIsFilledWithCoffee", "isCooked")
"""Predicates whose state an appliance gives the objects in a receptacle (checked in this order)."""
PLACE = "parentReceptacles"


@dataclass(frozen=True)
class HistoryProgress:
    """The subgoals the history achieved (in the order they happened; a placement is each object's last one),
    and the class of the object held at the end (None when the hands are empty)."""

    achieved: tuple[Subgoal, ...]
    held: str | None


def history_progress(actions: Sequence[Mapping[str, Any]], domain: DomainSpec) -> HistoryProgress:
    """Replay the interaction records of a driver's history (`action_name`, `oid`) symbolically."""
    tracker = _Tracker(domain)
    for n, action in enumerate(actions):
        if not isinstance(action, Mapping):
            raise InstanceTextError(f"driver_action_history[{n}]: expected an action record ({{\"action_name\": ..., "
                                    f"\"oid\": ...}}), found {action!r}"[:200])
        kind, oid = action.get("action_name"), action.get("oid")
        if kind in INTERACTION_ACTIONS and isinstance(oid, str) and oid:
            tracker.step(str(kind), oid)
    return tracker.progress()


class _Tracker:
    def __init__(self, domain: DomainSpec) -> None:
        self.domain = domain
        self.classes = frozenset(domain.ontology.classes)
        self.held: str | None = None
        self.inside: dict[str, str] = {}
        """objectId -> the receptacle it was last placed in (by this history)."""
        self.placed_at: dict[str, int] = {}
        self.on: set[str] = set()
        self.states: dict[tuple[str, str], int] = {}
        """(objectId, predicate) -> the step it was achieved at."""
        self.time = 0

    def class_of(self, oid: str) -> str:
        name = object_class(oid, self.classes)
        return BASINS.get(name, name)

    def step(self, kind: str, oid: str) -> None:
        self.time += 1
        if kind == "Pickup":
            self._taken_out(oid)
            self.held = oid
            self.inside.pop(oid, None)
        elif kind == "Place" and self.held is not None:
            self.inside[self.held], self.placed_at[self.held] = oid, self.time
            self.held = None
            self._apply()
        elif kind == "Slice":
            self._achieve(oid, "isSliced")
        elif kind == "ToggleOn":
            self.on.add(oid)
            self._apply()
        elif kind == "ToggleOff":
            self.on.discard(oid)
        elif kind == "Pour" and self.held is not None and self.domain.ontology.affords(self.class_of(oid), "fillable"):
            self._achieve(oid, "isFilledWithLiquid")

    def _achieve(self, oid: str, predicate: str) -> None:
        self.states.setdefault((oid, predicate), self.time)

    def _chain(self, oid: str) -> list[str]:
        """The receptacles an object is in, innermost first (a slice in a pan on a burner)."""
        chain: list[str] = []
        while oid in self.inside and len(chain) < 4:
            oid = self.inside[oid]
            chain.append(oid)
        return chain

    def _gains(self, oid: str, predicate: str, chain: Sequence[str], switched: set[str]) -> bool:
        """Whether `oid` in `chain` gets the predicate's state from an appliance in `switched`."""
        cls = self.class_of(oid)
        spec = self.domain.predicates.get(predicate)
        affordance = self.domain.ontology.state_affordances.get("isDirty" if predicate == "isClean" else predicate)
        if spec is None or affordance is None or not self.domain.ontology.affords(cls, affordance):
            return False
        tools = set(spec.tools_of(cls))
        if not any(self.class_of(r) in tools for r in chain):
            return False
        return any(self.class_of(s) in tools for s in switched)

    def _apply(self) -> None:
        """Give every placed object the states of the appliances now on around it."""
        for oid in list(self.inside):
            chain = self._chain(oid)
            for predicate in EFFECT_PREDICATES:
                if self._gains(oid, predicate, chain, self.on):
                    self._achieve(oid, predicate)
                    break

    def _taken_out(self, oid: str) -> None:
        """An object taken out of a switchable receptacle tool (a toaster already on) has its state."""
        receptacle = self.inside.get(oid)
        if receptacle is not None and self.domain.ontology.affords(self.class_of(receptacle), "toggleable"):
            for predicate in EFFECT_PREDICATES:
                if self._gains(oid, predicate, [receptacle], {receptacle}):
                    self._achieve(oid, predicate)
                    break

    def progress(self) -> HistoryProgress:
        """The achieved subgoals; a whole's placement is left out once it is sliced (its slices hold it now),
        and the held object ends the list as `isPickedUp`, as TEACh's annotation has them."""
        sliced = {oid for oid, predicate in self.states if predicate == "isSliced"}
        events = [(t, Subgoal(self.class_of(oid), predicate)) for (oid, predicate), t in self.states.items()]
        events += [(self.placed_at[oid], Subgoal(self.class_of(oid), PLACE, self.class_of(r)))
                   for oid, r in self.inside.items() if oid not in sliced]
        events.sort(key=lambda e: e[0])
        held = self.class_of(self.held) if self.held else None
        return HistoryProgress(tuple(s for _, s in events) + ((Subgoal(held, "isPickedUp"),) if held else ()), held)
