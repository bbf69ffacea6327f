"""Plans: sequences of ground actions, read from and written to the plan-file format planners use."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from danli_plan.errors import PlanFileError
from danli_plan.files import read_text


@dataclass(frozen=True)
class PlanStep:
    """One ground action: `Goto start Mug_0` is PlanStep("Goto", ("start", "Mug_0"))."""

    action: str
    args: tuple[str, ...]

    def __str__(self) -> str:
        return f"({' '.join((self.action, *self.args))})"


Plan = tuple[PlanStep, ...]


def parse_plan(text: str, source: str = "<plan>") -> Plan:
    """Read `(action arg ...)` lines; `;` comments and blank lines are skipped; `0: (a b)` prefixes allowed."""
    steps: list[PlanStep] = []
    for number, raw in enumerate(text.splitlines(), start=1):
        line = raw.split(";", 1)[0].strip()
        if not line:
            continue
        if ":" in line.split("(", 1)[0]:
            line = line.split(":", 1)[1].strip()
        line = line.split("[", 1)[0].strip()
        if not (line.startswith("(") and line.endswith(")")):
            raise PlanFileError(f"{source}:{number}: expected an action such as `(pickup mug_0)`, found `{raw.strip()}`")
        words = line[1:-1].split()
        if not words:
            raise PlanFileError(f"{source}:{number}: expected an action name inside the parentheses, found `()`")
        steps.append(PlanStep(words[0], tuple(words[1:])))
    return tuple(steps)


def read_plan(path: Path) -> Plan:
    return parse_plan(read_text(path, PlanFileError, "plan file"), str(path))


def format_plan(plan: Plan, cost: float | None = None) -> str:
    """The plan-file text: one action per line, then `; cost = N`."""
    lines = [str(step) for step in plan]
    if cost is not None:
        lines.append(f"; cost = {int(cost) if float(cost).is_integer() else cost}")
    return "\n".join(lines) + "\n"


def merge_moves(plan: Plan, move_action: str) -> Plan:
    """Collapse consecutive moves `(move a b) (move b c)` into `(move a c)` (none at all when c is a).

    Satisficing planners that ignore costs make such detours; the merged plan is validated like any other.
    """
    merged: list[PlanStep] = []
    name = move_action.lower()
    for step in plan:
        previous = merged[-1] if merged else None
        if (step.action.lower() == name and previous is not None and previous.action.lower() == name
                and len(step.args) == 2 and previous.args[1].lower() == step.args[0].lower()):
            origin = merged.pop().args[0]
            if origin.lower() != step.args[1].lower():
                merged.append(PlanStep(step.action, (origin, step.args[1])))
        else:
            merged.append(step)
    return tuple(merged)
