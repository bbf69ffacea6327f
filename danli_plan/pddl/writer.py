"""Write `syntax` values back as PDDL text (problems in full; formulas for domains and explanations)."""

from __future__ import annotations

from danli_plan.pddl.syntax import And, Atom, Equals, Formula, Imply, Not, Or, Problem, Typed


def typed(items: Typed) -> str:
    """((a, t), (b, t), (c, u)) -> 'a b - t c - u'."""
    groups: list[tuple[str, list[str]]] = []
    for name, type_name in items:
        if groups and groups[-1][0] == type_name:
            groups[-1][1].append(name)
        else:
            groups.append((type_name, [name]))
    return " ".join(f"{' '.join(names)} - {t}" for t, names in groups)


def formula(f: Formula) -> str:
    if isinstance(f, Atom):
        return str(f)
    if isinstance(f, Not):
        return f"(not {formula(f.formula)})"
    if isinstance(f, And):
        return "(and " + " ".join(formula(p) for p in f.parts) + ")" if f.parts else "(and)"
    if isinstance(f, Or):
        return "(or " + " ".join(formula(p) for p in f.parts) + ")"
    if isinstance(f, Imply):
        return f"(imply {formula(f.condition)} {formula(f.consequence)})"
    if isinstance(f, Equals):
        return f"(= {f.left} {f.right})"
    return f"({f.quantifier} ({typed(f.variables)}) {formula(f.formula)})"


def number(value: float) -> str:
    """An integral float as an integer (`12`), any other as its repr."""
    return str(int(value)) if float(value).is_integer() else repr(value)


def problem(p: Problem) -> str:
    """The PDDL text of a problem, facts sorted so that equal problems give equal text."""
    objects = tuple(sorted(p.objects.items(), key=lambda kv: (kv[1], kv[0])))
    lines = [f"(define (problem {p.name}) (:domain {p.domain})", f" (:objects {typed(objects)})", " (:init"]
    lines.extend(f"  {atom}" for atom in sorted(p.init, key=lambda a: (a.predicate, a.args)))
    lines.extend(f"  (= {fluent} {number(v)})" for fluent, v in sorted(p.numeric.items(), key=lambda kv: (kv[0].predicate, kv[0].args)))
    if p.metric and Atom(p.metric, ()) not in p.numeric:
        lines.append(f"  (= ({p.metric}) 0)")
    lines.append(" )")
    lines.append(f" (:goal {formula(p.goal)})")
    if p.metric:
        lines.append(f" (:metric minimize ({p.metric}))")
    lines.append(")")
    return "\n".join(lines) + "\n"
