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
from danli_plan.pddl.static_cache import StaticCache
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
class _Instance:
    """An action instantiated against the static facts: its cost is `action.cost` plus the numeric fluents
    `cost_terms` of the problem at hand (the agent's distances change between problems that share the rest)."""

    action: GroundAction
    cost_terms: tuple[Atom, ...]


STATIC_GROUNDINGS: StaticCache[tuple[_Instance, ...]] = StaticCache()
"""The instantiated actions of recent problems, by domain, objects and static facts (see `static_cache`)."""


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
    """Grounds one problem; `statics` are decided by the initial state. With a `cache`, the actions instantiated
    for an earlier problem with the same domain, objects and static facts are reused."""

    def __init__(self, domain: Domain, problem: Problem, cache: StaticCache[tuple[_Instance, ...]] | None = STATIC_GROUNDINGS) -> None:
        self.domain, self.problem = domain, problem
        self.cache = cache
        self.world = World(domain, problem)
        self.statics = static_predicates(domain)
        self.init = problem.init
        self.possible: set[Atom] | None = None
        """After grounding: the atoms relaxed exploration reaches; any other fluent atom is always false."""

    def simplify(self, formula: Formula, binding: Binding) -> Formula | bool:
        """Ground `formula` and evaluate its static parts; True/False when they decide it."""
        if isinstance(formula, Atom):
            atom = Atom(formula.predicate, tuple([binding.get(a, a) for a in formula.args]))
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
        numeric = self.problem.numeric
        actions = [GroundAction(i.action.name, i.action.precondition, i.action.effects,
                                i.action.cost + sum(numeric.get(term, 0.0) for term in i.cost_terms)) for i in self.instances()]
        actions, self.possible = _reachable(actions, self.init)
        return GroundTask(self.init, tuple(actions), self.simplify(self.problem.goal, {}))

    def instances(self) -> tuple[_Instance, ...]:
        """Every action instantiated against the static facts, from the cache when it has them."""
        if self.cache is None:
            return tuple(i for action in self.domain.actions.values() for i in self._instantiate(action))
        statics = frozenset(atom for atom in self.init if atom.predicate in self.statics)
        key = self.cache.key(self.domain, self.problem.objects, statics)
        found = self.cache.get(key)
        if found is None:
            found = tuple(i for action in self.domain.actions.values() for i in self._instantiate(action))
            self.cache.put(key, self.domain, found)
        return found

    def _instantiate(self, action: Action) -> list[_Instance]:
        parts = _conjuncts(action.precondition)
        static_parts = tuple(p for p in parts if self._is_static(p))
        fluent_parts = And(tuple(p for p in parts if not self._is_static(p)))  # the join decides the static ones
        literals = _literals(fluent_parts) if self.possible is None else None
        result: list[_Instance] = []
        for binding in self.world.bindings(action.parameters, And(static_parts), self.init, {}):
            if literals is not None:  # what simplify and dnf give a conjunction of fluent literals, made directly
                conjunction = tuple((Atom(atom.predicate, tuple([binding.get(a, a) for a in atom.args])), value) for atom, value in literals)
                conjunctions = [conjunction] if _consistent(conjunction) else []
            else:
                pre = self.simplify(fluent_parts, binding)
                conjunctions = dnf(pre)
            if not conjunctions:
                continue
            effects: list[GroundEffect] = []
            cost: list[float | Atom] = [0.0]
            self._effects(action.effects, binding, (), effects, cost)
            name = " ".join((action.name, *(binding[p] for p, _ in action.parameters)))
            ordered = tuple(sorted(effects, key=lambda e: e.value))  # deletes first: an add wins, as in PDDL
            constant = sum(c for c in cost if not isinstance(c, Atom))
            terms = tuple(c for c in cost if isinstance(c, Atom))
            result.extend(_Instance(GroundAction(name, conj, ordered, constant), terms) for conj in conjunctions)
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
                 out: list[GroundEffect], cost: list[float | Atom]) -> None:
        """Append the ground effects to `out`, and the cost's parts (numbers, numeric fluents) to `cost`."""
        for effect in effects:
            if isinstance(effect, Literal):
                atom = Atom(effect.atom.predicate, tuple([binding.get(a, a) for a in effect.atom.args]))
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
                cost.append(Atom(amount.predicate, tuple(binding.get(a, a) for a in amount.args)) if isinstance(amount, Atom) else amount)


def _conjuncts(formula: Formula) -> tuple[Formula, ...]:
    return formula.parts if isinstance(formula, And) else (formula,)


def _literals(conjunction: And) -> Condition | None:
    """The conjunction's parts as (atom, truth), lifted, when every part is an atom or a negated atom; else None."""
    literals = []
    for part in conjunction.parts:
        if isinstance(part, Atom):
            literals.append((part, True))
        elif isinstance(part, Not) and isinstance(part.formula, Atom):
            literals.append((part.formula, False))
        else:
            return None
    return tuple(literals)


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
