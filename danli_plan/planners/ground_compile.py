"""Compile danli's grounding for an engine: conditional effects split per ground action, negative conditions
replaced by complement atoms, a disjunctive goal turned into goal actions, costs kept or dropped.

Splitting a ground action's conditional effects on the atoms of their conditions is exponential in those atoms,
unified-planning's lifted compilation is exponential in the lifted ones (2^21 variants on a 30-object
household problem). After grounding, three simplifications keep the split small: atoms no reachable action
changes are constants, effect conditions decided by the precondition are folded in, and a delete of `p`
conditioned on `p` is a plain delete. Each variant keeps the lifted action's name, so a plan maps back to the
lifted problem and validates there.
"""

from __future__ import annotations

import re
from collections import Counter
from dataclasses import dataclass, field

import networkx as nx

from danli_plan.pddl.grounder import Condition, GroundAction, GroundEffect, GroundTask, dnf
from danli_plan.pddl.syntax import Atom
from danli_plan.planners.features import Feature

MAX_VARIANTS = 4096
"""Variants of one step beyond which the split gives up (the engine cannot take this problem)."""
CHAIN_ABOVE = 64
"""Variants of a plain split beyond which an action becomes a chain of steps, one per group of effects."""
FREE_ATOM = Atom("free", ())
"""True between actions; false while a chain of steps runs (every action and the goal need it)."""

GOAL_ATOM = Atom("goal-reached", ())


class SplitTooLarge(ValueError):
    """A ground action whose conditional effects split into more than MAX_VARIANTS variants."""


@dataclass(frozen=True)
class CompiledAction:
    name: str
    """Unique in the compiled task: the ground action's words joined by `_`, with `__N` for its variants."""
    lifted: str | None
    """`goto start mug_0`: the action of the original problem; None for a goal action."""
    precondition: Condition
    effects: tuple[GroundEffect, ...]
    cost: int


@dataclass(frozen=True)
class CompiledTask:
    """A ground task an engine can read: every atom it mentions, the initial state, actions, a conjunctive goal."""

    atoms: tuple[Atom, ...]
    init: frozenset[Atom]
    actions: tuple[CompiledAction, ...]
    goal: Condition
    compiled: tuple[Feature, ...]
    """Features compiled away (ACTION_COSTS: costs dropped)."""
    notes: tuple[str, ...] = field(default=())

    def lifted_plan(self, names: list[str]) -> list[str]:
        """The compiled actions' names as `(action arg ...)` steps of the original problem, goal actions left out."""
        by_name = {a.name: a.lifted for a in self.actions}
        return [f"({by_name[n]})" for n in names if by_name[n] is not None]


def compile_ground(task: GroundTask, supported: frozenset[Feature]) -> CompiledTask:
    """`task` (whose goal is not decided) compiled for an engine that reads `supported` (a SplitTooLarge
    error when an action's conditional effects are too many to split)."""
    assert not isinstance(task.goal, bool)
    constants = _constants(task)
    actions = [a for a in (_fold(a, constants) for a in task.actions) if a is not None]
    split_all = Feature.CONDITIONAL_EFFECTS not in supported
    variants: list[tuple[GroundAction, str | None]] = []
    for n, action in enumerate(actions):
        parts = _variants(action, FREE_ATOM, f"step-{n}") if split_all or _conflicting(action) else [(action, True)]
        variants += [(part, action.name if first else None) for part, first in parts]
    chained = any(lifted is None for _, lifted in variants)
    compiled: list[Feature] = []
    notes: list[str] = []
    if split_all:
        compiled.append(Feature.CONDITIONAL_EFFECTS)
        notes.append(f"{len(actions)} ground actions split into {len(variants)} without conditional effects"
                     + (" (the largest as chains of steps)" if chained else ""))
    keep_costs = Feature.ACTION_COSTS in supported
    names = _Names()
    needs: Condition = ((FREE_ATOM, True),) if chained else ()
    result = [CompiledAction(names.unique(a.name), lifted,
                             a.precondition + (needs if lifted is not None and (FREE_ATOM, True) not in a.precondition else ()),
                             _resolved(a.effects), round(a.cost) if keep_costs else 0)
              for a, lifted in variants]
    goals = [g + needs for g in (_reduce(c, constants) for c in dnf(task.goal)) if g is not None]
    goal: Condition = goals[0] if len(goals) == 1 else ((GOAL_ATOM, True),)
    if len(goals) > 1:
        compiled.append(Feature.DISJUNCTIVE_CONDITIONS)
        notes.append(f"a goal of {len(goals)} disjuncts compiled into goal actions")
        result += [CompiledAction(f"reach-goal-{i}", None, g, (GroundEffect((), GOAL_ATOM, True),), 0) for i, g in enumerate(goals)]
    if not keep_costs:
        compiled.append(Feature.ACTION_COSTS)
        notes.append("action costs dropped")
    init = (task.init - constants.keys()) | ({FREE_ATOM} if chained else set())
    if Feature.NEGATIVE_CONDITIONS not in supported:
        result, goal, init = _complements(result, goal, init)
        compiled.append(Feature.NEGATIVE_CONDITIONS)
        notes.append("negative conditions compiled into complement atoms")
    atoms = sorted({atom for a in result for atom, _ in a.precondition} | {e.atom for a in result for e in a.effects}
                   | {atom for a in result for e in a.effects for atom, _ in e.conditions} | {atom for atom, _ in goal}, key=str)
    return CompiledTask(tuple(atoms), frozenset(init) & set(atoms), tuple(result), goal, tuple(compiled), tuple(notes))


def _constants(task: GroundTask) -> dict[Atom, bool]:
    """Atoms no action changes, with their value: true in the initial state and never deleted, or false and never added."""
    added = {e.atom for a in task.actions for e in a.effects if e.value}
    deleted = {e.atom for a in task.actions for e in a.effects if not e.value}
    mentioned = {atom for a in task.actions for atom, _ in a.precondition} | {atom for a in task.actions for e in a.effects
                                                                                for atom, _ in e.conditions}
    constants = {atom: True for atom in task.init if atom not in deleted}
    constants.update({atom: False for atom in mentioned | deleted if atom not in task.init and atom not in added})
    return constants


def _reduce(condition: Condition, known: dict[Atom, bool]) -> Condition | None:
    """The literals `known` does not decide, or None when it contradicts one."""
    kept = []
    for atom, value in condition:
        if atom in known:
            if known[atom] != value:
                return None
        else:
            kept.append((atom, value))
    return tuple(kept)


def _fold(action: GroundAction, constants: dict[Atom, bool]) -> GroundAction | None:
    """The action with constants and its own precondition folded into every effect condition; None when never applicable."""
    pre = _reduce(action.precondition, constants)
    if pre is None:
        return None
    known = {**constants, **dict(pre)}
    effects = []
    for effect in action.effects:
        if effect.atom in constants:
            continue
        own = tuple(c for c in effect.conditions if not (not effect.value and c == (effect.atom, True)))  # deleting a false atom is a no-op
        conditions = _reduce(own, known)
        if conditions is not None:
            effects.append(GroundEffect(conditions, effect.atom, effect.value))
    return GroundAction(action.name, pre, tuple(effects), action.cost)


def _conflicting(action: GroundAction) -> bool:
    """Whether the action may both add and delete an atom under some condition (engines disagree on what happens)."""
    values: dict[Atom, set[bool]] = {}
    conditional: set[Atom] = set()
    for effect in action.effects:
        values.setdefault(effect.atom, set()).add(effect.value)
        if effect.conditions:
            conditional.add(effect.atom)
    return any(len(v) == 2 and atom in conditional for atom, v in values.items())


def _split(action: GroundAction) -> list[GroundAction]:
    """Variants of the action without conditional effects: one per truth assignment to the condition atoms that
    tells the effects apart, each with that assignment added to its precondition."""
    leaves: list[GroundAction] = []

    def branch(assumed: Condition, effects: tuple[GroundEffect, ...]) -> None:
        counts = Counter(atom for e in effects for atom, _ in e.conditions)
        if not counts:
            leaves.append(GroundAction(action.name, action.precondition + assumed, effects, action.cost))
            if len(leaves) > MAX_VARIANTS:
                raise SplitTooLarge(f"`{action.name}`: its conditional effects split into more than {MAX_VARIANTS} variants")
            return
        atom = counts.most_common(1)[0][0]
        for value in (True, False):
            kept = []
            for effect in effects:
                conditions = _reduce(effect.conditions, {atom: value})
                if conditions is not None:
                    kept.append(GroundEffect(conditions, effect.atom, effect.value))
            branch((*assumed, (atom, value)), tuple(kept))

    branch((), action.effects)
    return leaves


def _steps(effects: tuple[GroundEffect, ...]) -> list[tuple[GroundEffect, ...]]:
    """The effects in an order of steps that gives their simultaneous result when each step reads the state the
    previous one left: a step that reads an atom comes before one that writes it, a delete of an atom before an
    add of it (an add wins); effects that must see each other's state (a cycle) share a step. Consecutive
    effects share a step while its split stays at most CHAIN_ABOVE variants."""
    graph = nx.DiGraph()
    graph.add_nodes_from(range(len(effects)))
    writers: dict[Atom, list[int]] = {}
    for j, effect in enumerate(effects):
        writers.setdefault(effect.atom, []).append(j)
    for i, effect in enumerate(effects):
        for atom, _ in effect.conditions:
            graph.add_edges_from((i, j) for j in writers.get(atom, ()) if j != i)
        if not effect.value:
            graph.add_edges_from((i, j) for j in writers[effect.atom] if effects[j].value)
    components = nx.condensation(graph)
    steps: list[list[GroundEffect]] = []
    atoms: list[set[Atom]] = []
    for node in nx.lexicographical_topological_sort(components, key=lambda n: min(components.nodes[n]["members"])):
        group = [effects[i] for i in sorted(components.nodes[node]["members"])]
        reads = {atom for e in group for atom, _ in e.conditions}
        if steps and 2 ** len(atoms[-1] | reads) <= CHAIN_ABOVE:
            steps[-1] += group
            atoms[-1] |= reads
        else:
            steps.append(group)
            atoms.append(reads)
    return [tuple(step) for step in steps]


def _variants(action: GroundAction, free: Atom, stage: str) -> list[tuple[GroundAction, bool]]:
    """The action without conditional effects, as (action, is_first) pairs: its plain split when that is
    small, otherwise a chain of steps (see `_steps`) that runs while `free` is false, the first step holding
    the precondition and the cost."""
    if 2 ** len({atom for e in action.effects for atom, _ in e.conditions}) <= CHAIN_ABOVE:
        return [(a, True) for a in _split(action)]
    steps = _steps(action.effects)
    if len(steps) == 1:
        return [(a, True) for a in _split(action)]
    marks = [Atom(f"{stage}-{i}", ()) for i in range(1, len(steps))]
    chain: list[tuple[GroundAction, bool]] = []
    for i, group in enumerate(steps):
        after = marks[i] if i < len(marks) else free
        if i == 0:
            head = GroundAction(action.name, (*action.precondition, (free, True)),
                                (GroundEffect((), free, False), *group, GroundEffect((), after, True)), action.cost)
        else:
            head = GroundAction(f"{action.name} step {i}", ((marks[i - 1], True),),
                                (GroundEffect((), marks[i - 1], False), *group, GroundEffect((), after, True)), 0)
        chain += [(a, i == 0) for a in _split(head)]
    return chain


def _resolved(effects: tuple[GroundEffect, ...]) -> tuple[GroundEffect, ...]:
    """Unconditional effects without repeats, an add winning over a delete of the same atom (as PDDL says)."""
    adds = {e.atom for e in effects if e.value and not e.conditions}
    seen: set[tuple[Condition, Atom, bool]] = set()
    kept = []
    for e in effects:
        key = (e.conditions, e.atom, e.value)
        if key not in seen and not (not e.value and not e.conditions and e.atom in adds):
            seen.add(key)
            kept.append(e)
    return tuple(kept)


def _complement(atom: Atom) -> Atom:
    return Atom(f"not-{atom.predicate}", atom.args)


def _complements(actions: list[CompiledAction], goal: Condition, init: frozenset[Atom]
                 ) -> tuple[list[CompiledAction], Condition, frozenset[Atom]]:
    """Every negative condition `(not p)` becomes `not-p`, an atom every effect on `p` keeps opposite to `p`."""
    negative = {atom for a in actions for atom, v in a.precondition if not v} | {atom for atom, v in goal if not v}
    negative |= {atom for a in actions for e in a.effects for atom, v in e.conditions if not v}

    def positive(condition: Condition) -> Condition:
        return tuple((_complement(atom), True) if not v else (atom, v) for atom, v in condition)

    result = []
    for a in actions:
        effects = [GroundEffect(positive(e.conditions), e.atom, e.value) for e in a.effects]
        effects += [GroundEffect(positive(e.conditions), _complement(e.atom), not e.value) for e in a.effects if e.atom in negative]
        result.append(CompiledAction(a.name, a.lifted, positive(a.precondition), _resolved(tuple(sorted(effects, key=lambda e: e.value))),
                                     a.cost))
    complements = {_complement(atom) for atom in negative if atom not in init}
    return result, positive(goal), init | complements


class _Names:
    """Readable unique names for ground actions: `goto_start_mug_0`, then `goto_start_mug_0__1` for its next variant, ..."""

    def __init__(self) -> None:
        self.used: set[str] = set()

    def unique(self, ground_name: str) -> str:
        base = re.sub(r"[^a-z0-9_-]", "_", ground_name.lower().replace(" ", "_"))
        name, n = base, 0
        while name in self.used:
            n += 1
            name = f"{base}__{n}"
        self.used.add(name)
        return name
