"""The PDDL abstract syntax: formulas, effects, actions, domains and problems as frozen values.

Names are lowercase (PDDL is case-insensitive); variables keep their leading `?`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

Typed = tuple[tuple[str, str], ...]
"""A typed list: ((name, type), ...)."""


@dataclass(frozen=True)
class Atom:
    predicate: str
    args: tuple[str, ...]

    def __str__(self) -> str:
        return f"({' '.join((self.predicate, *self.args))})"


@dataclass(frozen=True)
class Not:
    formula: Formula


@dataclass(frozen=True)
class And:
    parts: tuple[Formula, ...]


@dataclass(frozen=True)
class Or:
    parts: tuple[Formula, ...]


@dataclass(frozen=True)
class Imply:
    condition: Formula
    consequence: Formula


@dataclass(frozen=True)
class Equals:
    left: str
    right: str


@dataclass(frozen=True)
class Quantified:
    """`forall` or `exists` over typed variables."""

    quantifier: str
    variables: Typed
    formula: Formula


Formula = Atom | Not | And | Or | Imply | Equals | Quantified

TRUE = And(())


@dataclass(frozen=True)
class Literal:
    """An add (negated False) or delete (negated True) effect."""

    atom: Atom
    negated: bool = False


@dataclass(frozen=True)
class When:
    condition: Formula
    effects: tuple[Effect, ...]


@dataclass(frozen=True)
class ForallEffect:
    variables: Typed
    effects: tuple[Effect, ...]


@dataclass(frozen=True)
class Increase:
    """`(increase (total-cost) amount)`: amount is a number or a function term."""

    fluent: str
    amount: float | Atom


Effect = Literal | When | ForallEffect | Increase


@dataclass(frozen=True)
class Action:
    name: str
    parameters: Typed
    precondition: Formula
    effects: tuple[Effect, ...]
    line: int = 0
    display_name: str = ""
    """The name as the domain writes it (`Goto`), for output."""


@dataclass(frozen=True)
class Domain:
    name: str
    requirements: tuple[str, ...]
    types: dict[str, str]
    """child type -> parent type; `object` is the root and is not a key."""
    constants: dict[str, str]
    predicates: dict[str, Typed]
    functions: dict[str, Typed]
    actions: dict[str, Action]
    source: str = "<domain>"
    locations: dict[str, tuple[int, int]] = field(default_factory=dict)
    """Predicate name -> (line, column) of its declaration, for messages."""

    def ancestors(self, type_name: str) -> list[str]:
        """The type and its supertypes up to `object`."""
        chain = [type_name]
        while chain[-1] in self.types:
            chain.append(self.types[chain[-1]])
        if chain[-1] != "object":
            chain.append("object")
        return chain


@dataclass(frozen=True)
class Problem:
    name: str
    domain: str
    objects: dict[str, str]
    init: frozenset[Atom]
    numeric: dict[Atom, float] = field(default_factory=dict)
    goal: Formula = TRUE
    metric: str | None = None
    """`minimize (total-cost)` is written as `total-cost`; None when the problem has no metric."""
