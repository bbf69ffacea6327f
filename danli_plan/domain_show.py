"""`danli domain show`: a domain's type tree, predicates and actions (parameters, cost, effects)."""

from __future__ import annotations

from typing import Any

from danli_plan.pddl import writer
from danli_plan.pddl.syntax import Action, Atom, Domain, Effect, ForallEffect, Increase, Literal, When


def describe_domain(domain: Domain) -> dict[str, Any]:
    """A JSON-ready description: types as a tree, predicates with typed parameters, actions."""
    children: dict[str, list[str]] = {}
    for child, parent in domain.types.items():
        children.setdefault(parent, []).append(child)

    def tree(name: str) -> dict[str, Any]:
        return {"type": name, "subtypes": [tree(c) for c in sorted(children.get(name, []))]}

    return {
        "name": domain.name,
        "requirements": list(domain.requirements),
        "types": tree("object"),
        "predicates": {name: writer.typed(params) for name, params in domain.predicates.items()},
        "actions": [_action(a) for a in domain.actions.values()],
    }


def _action(action: Action) -> dict[str, Any]:
    cost: list[str] = []
    effects: list[str] = []
    _effects(action.effects, "", effects, cost)
    return {"name": action.display_name, "parameters": writer.typed(action.parameters),
            "precondition": writer.formula(action.precondition), "cost": " + ".join(cost) or "0", "effects": effects}


def _effects(items: tuple[Effect, ...], prefix: str, out: list[str], cost: list[str]) -> None:
    for effect in items:
        if isinstance(effect, Literal):
            out.append(f"{prefix}{'not ' if effect.negated else ''}{effect.atom}")
        elif isinstance(effect, When):
            _effects(effect.effects, f"{prefix}when {writer.formula(effect.condition)}: ", out, cost)
        elif isinstance(effect, ForallEffect):
            _effects(effect.effects, f"{prefix}for all {writer.typed(effect.variables)}: ", out, cost)
        elif isinstance(effect, Increase):
            amount = effect.amount
            cost.append(str(amount) if isinstance(amount, Atom) else writer.number(amount))


def render_domain(description: dict[str, Any]) -> str:
    """The description as indented text."""
    lines = [f"domain {description['name']}", "types:"]

    def tree(node: dict[str, Any], depth: int) -> None:
        lines.append(f"{'  ' * depth}{node['type']}")
        for child in node["subtypes"]:
            tree(child, depth + 1)

    tree(description["types"], 1)
    lines.append("predicates:")
    lines += [f"  ({name} {params})".replace(" )", ")") for name, params in description["predicates"].items()]
    lines.append("actions:")
    for action in description["actions"]:
        lines.append(f"  {action['name']}({action['parameters']})  cost {action['cost']}")
        lines.append(f"    pre: {action['precondition']}")
        lines += [f"    eff: {e}" for e in action["effects"]]
    return "\n".join(lines)
