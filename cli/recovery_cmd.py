"""`danli recovery show`: print the recovery decision trees the agent uses on exceptions."""

from __future__ import annotations

import argparse
from typing import Any

from cli.output import print_json


def register(commands: Any) -> None:
    parser = commands.add_parser("recovery", help="the agent's recovery decision trees",
                                 description="Show the decision trees that choose a recovery strategy for each exception.")
    actions = parser.add_subparsers(dest="action", metavar="ACTION", required=True)
    show = actions.add_parser("show", help="print the trees: questions, yes/no branches, strategies with their reasons",
                              description="Print each recovery tree (pre-execution, post-execution, planning) and the strategies.")
    show.add_argument("--json", action="store_true", help="print the trees as JSON")
    show.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from danli_plan.agent.recovery import (
        PLANNING,
        POST_EXECUTION,
        PRE_EXECUTION,
        STRATEGIES,
        TREES,
        render_tree,
        tree_to_dict,
    )

    if args.json:
        print_json({"trees": {name: tree_to_dict(tree) for name, tree in TREES.items()}, "strategies": STRATEGIES})
        return 0
    errors = {"pre-execution": PRE_EXECUTION, "post-execution": POST_EXECUTION, "planning": PLANNING}
    for name, tree in TREES.items():
        print(f"{name} errors ({', '.join(errors[name])}):")
        for line in render_tree(tree, "  "):
            print(line)
        print()
    print("strategies:")
    for name, what in STRATEGIES.items():
        print(f"  {name:<20} {what}")
    return 0
