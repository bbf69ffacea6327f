"""The outcome of a Fast Downward run, and the files it is read from (the plan file, the logs)."""

from __future__ import annotations

import logging
from dataclasses import dataclass
from pathlib import Path

_LOG = logging.getLogger(__name__)
_LOG_TAIL_LINES = 12


@dataclass(frozen=True)
class FastDownwardResult:
    """The outcome of one Fast Downward run.

    Attributes:
        status: ``"solved"``, ``"unsolvable"``, ``"timeout"``, ``"memout"`` or ``"error"``.
        plan: the plan's actions as the plan file has them, without parentheses and lowercased
            by Fast Downward, e.g. ``"goto start mug_0"``; empty unless solved.
        cost: the cost from the plan file's ``; cost = N`` line; ``None`` unless solved.
        translate_s: wall-clock seconds from the call to the end of translation (writing the
            inputs, forking, translating, reaping the child).
        search_s: wall-clock seconds spent in the search binary (0.0 if it never ran).
        message: empty when solved; otherwise why not: the exit code's meaning and the last
            lines of the translator's or the search's log.
    """

    status: str
    plan: tuple[str, ...]
    cost: float | None
    translate_s: float
    search_s: float
    message: str

    @property
    def solved(self) -> bool:
        """Whether a plan was found."""
        return self.status == "solved"


def failure(status: str, translate_s: float, search_s: float, message: str) -> FastDownwardResult:
    _LOG.debug("Fast Downward: %s: %s", status, message)
    return FastDownwardResult(status, (), None, translate_s, search_s, message)


def tail(log_path: Path, lines: int = _LOG_TAIL_LINES) -> str:
    try:
        text = log_path.read_text(encoding="utf-8", errors="replace")
    except OSError:
        return ""
    kept = [line.rstrip() for line in text.splitlines() if line.strip()]
    return "\n".join(kept[-lines:])


def read_plan(plan_path: Path) -> tuple[tuple[str, ...], float | None] | None:
    """Parse the plan file; an anytime search writes ``sas_plan.1``, ``sas_plan.2``, ... and the
    last complete one (with its closing ``; cost =`` line: a search stopped by the deadline may have been
    writing the next) is the best."""
    if plan_path.is_file():
        return _parse_plan_file(plan_path)
    numbered = sorted(
        (p for p in plan_path.parent.glob(plan_path.name + ".*") if p.suffix[1:].isdigit()),
        key=lambda p: int(p.suffix[1:]),
    )
    for path in reversed(numbered):
        found = _parse_plan_file(path)
        if found is not None and found[1] is not None:
            return found
    return None


def _parse_plan_file(path: Path) -> tuple[tuple[str, ...], float | None] | None:
    try:
        text = path.read_text(encoding="utf-8", errors="replace")
    except OSError:
        return None
    actions: list[str] = []
    cost: float | None = None
    for raw in text.splitlines():
        line = raw.strip()
        if line.startswith("("):
            actions.append(line.strip("()").strip())
        elif line.startswith(";") and "cost" in line and "=" in line:
            value = line.split("=", 1)[1].split()
            if value:
                try:
                    cost = float(value[0])
                except ValueError:
                    cost = None
    return tuple(actions), cost
