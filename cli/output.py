"""Printing shared by the subcommands: plan results as text or JSON."""

from __future__ import annotations

import json
import sys
from typing import Any

from danli_plan.planning import PlanResult


def print_json(data: Any) -> None:
    json.dump(data, sys.stdout, indent=1)
    sys.stdout.write("\n")


def print_result(result: PlanResult, title: str, classes: dict[str, str] | None = None, explain: bool = False) -> None:
    """The plan, numbered, then the times and sizes; the explanation first when asked for."""
    if explain and result.explanation is not None:
        print(result.explanation.render(classes or {}))
        print()
    if result.solved:
        print(f"{title}: {len(result.plan)} steps, cost {result.cost:g} ({result.planner})")
        for n, step in enumerate(result.plan, start=1):
            print(f"  {n:>3}  {step.action} {' '.join(step.args)}")
    else:
        print(f"{title}: no plan ({result.status}, {result.planner}): {result.message}")
    sizes = f"; kept {result.kept_objects} of {result.total_objects} instances" if result.explanation else ""
    print(f"compile {result.compile_s * 1000:.1f} ms, plan {result.plan_s * 1000:.1f} ms, "
          f"validate {result.validate_s * 1000:.1f} ms{sizes}")


def exit_status(result: PlanResult) -> int:
    """0 when solved, 1 when there is no plan (unsolvable, time-out, planner failure)."""
    return 0 if result.solved else 1
