"""Every installed planner on the generated TEACh subgoal problems of benchmarks/pruning.py (pruned).

Prints coverage, time, cost and gap per planner (danli_plan.comparison.report), the median grounding +
compilation time of the engines on danli's ground route, the disagreements, and writes the coverage plot.
Run: python benchmarks/all_planners.py [--problems 200] [--seed 0] [--timeout 30] [--workers 1] [--out DIR]
[--planners all] (a rerun with the same --out resumes).
"""

from __future__ import annotations

import argparse
import json
import statistics
from pathlib import Path

from danli_plan.comparison.problems import SubgoalTask
from danli_plan.comparison.report import coverage_plot, failure_lines, summarize, table
from danli_plan.comparison.runner import run_comparison
from danli_plan.files import atomic_write
from danli_plan.planners.registry import installed_planners
from danli_plan.problem_sets import generate_subgoal_problems


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--problems", type=int, default=200)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--timeout", type=float, default=30.0)
    parser.add_argument("--workers", type=int, default=1)
    parser.add_argument("--planners", default="all", help="comma-separated names, or `all` (every installed planner)")
    parser.add_argument("--out", type=Path, default=Path("benchmark-planners"))
    args = parser.parse_args()
    planners = installed_planners() if args.planners == "all" else args.planners.split(",")
    generated = generate_subgoal_problems(args.problems, args.seed, objects=(60, 130))
    tasks = [SubgoalTask(p.name, p.world, p.subgoals) for p in generated]
    records = run_comparison(tasks, planners, args.out, args.timeout, args.workers)
    print(f"{len(tasks)} generated subgoal problems (pruned), {args.timeout:g} s limit per problem, planners: {', '.join(planners)}")
    print(table(summarize(records, planners)), end="")
    ground = [r["details"]["ground_s"] for r in records if "up_problem_s" in r.get("details", {})]
    if ground:
        print(f"grounding + compilation for the unified-planning engines: median {1000 * statistics.median(ground):.0f} ms, "
              f"max {1000 * max(ground):.0f} ms over {len(ground)} solves")
    for line in failure_lines(records, planners, limit=40):
        print(f"  {line}")
    plot = coverage_plot(records, planners, args.out / "planners-coverage.png")
    atomic_write(args.out / "summary.json", json.dumps(summarize(records, planners), indent=1) + "\n")
    if plot:
        print(f"plot: {plot}")


if __name__ == "__main__":
    main()
