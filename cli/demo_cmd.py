"""`danli demo`: plan the demonstration tasks on the example kitchen and print what happened."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from cli.output import print_json
from danli_plan.demo import EXAMPLE_KITCHEN, run_demo


def register(commands: Any) -> None:
    parser = commands.add_parser(
        "demo", help="plan a few household tasks on the example kitchen (the quick start)",
        description="Load the example TEACh-size kitchen (over 100 instances) and plan one task per kind of subgoal "
                    "(coffee, rinsing, slicing and toasting, boiling, watering, placing, a sandwich) with the default "
                    "planner, printing each validated plan and its compile and plan times.")
    parser.add_argument("--world", type=Path, default=EXAMPLE_KITCHEN, help="world-state file (default: the example kitchen)")
    parser.add_argument("--planner", "-p", default="fast-downward", help="planner name (see `danli planners`)")
    parser.add_argument("--brief", action="store_true", help="one line per task instead of the plans")
    parser.add_argument("--json", action="store_true", help="print the results as JSON")
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    rows = []
    failures = 0
    for title, subgoals, result in run_demo(args.world, args.planner):
        failures += not result.solved
        if args.json:
            rows.append({"task": title, "subgoals": [str(s) for s in subgoals], **result.to_dict()})
            continue
        goals = ", ".join(str(s) for s in subgoals)
        status = f"{len(result.plan)} steps, cost {result.cost:g}" if result.solved else f"no plan ({result.status}): {result.message}"
        print(f"{title} [{goals}]: {status}; compile {result.compile_s * 1000:.0f} ms, plan {result.plan_s * 1000:.0f} ms, "
              f"kept {result.kept_objects} of {result.total_objects} instances")
        if not args.brief:
            for n, step in enumerate(result.plan, start=1):
                print(f"  {n:>3}  {step.action} {' '.join(step.args)}")
    if args.json:
        print_json(rows)
    return 1 if failures else 0
