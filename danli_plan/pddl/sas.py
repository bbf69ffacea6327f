"""Write a ground task in Fast Downward's SAS+ format (version 3): binary variables, operators with
conditional effects, and a goal that is compiled into axioms when it is not a plain conjunction."""

from __future__ import annotations

from danli_plan.pddl.grounder import GroundTask
from danli_plan.pddl.syntax import And, Atom, Formula, Not, Or

TRUE, FALSE = 0, 1
"""Value 0 of a variable is the atom, value 1 its negation (as Fast Downward's translator writes them)."""


class _Variables:
    def __init__(self) -> None:
        self.index: dict[Atom, int] = {}
        self.names: list[str] = []
        self.layers: list[int] = []

    def of(self, atom: Atom) -> int:
        if atom not in self.index:
            self.index[atom] = len(self.names)
            self.names.append(str(atom))
            self.layers.append(-1)
        return self.index[atom]

    def derived(self, layer: int) -> int:
        self.names.append(f"(derived-{len(self.names)})")
        self.layers.append(layer)
        return len(self.names) - 1


def to_sas(task: GroundTask) -> str:
    """The SAS+ text of a task whose goal is not decided (neither True nor False)."""
    assert not isinstance(task.goal, bool)
    variables = _Variables()
    operators = []
    for action in task.actions:
        pre = {variables.of(a): TRUE if v else FALSE for a, v in action.precondition}
        effect_lines = []
        touched = set()
        for effect in action.effects:
            var = variables.of(effect.atom)
            touched.add(var)
            conditions = " ".join(f"{variables.of(a)} {TRUE if v else FALSE}" for a, v in effect.conditions)
            head = f"{len(effect.conditions)} {conditions} " if effect.conditions else "0 "
            effect_lines.append(f"{head}{var} {pre.get(var, -1)} {TRUE if effect.value else FALSE}")
        prevail = [f"{var} {val}" for var, val in pre.items() if var not in touched]
        operators.append("\n".join(["begin_operator", action.name, str(len(prevail)), *prevail,
                                    str(len(effect_lines)), *effect_lines, str(round(action.cost)), "end_operator"]))
    rules: list[str] = []
    goal = _encode(task.goal, variables, rules)
    goal_pairs = goal if isinstance(goal, list) else [goal]
    out = ["begin_version", "3", "end_version", "begin_metric", "1", "end_metric", str(len(variables.names))]
    for var, (name, layer) in enumerate(zip(variables.names, variables.layers, strict=False)):
        out += ["begin_variable", f"var{var}", str(layer), "2", f"Atom {name}", f"NegatedAtom {name}", "end_variable"]
    out.append("0")
    atoms = {v: a for a, v in variables.index.items()}
    out.append("begin_state")
    out += [str(TRUE if var in atoms and atoms[var] in task.init else FALSE) for var in range(len(variables.names))]
    out.append("end_state")
    out += ["begin_goal", str(len(goal_pairs)), *(f"{v} {val}" for v, val in goal_pairs), "end_goal"]
    out.append(str(len(operators)))
    out += operators
    out.append(str(len(rules)))
    out += rules
    return "\n".join(out) + "\n"


def _encode(formula: Formula, variables: _Variables, rules: list[str]) -> tuple[int, int] | list[tuple[int, int]]:
    """A literal as (var, value); a conjunction of literals as a list; anything else as a derived variable."""
    literal = _literal(formula, variables)
    if literal is not None:
        return literal
    if isinstance(formula, And) and all(_literal(p, variables) is not None for p in formula.parts):
        return [_literal(p, variables) for p in formula.parts]  # type: ignore[misc]
    return _derive(formula, variables, rules)[0]


def _literal(formula: Formula, variables: _Variables) -> tuple[int, int] | None:
    if isinstance(formula, Atom):
        return variables.of(formula), TRUE
    if isinstance(formula, Not) and isinstance(formula.formula, Atom):
        return variables.of(formula.formula), FALSE
    return None


def _derive(formula: Formula, variables: _Variables, rules: list[str]) -> tuple[tuple[int, int], int]:
    """(the (var, value) that means `formula` holds, its axiom layer)."""
    literal = _literal(formula, variables)
    if literal is not None:
        return literal, -1
    if isinstance(formula, Not):
        inner = formula.formula
        if isinstance(inner, Not):
            return _derive(inner.formula, variables, rules)
        assert isinstance(inner, (And, Or))
        return _derive((Or if isinstance(inner, And) else And)(tuple(Not(p) for p in inner.parts)), variables, rules)
    assert isinstance(formula, (And, Or))
    children = [_derive(p, variables, rules) for p in formula.parts]
    layer = 1 + max((child_layer for _, child_layer in children), default=-1)
    var = variables.derived(max(layer, 0))
    bodies = [[c for c, _ in children]] if isinstance(formula, And) else [[c] for c, _ in children]
    for body in bodies:
        rules.append("\n".join(["begin_rule", str(len(body)), *(f"{v} {val}" for v, val in body),
                                f"{var} {FALSE} {TRUE}", "end_rule"]))
    return (var, TRUE), max(layer, 0)
