"""A small cache of what grounding derives from the domain, the objects and the static facts alone.

A replan on the same objects (after a failed action, a search that found nothing new, the same subgoal planned
again) changes only the fluents (where the agent is, what it holds) and the distances from its pose, so the
actions instantiated against the static facts can be reused and only relaxed reachability and the costs are
redone (see `grounder.Grounder.ground`). Pruning keeps the instances nearest the agent, so a replan after it
moved often has other objects and grounds afresh.
"""

from __future__ import annotations

from collections import OrderedDict
from dataclasses import dataclass
from typing import Generic, TypeVar

from danli_plan.pddl.syntax import Atom, Domain

T = TypeVar("T")


@dataclass(frozen=True)
class StaticKey:
    """What the instantiation reads: the domain (by identity), the objects with their types, the static facts."""

    domain_id: int
    objects: tuple[tuple[str, str], ...]
    statics: frozenset[Atom]


class StaticCache(Generic[T]):
    """The last `capacity` static groundings, least recently used first out; an entry keeps its domain alive,
    so that the domain's identity in a key is never reused by another domain."""

    def __init__(self, capacity: int = 16) -> None:
        self.capacity = capacity
        self._entries: OrderedDict[StaticKey, tuple[Domain, T]] = OrderedDict()
        self.hits = 0
        self.misses = 0

    @staticmethod
    def key(domain: Domain, objects: dict[str, str], statics: frozenset[Atom]) -> StaticKey:
        return StaticKey(id(domain), tuple(sorted(objects.items())), statics)

    def get(self, key: StaticKey) -> T | None:
        entry = self._entries.get(key)
        if entry is None:
            self.misses += 1
            return None
        self._entries.move_to_end(key)
        self.hits += 1
        return entry[1]

    def put(self, key: StaticKey, domain: Domain, value: T) -> None:
        self._entries[key] = (domain, value)
        self._entries.move_to_end(key)
        while len(self._entries) > self.capacity:
            self._entries.popitem(last=False)

    def clear(self) -> None:
        self._entries.clear()
        self.hits = self.misses = 0
