"""`danli plan`: plan subgoals on a saved world state, or a PDDL domain/problem pair."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from cli.output import exit_status, print_json, print_result
from danli_plan.errors import DanliError
from danli_plan.files import atomic_write
from danli_plan.plan import format_plan
from danli_plan.planners import DEFAULT_PLANNER
from danli_plan.planning import plan_pddl, plan_subgoals
from danli_plan.subgoal import parse_subgoal
from danli_plan.world_io import load_world_and_domain

EPILOG = """examples:
  danli plan examples/kitchen.json --goal "Mug simbotIsFilledWithCoffee"
  danli plan examples/kitchen.json --goal "Bread isSliced" --goal "2 BreadSliced isCooked" --explain
  danli plan examples/kitchen.json --goal "(Apple, parentReceptacles, Plate)" --json
  danli plan --domain domain.pddl --problem problem.pddl --planner fast-downward-opt"""


def register(commands: Any) -> None:
    parser = commands.add_parser(
        "plan", help="plan subgoals on a world state (or a PDDL pair) and print the validated plan",
        description="Compile the subgoals on the world state into a PDDL problem (pruned to the relevant instances, "
                    "with dummies for classes not seen yet), plan it, validate the plan, and print it. "
                    "Several --goal options are achieved together. Exit status: 0 plan found, 1 no plan, 2 bad input.",
        epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("world", nargs="?", type=Path, help="world-state JSON file (see docs/world-state.md)")
    parser.add_argument("--goal", "-g", action="append", default=[], metavar="SUBGOAL",
                        help='a subgoal: "Mug isClean", "BreadSliced parentReceptacles Plate", "(Mug, isClean)", "2 BreadSliced isCooked"')
    parser.add_argument("--domain-dir", metavar="DIR", help="domain folder or built-in name (default: the world state's `domain`)")
    parser.add_argument("--domain", type=Path, metavar="D.pddl", help="a PDDL domain file, with --problem instead of a world state")
    parser.add_argument("--problem", type=Path, metavar="P.pddl", help="a PDDL problem file for --domain")
    parser.add_argument("--planner", "-p", default=DEFAULT_PLANNER, help=f"planner name (see `danli planners`; default {DEFAULT_PLANNER}) or "
                                                                         "package.module:Class")
    parser.add_argument("--no-prune", action="store_true", help="keep every instance instead of only the relevant ones")
    parser.add_argument("--explain", action="store_true", help="print which instances were kept or pruned and why, and which dummies were added")
    parser.add_argument("--json", action="store_true", help="print the result as JSON")
    parser.add_argument("--write-pddl", type=Path, metavar="DIR", help="write domain.pddl, problem.pddl (and plan.txt when solved) into DIR")
    parser.add_argument("--timeout", type=float, default=60.0, metavar="S", help="planner time limit in seconds (default 60)")
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    if args.domain or args.problem:
        return _run_pddl(args)
    if args.world is None:
        raise DanliError("plan: expected a world-state file (or --domain D.pddl --problem P.pddl); see `danli plan --help`")
    if not args.goal:
        raise DanliError("plan: expected at least one --goal, e.g. --goal \"Mug isClean\"")
    if args.timeout <= 0:
        raise DanliError(f"--timeout: expected a positive number of seconds, found {args.timeout:g}")
    subgoals = [s for text in args.goal for s in parse_subgoal(text)]
    domain, world = load_world_and_domain(args.world, args.domain_dir)
    result, compiled = plan_subgoals(domain, world, subgoals, args.planner, prune=not args.no_prune, timeout_s=args.timeout)
    if args.write_pddl:
        compiled.write_pddl(args.write_pddl)
        if result.solved:
            atomic_write(args.write_pddl / "plan.txt", format_plan(result.plan, result.cost))
    if args.json:
        print_json({"world": str(args.world), "subgoals": [str(s) for s in subgoals], **result.to_dict()})
    else:
        title = f"plan for {', '.join(f'`{g}`' for g in args.goal)} on {args.world}"
        print_result(result, title, {i.id: i.class_name for i in world.instances}, args.explain or not result.solved)
    return exit_status(result)


def _run_pddl(args: argparse.Namespace) -> int:
    if not (args.domain and args.problem):
        raise DanliError("plan: --domain and --problem go together; give both PDDL files")
    result = plan_pddl(args.domain, args.problem, args.planner, timeout_s=args.timeout)
    if args.write_pddl and result.solved:
        atomic_write(args.write_pddl / "plan.txt", format_plan(result.plan, result.cost))
    if args.json:
        print_json({"domain": str(args.domain), "problem": str(args.problem), **result.to_dict()})
    else:
        print_result(result, f"plan for {args.problem}")
    return exit_status(result)
