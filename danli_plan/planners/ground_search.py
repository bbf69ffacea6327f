"""A* with h^max on a small ground task, in this process: optimal plans where starting a search process costs
more than the search.

A pruned subgoal's problem grounds to tens or a few hundred actions; Fast Downward's search process takes
30 to 60 ms to start and read its task, while A* here solves most of them in a few milliseconds, and
optimally (h^max is admissible with conditional effects, negative conditions and deletes relaxed away).
States are Python integers used as bit sets of the task's fluent atoms. The search stops at a bound on the
states it expands or on the clock, and goes on where it stopped when run again, so that Fast Downward can be
started beside it on a task it has not finished quickly.
"""

from __future__ import annotations

import heapq
import time
from collections.abc import Callable
from dataclasses import dataclass
from enum import Enum

from danli_plan.pddl.grounder import Condition, GroundTask, dnf
from danli_plan.pddl.syntax import Atom

INFINITY = float("inf")
STOP_EVERY = 8
"""How often (in expanded states) `run` asks its `stop` callable."""


class SearchEnd(Enum):
    """How a search ended: a plan (optimal), no plan exists, or the bound on expansions was reached."""

    SOLVED = "solved"
    UNSOLVABLE = "unsolvable"
    GAVE_UP = "gave up"


@dataclass(frozen=True)
class SearchResult:
    end: SearchEnd
    plan: tuple[str, ...] = ()
    """Ground action names (`goto start mug_0`), in order."""
    cost: float = 0.0
    expanded: int = 0


@dataclass(frozen=True)
class _Effect:
    condition_true: int
    condition_false: int
    atom: int
    """The atom's bit."""
    value: bool


@dataclass(frozen=True)
class _Action:
    name: str
    true: int
    false: int
    effects: tuple[_Effect, ...]
    cost: float


@dataclass(frozen=True)
class _Relaxed:
    """One way of making an atom true in the relaxation: an action's positive precondition and effect
    condition, its cost, the atom added."""

    needs: tuple[int, ...]
    cost: float
    adds: int


class _Encoding:
    """Atoms as bit positions; conditions as (must be true, must be false) masks."""

    def __init__(self) -> None:
        self.index: dict[Atom, int] = {}

    def bit(self, atom: Atom) -> int:
        return 1 << self.index.setdefault(atom, len(self.index))

    def masks(self, condition: Condition) -> tuple[int, int]:
        true = false = 0
        for atom, value in condition:
            if value:
                true |= self.bit(atom)
            else:
                false |= self.bit(atom)
        return true, false


class GroundSearch:
    """A* with h^max over a ground task whose goal is a formula (not decided by the statics)."""

    def __init__(self, task: GroundTask) -> None:
        assert not isinstance(task.goal, bool)
        encoding = _Encoding()
        self.goals = [encoding.masks(c) for c in dnf(task.goal)]
        self.actions = [_Action(a.name, *encoding.masks(a.precondition),
                                tuple(_Effect(*encoding.masks(e.conditions), encoding.bit(e.atom), e.value) for e in a.effects),
                                a.cost) for a in task.actions]
        self.init = sum(encoding.bit(atom) for atom in task.init if atom in encoding.index)
        self.atoms = len(encoding.index)
        self.relaxed = [_Relaxed(_bits(a.true | e.condition_true), a.cost, e.atom.bit_length() - 1)
                        for a in self.actions for e in a.effects if e.value]
        goal_atoms = [_bits(true) for true, _ in self.goals]
        self.free_goal = any(not atoms for atoms in goal_atoms)
        self.goal_count = [len(atoms) for atoms in goal_atoms]
        self.goal_of: list[list[int]] = [[] for _ in range(self.atoms)]
        for disjunct, atoms in enumerate(goal_atoms):
            for atom in atoms:
                self.goal_of[atom].append(disjunct)
        self.need_count = [len(rule.needs) for rule in self.relaxed]
        self.rules_of: list[list[int]] = [[] for _ in range(self.atoms)]
        for index, rule in enumerate(self.relaxed):
            for atom in rule.needs:
                self.rules_of[atom].append(index)
        self.free_rules = [(rule.cost, rule.adds) for rule in self.relaxed if not rule.needs]
        self.expanded = 0
        self._queue: list[tuple[float, float, float, int]] | None = None
        """The open list, kept between calls of `run` (None before the first)."""
        self._best_g = {self.init: 0.0}
        self._parent: dict[int, tuple[int, int]] = {}

    def run(self, max_s: float = INFINITY, max_expansions: int | None = None,
            stop: Callable[[], bool] | None = None) -> SearchResult:
        """Optimal plan, no plan, or GAVE_UP after `max_s` seconds of the calling thread's CPU time, `max_expansions`
        expanded states in all, or when `stop()` (asked every `STOP_EVERY` expansions) is true; a later call goes on
        where a GAVE_UP ended. CPU time, not the wall clock: on a loaded machine the search gets as much work done
        before it gives up, so whether it answers (and with which plan) depends less on the load."""
        deadline = time.thread_time() + max_s
        limit = INFINITY if max_expansions is None else max_expansions
        if self._queue is None:
            h0 = self.heuristic(self.init)
            self._queue = [] if h0 == INFINITY else [(h0, 0.0, 0.0, self.init)]
        queue, best_g, parent = self._queue, self._best_g, self._parent
        while queue:
            _, _, g, state = queue[0]
            if g > best_g.get(state, INFINITY):
                heapq.heappop(queue)
                continue
            if self._is_goal(state):
                return SearchResult(SearchEnd.SOLVED, self._path(parent, state), g, self.expanded)
            if (self.expanded >= limit or time.thread_time() > deadline
                    or (stop is not None and self.expanded % STOP_EVERY == 0 and stop())):
                return SearchResult(SearchEnd.GAVE_UP, expanded=self.expanded)
            heapq.heappop(queue)
            self.expanded += 1
            for index, action in enumerate(self.actions):
                if state & action.true != action.true or state & action.false:
                    continue
                child = _apply(action, state)
                child_g = g + action.cost
                if child_g >= best_g.get(child, INFINITY):
                    continue
                h = self.heuristic(child)
                if h == INFINITY:
                    continue
                best_g[child] = child_g
                parent[child] = (state, index)
                heapq.heappush(queue, (child_g + h, -child_g, child_g, child))  # ties: the deeper state first
        return SearchResult(SearchEnd.UNSOLVABLE, expanded=self.expanded)

    def heuristic(self, state: int) -> float:
        """h^max: the cost of the dearest atom of the cheapest goal disjunct in the delete relaxation
        (Dijkstra over atoms: an atom popped at cost c is the last a rule needed when c is that rule's max)."""
        if self.free_goal:
            return 0.0
        unmet = list(self.need_count)
        missing = list(self.goal_count)
        settled = [False] * self.atoms
        queue = [(0.0, atom) for atom in _bits(state)] + self.free_rules
        heapq.heapify(queue)
        while queue:
            cost, atom = heapq.heappop(queue)
            if settled[atom]:
                continue
            settled[atom] = True
            for disjunct in self.goal_of[atom]:
                missing[disjunct] -= 1
                if not missing[disjunct]:
                    return cost
            for rule in self.rules_of[atom]:
                unmet[rule] -= 1
                if not unmet[rule]:
                    heapq.heappush(queue, (cost + self.relaxed[rule].cost, self.relaxed[rule].adds))
        return INFINITY

    def _is_goal(self, state: int) -> bool:
        return any(state & true == true and not state & false for true, false in self.goals)

    def _path(self, parent: dict[int, tuple[int, int]], state: int) -> tuple[str, ...]:
        names: list[str] = []
        while state in parent:
            state, index = parent[state]
            names.append(self.actions[index].name)
        return tuple(reversed(names))


def _apply(action: _Action, state: int) -> int:
    """PDDL semantics: every effect's condition on the state before; a delete and an add of one atom: the add wins."""
    added = deleted = 0
    for effect in action.effects:
        if state & effect.condition_true == effect.condition_true and not state & effect.condition_false:
            if effect.value:
                added |= effect.atom
            else:
                deleted |= effect.atom
    return (state & ~deleted) | added


def _bits(mask: int) -> tuple[int, ...]:
    """The positions of the set bits."""
    positions = []
    while mask:
        low = mask & -mask
        positions.append(low.bit_length() - 1)
        mask ^= low
    return tuple(positions)
