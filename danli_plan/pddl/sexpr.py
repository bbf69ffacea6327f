"""S-expressions with source positions: the reader under the PDDL parser."""

from __future__ import annotations

import re
from dataclasses import dataclass

from danli_plan.errors import PDDLSyntaxError

_TOKEN = re.compile(r"\s+|;[^\n]*|\(|\)|[^\s();]+")
MAX_DEPTH = 100
"""Deeper nesting is an error: hand-written PDDL nests a few levels, and the parser, writer and grounder recurse
once or more per level (Python's stack holds about 1,000)."""


@dataclass(frozen=True)
class Symbol:
    """A token with its position (1-based line and column)."""

    text: str
    line: int
    col: int
    raw: str = ""
    """The token as written (`text` is lowercased, since PDDL is case-insensitive)."""

    def __str__(self) -> str:
        return self.text


@dataclass(frozen=True)
class SList:
    """A parenthesised list with the position of its opening parenthesis."""

    items: tuple[SList | Symbol, ...]
    line: int
    col: int


SExpr = SList | Symbol


def where(source: str, node: SExpr) -> str:
    """`file:line:col` of a node, for error messages."""
    return f"{source}:{node.line}:{node.col}"


def read(text: str, source: str = "<string>") -> list[SExpr]:
    """Read every top-level s-expression of `text`; an unbalanced parenthesis is a PDDLSyntaxError."""
    stack: list[tuple[list[SExpr], int, int]] = [([], 0, 0)]
    line, line_start = 1, 0
    for match in _TOKEN.finditer(text):
        token, start = match.group(), match.start()
        col = start - line_start + 1
        if token == "(":
            if len(stack) > MAX_DEPTH:
                raise PDDLSyntaxError(f"{source}:{line}:{col}: nested more than {MAX_DEPTH} levels deep; expected PDDL as "
                                      "people write it (a generated file gone wrong?)")
            stack.append(([], line, col))
        elif token == ")":
            if len(stack) == 1:
                raise PDDLSyntaxError(f"{source}:{line}:{col}: expected an expression, found `)` with no `(` to close")
            items, l0, c0 = stack.pop()
            stack[-1][0].append(SList(tuple(items), l0, c0))
        elif not token[0].isspace() and token[0] != ";":
            stack[-1][0].append(Symbol(token.lower(), line, col, token))
        newlines = token.count("\n")
        if newlines:
            line += newlines
            line_start = start + token.rfind("\n") + 1
    if len(stack) > 1:
        _, l0, c0 = stack[-1]
        raise PDDLSyntaxError(f"{source}:{l0}:{c0}: expected `)` to close this `(`, found the end of the file")
    return stack[0][0]
