"""`danli validate`: check a plan file against a world state and subgoals, or a PDDL pair."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from cli.output import print_json
from danli_plan.compiler import compile_problem
from danli_plan.errors import DanliError
from danli_plan.plan import read_plan
from danli_plan.planning import read_pddl_pair
from danli_plan.subgoal import parse_subgoal
from danli_plan.validate import validate_plan
from danli_plan.world_io import load_world_and_domain


def register(commands: Any) -> None:
    parser = commands.add_parser(
        "validate", help="check a plan file: every action applies in turn and the goal holds at the end",
        description="Validate PLAN (one `(action arg ...)` per line, as `danli plan --write-pddl` writes it) against "
                    "the problem compiled from WORLD and --goal (compiled as `danli plan` would, so use the same "
                    "--no-prune), or against --domain/--problem. Exit status: 0 valid, 1 invalid, 2 bad input.")
    parser.add_argument("plan", type=Path, help="the plan file")
    parser.add_argument("world", nargs="?", type=Path, help="world-state JSON file the plan was made for")
    parser.add_argument("--goal", "-g", action="append", default=[], metavar="SUBGOAL", help="the subgoal(s) the plan achieves")
    parser.add_argument("--domain-dir", metavar="DIR", help="domain folder or built-in name (default: the world state's `domain`)")
    parser.add_argument("--no-prune", action="store_true", help="compile without relevance pruning")
    parser.add_argument("--domain", type=Path, metavar="D.pddl", help="a PDDL domain file, with --problem")
    parser.add_argument("--problem", type=Path, metavar="P.pddl", help="a PDDL problem file")
    parser.add_argument("--json", action="store_true", help="print the verdict as JSON")
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    plan = read_plan(args.plan)
    if args.domain or args.problem:
        if not (args.domain and args.problem):
            raise DanliError("validate: --domain and --problem go together; give both PDDL files")
        domain, problem, _ = read_pddl_pair(args.domain, args.problem)
    elif args.world and args.goal:
        spec, world = load_world_and_domain(args.world, args.domain_dir)
        compiled = compile_problem(spec, world, [s for g in args.goal for s in parse_subgoal(g)], prune=not args.no_prune)
        domain, problem = spec.pddl, compiled.problem
    else:
        raise DanliError("validate: expected WORLD with --goal, or --domain and --problem; see `danli validate --help`")
    verdict = validate_plan(domain, problem, plan)
    if args.json:
        print_json({"plan": str(args.plan), "valid": verdict.valid, "cost": verdict.cost,
                    "failed_step": None if verdict.failed_step is None else verdict.failed_step + 1, "reason": verdict.reason})
    elif verdict.valid:
        print(f"{args.plan}: valid, {len(plan)} steps, cost {verdict.cost:g}")
    else:
        print(f"{args.plan}: invalid: {verdict.reason}")
    return 0 if verdict.valid else 1
