"""Issue #19's plan quality: the default's plan cost against an optimal planner's, and the time of each, side by side.

On the pruning benchmark's generated subgoal problems (`generate_subgoal_problems`, pruned), plan with the
default, the planners of `--compare` (lama-first, the default before issue #19) and an optimal planner; on the
problems the optimal planner solves, print each planner's cost gap (mean, and the share of problems within 5%
of the optimum), and every planner's median and p95 time over all problems.
Run: python benchmarks/plan_quality.py [--problems 60] [--seed 0] [--timeout 10] [--optimal fast-downward-opt]
     [--compare fast-downward-first] [--workers 1] [--out DIR] (a rerun with the same --out resumes).
"""

from __future__ import annotations

import argparse
import statistics
import sys
from pathlib import Path

from cli.exits import run_reporting
from danli_plan.comparison.problems import SubgoalTask
from danli_plan.comparison.runner import run_comparison
from danli_plan.planners import DEFAULT_PLANNER
from danli_plan.problem_sets import generate_subgoal_problems


def percentile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, round(q * (len(ordered) - 1)))]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--problems", type=int, default=60)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--timeout", type=float, default=10.0)
    parser.add_argument("--optimal", default="fast-downward-opt", help="the optimal planner the costs are measured against")
    parser.add_argument("--compare", default="fast-downward-first", help="other planners, comma-separated ('' for none)")
    parser.add_argument("--workers", type=int, default=1)
    parser.add_argument("--out", type=Path, default=Path("benchmark-plan-quality"))
    args = parser.parse_args()
    tasks = [SubgoalTask(p.name, p.world, p.subgoals) for p in generate_subgoal_problems(args.problems, args.seed)]
    planners = [DEFAULT_PLANNER, *filter(None, args.compare.split(",")), args.optimal]
    records = run_comparison(tasks, planners, args.out, args.timeout, args.workers)
    by = {(r["problem"], r["planner"]): r for r in records}
    optimum = {t.name: by[(t.name, args.optimal)]["cost"] for t in tasks if by[(t.name, args.optimal)]["status"] == "solved"}
    print(f"{len(tasks)} generated subgoal problems (seed {args.seed}, pruned), {args.timeout:g} s limit; "
          f"{args.optimal} solves {len(optimum)}")
    print(f"{'planner':<22} {'solved':>7} {'gap mean':>9} {'<=5%':>6} {'cost/opt':>9} {'median ms':>10} {'p95 ms':>8}")
    for planner in planners:
        mine = [by[(t.name, planner)] for t in tasks]
        solved = [r for r in mine if r["status"] == "solved"]
        both = [r for r in solved if r["problem"] in optimum and optimum[r["problem"]]]
        gaps = [r["cost"] / optimum[r["problem"]] - 1 for r in both]
        total = sum(r["cost"] for r in both) / sum(optimum[r["problem"]] for r in both) if both else float("nan")
        times = [r["time_s"] * 1000 for r in mine]
        print(f"{planner:<22} {len(solved):>3}/{len(mine):<3} {100 * statistics.mean(gaps) if gaps else float('nan'):>8.1f}% "
              f"{100 * sum(g <= 0.05 for g in gaps) / max(1, len(gaps)):>5.0f}% {total:>9.3f} {statistics.median(times):>10.0f} "
              f"{percentile(times, 0.95):>8.0f}")


if __name__ == "__main__":
    sys.exit(run_reporting(main, "plan_quality.py"))
