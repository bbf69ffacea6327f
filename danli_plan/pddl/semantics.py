"""What PDDL means: evaluate formulas in a state and apply ground actions (sequential ADL semantics).

A state is a frozenset of ground atoms. This is the plan validator's and the explanation's engine; it
binds quantified variables one at a time and tests each conjunct as soon as its variables are bound, so
the nested `forall ... when` effects of household domains stay cheap.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Mapping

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
    Typed,
    When,
)

State = frozenset[Atom]
Binding = Mapping[str, str]


class World:
    """The objects of a problem by type, its static numbers, and the domain's schemas."""

    def __init__(self, domain: Domain, problem: Problem) -> None:
        self.domain = domain
        self.problem = problem
        objects = {**domain.constants, **problem.objects}
        self.object_types = objects
        self.by_type: dict[str, list[str]] = {}
        for name, type_name in objects.items():
            for t in domain.ancestors(type_name):
                self.by_type.setdefault(t, []).append(name)

    def objects_of(self, type_name: str) -> list[str]:
        return self.by_type.get(type_name, [])

    def is_a(self, obj: str, type_name: str) -> bool:
        return obj in self.object_types and type_name in self.domain.ancestors(self.object_types[obj])

    def holds(self, formula: Formula, state: State, binding: Binding) -> bool:
        """Whether `formula` is true in `state` under `binding`."""
        if isinstance(formula, Atom):
            return _ground(formula, binding) in state
        if isinstance(formula, And):
            return all(self.holds(p, state, binding) for p in formula.parts)
        if isinstance(formula, Not):
            return not self.holds(formula.formula, state, binding)
        if isinstance(formula, Or):
            return any(self.holds(p, state, binding) for p in formula.parts)
        if isinstance(formula, Equals):
            return binding.get(formula.left, formula.left) == binding.get(formula.right, formula.right)
        if isinstance(formula, Imply):
            return not self.holds(formula.condition, state, binding) or self.holds(formula.consequence, state, binding)
        assert isinstance(formula, Quantified)
        if formula.quantifier == "exists":
            return next(self.bindings(formula.variables, formula.formula, state, binding), None) is not None
        return next(self.bindings(formula.variables, Not(formula.formula), state, binding), None) is None

    def bindings(self, variables: Typed, condition: Formula, state: State, binding: Binding) -> Iterator[dict[str, str]]:
        """Every extension of `binding` to `variables` under which `condition` holds.

        Conjuncts are tested as soon as all their variables are bound, so a static relation such as
        `(controls ?o ?t)` cuts the enumeration early.
        """
        parts = condition.parts if isinstance(condition, And) else (condition,)
        if not variables:
            if all(self.holds(p, state, binding) for p in parts):
                yield dict(binding)
            return
        names = [v for v, _ in variables]
        ready: list[list[Formula]] = [[] for _ in names]
        for part in parts:
            free = _variables(part) & set(names)
            if not free:  # decided by `binding` alone: tested once, not for every object
                if not self.holds(part, state, binding):
                    return
                continue
            ready[max(names.index(v) for v in free)].append(part)
        yield from self._extend(variables, ready, 0, state, dict(binding))

    def _extend(self, variables: Typed, ready: list[list[Formula]], i: int, state: State, binding: dict[str, str]) -> Iterator[dict[str, str]]:
        if i == len(variables):
            yield dict(binding)
            return
        name, type_name = variables[i]
        for obj in self.objects_of(type_name):
            binding[name] = obj
            if all(self.holds(p, state, binding) for p in ready[i]):
                yield from self._extend(variables, ready, i + 1, state, binding)
        binding.pop(name, None)

    def apply(self, action: Action, binding: Binding, state: State) -> tuple[State, float]:
        """The successor state and the cost of the action; conditions are read in the old state."""
        adds, deletes, cost = self._changes(action, binding, state)
        return frozenset((state - deletes) | adds), cost

    def effects(self, action: Action, binding: Binding, state: State) -> tuple[set[Atom], set[Atom]]:
        """The atoms the action adds and deletes in `state` (its conditional effects read there); an atom both
        added and deleted is added, as `apply` does."""
        adds, deletes, _ = self._changes(action, binding, state)
        return adds, deletes - adds

    def _changes(self, action: Action, binding: Binding, state: State) -> tuple[set[Atom], set[Atom], float]:
        adds: set[Atom] = set()
        deletes: set[Atom] = set()
        cost = [0.0]
        self._effects(action.effects, binding, state, adds, deletes, cost)
        return adds, deletes, cost[0]

    def _effects(self, effects: Iterable[Effect], binding: Binding, state: State,
                 adds: set[Atom], deletes: set[Atom], cost: list[float]) -> None:
        for effect in effects:
            if isinstance(effect, Literal):
                (deletes if effect.negated else adds).add(_ground(effect.atom, binding))
            elif isinstance(effect, When):
                if self.holds(effect.condition, state, binding):
                    self._effects(effect.effects, binding, state, adds, deletes, cost)
            elif isinstance(effect, ForallEffect):
                self._forall_effect(effect, binding, state, adds, deletes, cost)
            elif isinstance(effect, Increase):
                amount = effect.amount
                cost[0] += amount if isinstance(amount, float) else self.problem.numeric.get(_ground(amount, binding), 0.0)

    def _forall_effect(self, effect: ForallEffect, binding: Binding, state: State,
                       adds: set[Atom], deletes: set[Atom], cost: list[float]) -> None:
        if len(effect.effects) == 1 and isinstance(effect.effects[0], When):
            when = effect.effects[0]
            for extended in self.bindings(effect.variables, when.condition, state, binding):
                self._effects(when.effects, extended, state, adds, deletes, cost)
            return
        for extended in self.bindings(effect.variables, And(()), state, binding):
            self._effects(effect.effects, extended, state, adds, deletes, cost)

    def first_false(self, formula: Formula, state: State, binding: Binding) -> Formula | None:
        """The first conjunct of `formula` that is false, to say why an action does not apply."""
        if isinstance(formula, And):
            for part in formula.parts:
                if not self.holds(part, state, binding):
                    return self.first_false(part, state, binding)
            return None
        return None if self.holds(formula, state, binding) else formula


def _ground(atom: Atom, binding: Binding) -> Atom:
    return Atom(atom.predicate, tuple(binding.get(a, a) for a in atom.args))


def ground_formula(formula: Formula, binding: Binding) -> Formula:
    """Substitute bound variables, for messages."""
    if isinstance(formula, Atom):
        return _ground(formula, binding)
    if isinstance(formula, Not):
        return Not(ground_formula(formula.formula, binding))
    if isinstance(formula, (And, Or)):
        return type(formula)(tuple(ground_formula(p, binding) for p in formula.parts))
    if isinstance(formula, Equals):
        return Equals(binding.get(formula.left, formula.left), binding.get(formula.right, formula.right))
    if isinstance(formula, Imply):
        return Imply(ground_formula(formula.condition, binding), ground_formula(formula.consequence, binding))
    return Quantified(formula.quantifier, formula.variables, ground_formula(formula.formula, binding))


def _variables(formula: Formula) -> set[str]:
    if isinstance(formula, Atom):
        return {a for a in formula.args if a.startswith("?")}
    if isinstance(formula, Not):
        return _variables(formula.formula)
    if isinstance(formula, (And, Or)):
        return set().union(*(_variables(p) for p in formula.parts)) if formula.parts else set()
    if isinstance(formula, Equals):
        return {a for a in (formula.left, formula.right) if a.startswith("?")}
    if isinstance(formula, Imply):
        return _variables(formula.condition) | _variables(formula.consequence)
    return _variables(formula.formula) - {v for v, _ in formula.variables}
