"""Ground a problem: static facts folded in, actions instantiated by joining on static preconditions,
and only what relaxed reachability allows kept.

Fast Downward's translator enumerates the cartesian product of every `forall` variable, which costs
seconds on household domains with nested conditional effects; binding variables one at a time against
the static facts (see `semantics.World.bindings`) costs milliseconds. The result is written as a SAS+
task by `sas.py` and searched by Fast Downward's `downward` binary.
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import product

from danli_plan.pddl.semantics import Binding, World, ground_formula
from danli_plan.pddl.syntax import (
    Action,
    And,
    Atom,
    Domain,
    Effect,
    Equals,
    ForallEffect,
    Formula,
    Imply,
    Increase,
    Literal,
    Not,
    Or,
    Problem,
    Quantified,
    When,
)

Condition = tuple[tuple[Atom, bool], ...]
"""A conjunction of ground literals: (atom, truth)."""

MAX_DNF = 4096


class ConditionTooLarge(ValueError):
    """A condition whose disjunctive normal form has more than `MAX_DNF` disjuncts (Fast Downward's translator
    handles it instead)."""


@dataclass(frozen=True)
class GroundEffect:
    conditions: Condition
    atom: Atom
    value: bool


@dataclass(frozen=True)
class GroundAction:
    name: str
    """`goto start mug_0`: the action name and its arguments."""
    precondition: Condition
    effects: tuple[GroundEffect, ...]
    cost: float


@dataclass(frozen=True)
class GroundTask:
    init: frozenset[Atom]
    actions: tuple[GroundAction, ...]
    goal: Formula | bool
    """Over fluent atoms only; True or False when statics decide it."""


def static_predicates(domain: Domain) -> set[str]:
    """Predicates no action changes."""
    changed: set[str] = set()

    def visit(effects: tuple[Effect, ...]) -> None:
        for e in effects:
            if isinstance(e, Literal):
                changed.add(e.atom.predicate)
            elif isinstance(e, (When, ForallEffect)):
                visit(e.effects)
    for action in domain.actions.values():
        visit(action.effects)
    return set(domain.predicates) - changed


class Grounder:
    """Grounds one problem; `statics` are decided by the initial state."""

    def __init__(self, domain: Domain, problem: Problem) -> None:
        self.domain, self.problem = domain, problem
        self.world = World(domain, problem)
        self.statics = static_predicates(domain)
        self.init = problem.init
        self.possible: set[Atom] | None = None
        """After grounding: the atoms relaxed exploration reaches; any other fluent atom is always false."""

    def simplify(self, formula: Formula, binding: Binding) -> Formula | bool:
        """Ground `formula` and evaluate its static parts; True/False when they decide it."""
        if isinstance(formula, Atom):
            atom = Atom(formula.predicate, tuple(binding.get(a, a) for a in formula.args))
            if atom.predicate in self.statics:
                return atom in self.init
            return atom if self.possible is None or atom in self.possible else False
        if isinstance(formula, Not):
            inner = self.simplify(formula.formula, binding)
            return (not inner) if isinstance(inner, bool) else Not(inner)
        if isinstance(formula, Equals):
            return binding.get(formula.left, formula.left) == binding.get(formula.right, formula.right)
        if isinstance(formula, Imply):
            return self.simplify(Or((Not(formula.condition), formula.consequence)), binding)
        if isinstance(formula, Quantified):
            names = [v for v, _ in formula.variables]
            lists = [self.world.objects_of(t) for _, t in formula.variables]
            parts = tuple(ground_formula(formula.formula, dict(zip(names, combo, strict=False))) for combo in product(*lists))
            return self.simplify(And(parts) if formula.quantifier == "forall" else Or(parts), binding)
        is_and = isinstance(formula, And)
        kept: list[Formula] = []
        for part in formula.parts:
            value = self.simplify(part, binding)
            if value is (not is_and):
                return not is_and
            if not isinstance(value, bool):
                kept.append(value)
        if not kept:
            return is_and
        return kept[0] if len(kept) == 1 else (And if is_and else Or)(tuple(kept))

    def ground(self) -> GroundTask:
        actions = [a for action in self.domain.actions.values() for a in self._instantiate(action)]
        actions, self.possible = _reachable(actions, self.init)
        return GroundTask(self.init, tuple(actions), self.simplify(self.problem.goal, {}))

    def _instantiate(self, action: Action) -> list[GroundAction]:
        static_parts = [p for p in _conjuncts(action.precondition) if self._is_static(p)]
        result: list[GroundAction] = []
        for binding in self.world.bindings(action.parameters, And(tuple(static_parts)), self.init, {}):
            pre = self.simplify(action.precondition, binding)
            if pre is False:
                continue
            effects: list[GroundEffect] = []
            cost = [0.0]
            self._effects(action.effects, binding, (), effects, cost)
            name = " ".join((action.name, *(binding[p] for p, _ in action.parameters)))
            ordered = tuple(sorted(effects, key=lambda e: e.value))  # deletes first: an add wins, as in PDDL
            result.extend(GroundAction(name, conj, ordered, cost[0]) for conj in dnf(pre))
        return result

    def _is_static(self, formula: Formula) -> bool:
        if isinstance(formula, Atom):
            return formula.predicate in self.statics
        if isinstance(formula, Equals):
            return True
        if isinstance(formula, Not):
            return self._is_static(formula.formula)
        return False

    def _effects(self, effects: tuple[Effect, ...], binding: Binding, conditions: Condition,
                 out: list[GroundEffect], cost: list[float]) -> None:
        for effect in effects:
            if isinstance(effect, Literal):
                atom = Atom(effect.atom.predicate, tuple(binding.get(a, a) for a in effect.atom.args))
                out.append(GroundEffect(conditions, atom, not effect.negated))
            elif isinstance(effect, When):
                condition = self.simplify(effect.condition, binding)
                if condition is False:
                    continue
                for conj in dnf(condition):
                    self._effects(effect.effects, binding, conditions + conj, out, cost)
            elif isinstance(effect, ForallEffect):
                body = effect.effects
                static_parts: list[Formula] = []
                if len(body) == 1 and isinstance(body[0], When):
                    static_parts = [p for p in _conjuncts(body[0].condition) if self._is_static(p)]
                for extended in self.world.bindings(effect.variables, And(tuple(static_parts)), self.init, binding):
                    self._effects(body, extended, conditions, out, cost)
            elif isinstance(effect, Increase):
                amount = effect.amount
                if isinstance(amount, Atom):
                    amount = self.problem.numeric.get(Atom(amount.predicate, tuple(binding.get(a, a) for a in amount.args)), 0.0)
                cost[0] += amount


def _conjuncts(formula: Formula) -> tuple[Formula, ...]:
    return formula.parts if isinstance(formula, And) else (formula,)


def dnf(formula: Formula | bool) -> list[Condition]:
    """Disjunctive normal form of a ground formula over fluent atoms (negation on atoms only)."""
    if formula is True:
        return [()]
    if formula is False:
        return []
    if isinstance(formula, Atom):
        return [((formula, True),)]
    if isinstance(formula, Not):
        inner = formula.formula
        if isinstance(inner, Atom):
            return [((inner, False),)]
        if isinstance(inner, Not):
            return dnf(inner.formula)
        if isinstance(inner, (And, Or)):
            flipped = (Or if isinstance(inner, And) else And)(tuple(Not(p) for p in inner.parts))
            return dnf(flipped)
        raise ValueError(f"cannot normalise {formula}")
    if isinstance(formula, Or):
        return [c for p in formula.parts for c in dnf(p)]
    assert isinstance(formula, And)
    result: list[Condition] = [()]
    for part in formula.parts:
        result = [a + b for a in result for b in dnf(part) if _consistent(a + b)]
        if len(result) > MAX_DNF:
            raise ConditionTooLarge(f"condition too large to normalise (more than {MAX_DNF} disjuncts)")
    return result


def _consistent(conjunction: Condition) -> bool:
    seen: dict[Atom, bool] = {}
    return all(seen.setdefault(atom, value) == value for atom, value in conjunction)


def _reachable(actions: list[GroundAction], init: frozenset[Atom]) -> tuple[list[GroundAction], set[Atom]]:
    """Actions whose positive preconditions relaxed exploration reaches, with their reachable effects,
    and the atoms it reaches."""
    reached = set(init)
    pending = list(actions)
    applicable: list[GroundAction] = []
    changed = True
    while changed:
        changed = False
        waiting = []
        for action in pending:
            if all(a in reached for a, v in action.precondition if v):
                applicable.append(action)
                changed = True
            else:
                waiting.append(action)
        pending = waiting
        for action in applicable:
            for effect in action.effects:
                if effect.value and effect.atom not in reached and all(a in reached for a, v in effect.conditions if v):
                    reached.add(effect.atom)
                    changed = True
    result = []
    for action in applicable:
        effects = tuple(e for e in action.effects if all(a in reached for a, v in e.conditions if v))
        result.append(GroundAction(action.name, action.precondition, effects, action.cost))
    return result, reached
