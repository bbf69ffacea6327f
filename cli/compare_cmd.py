"""`danli compare`: run several planners on the same problems and report them side by side."""

from __future__ import annotations

import argparse
import sys
from dataclasses import replace
from pathlib import Path
from typing import Any

from cli.output import print_json
from danli_plan.comparison.problems import SubgoalTask, load_tasks
from danli_plan.comparison.report import failure_lines, summarize, table, write_reports
from danli_plan.comparison.runner import BACKENDS, run_comparison
from danli_plan.errors import DanliError
from danli_plan.planners import get_planner
from danli_plan.planners.registry import installed_planners

EPILOG = """examples:
  danli compare examples/kitchen.json --goal "Mug isClean" --planners fast-downward,fast-downward-opt
  danli compare --generate 40 --seed 1 --planners fast-downward,fast-downward@search=astar(hmax(axioms=approximate_negative)) --workers 2
  danli compare tasks/*.json benchmarks/pddl/ --planners fast-downward,symk,mypkg.planner:MyPlanner --out runs/cmp
  danli compare --generate 20 --planners all --timeout 30 --out runs/all
A planner that claims `unsolvable` on a problem another planner solved is reported as a disagreement.
A rerun with the same --out resumes: finished (problem, planner) pairs are not run again."""


def register(commands: Any) -> None:
    parser = commands.add_parser(
        "compare", help="run several planners on the same problems; table, CSV, JSON, markdown and a coverage plot",
        description="Plan every problem with every planner (each solve under --timeout, in its own process group), "
                    "append each result to OUT/results.jsonl as it comes (a rerun resumes), and write OUT/summary.{md,csv,json}, "
                    "OUT/results.csv and OUT/coverage.png. PROBLEMS are task files ({\"world\": ..., \"subgoals\": [...]}), "
                    "world-state files with --goal, DOMAIN.pddl:PROBLEM.pddl pairs, or folders with domain.pddl and problem files.",
        epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("problems", nargs="*", help="task files, world states (with --goal), D.pddl:P.pddl pairs, or PDDL folders")
    parser.add_argument("--goal", "-g", action="append", default=[], metavar="SUBGOAL", help="subgoals for world-state files")
    parser.add_argument("--generate", type=int, metavar="N", help="also compare on N generated TEACh subgoal problems (scenes of 60-130 instances)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the generated problems (default 0)")
    parser.add_argument("--planners", "-p", default="fast-downward,fast-downward-opt",
                        help="comma-separated planner names (see `danli planners`), `package.module:Class`, options as NAME@key=value; "
                             "`all`: every installed planner")
    parser.add_argument("--timeout", type=float, default=60.0, metavar="S", help="time limit per solve in seconds (default 60)")
    parser.add_argument("--workers", type=int, default=1, metavar="N", help="problems planned at once (default 1)")
    parser.add_argument("--backend", choices=BACKENDS, default="local", help="local processes (default) or a Ray cluster")
    parser.add_argument("--out", type=Path, default=Path("danli-compare"), metavar="DIR", help="results folder (default ./danli-compare)")
    parser.add_argument("--no-prune", action="store_true", help="compile world-state problems without relevance pruning")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.add_argument("--json", action="store_true", help="print the summary as JSON")
    parser.set_defaults(run=run)


def split_planners(text: str) -> list[str]:
    """Split at commas outside parentheses: search strings contain commas."""
    parts, depth, current = [], 0, ""
    for char in text:
        depth += char == "("
        depth -= char == ")"
        if char == "," and depth == 0:
            parts.append(current.strip())
            current = ""
        else:
            current += char
    parts.append(current.strip())
    return [p for p in parts if p]


def run(args: argparse.Namespace) -> int:
    if args.timeout <= 0 or args.workers < 1:
        raise DanliError("compare: --timeout must be positive and --workers at least 1")
    planners = installed_planners() if args.planners == "all" else split_planners(args.planners)
    usable = []
    for spec in planners:
        try:
            get_planner(spec)
            usable.append(spec)
        except DanliError as error:
            print(f"danli: error: {error}", file=sys.stderr)
    tasks, errors = load_tasks(args.problems, args.goal)
    if args.generate:
        from danli_plan.problem_sets import generate_subgoal_problems

        tasks += [SubgoalTask(p.name, p.world, p.subgoals) for p in generate_subgoal_problems(args.generate, args.seed)]
    if args.no_prune:
        tasks = [replace(t, prune=False) if isinstance(t, SubgoalTask) else t for t in tasks]
    # Unreadable problems are one line each; when none is left, the last of them is the command's error.
    for message in errors[:-1] if not tasks else errors:
        print(f"danli: error: {message}", file=sys.stderr)
    if not tasks and errors:
        raise DanliError(errors[-1])
    if not tasks or not usable:
        raise DanliError("compare: nothing to compare: " + ("no problem could be read" if not tasks else "no planner could be built")
                         + "; see `danli compare --help`")
    records = run_comparison(tasks, usable, args.out, args.timeout, args.workers, args.backend, progress=not args.no_progress)
    names = {t.name for t in tasks}
    records = [r for r in records if r["problem"] in names]
    written = write_reports(records, usable, args.out)
    if args.json:
        print_json(summarize(records, usable))
    else:
        print(f"{len(tasks)} problem(s), {len(usable)} planner(s), time limit {args.timeout:g} s")
        print(table(summarize(records, usable)), end="")
        for line in failure_lines(records, usable):
            print(f"  {line}")
        print("wrote " + ", ".join(str(p) for p in written))
    return 1 if errors or len(usable) < len(planners) else 0
