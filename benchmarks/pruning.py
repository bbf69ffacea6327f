"""DANLI's pruning table: plan-search fail rate and runtime without and with relevance pruning.

Generated TEACh subgoal problems over scenes of 60 to 130 instances, planned with DANLI's configuration
(Fast Downward, A* with h^max) and with danli's default planner, each without and with pruning, side
by side in one run. DANLI reported 24.3% -> 9.1% failures and 94.64 s -> 4.37 s (120 s limit).
Run: python benchmarks/pruning.py [--problems 200] [--seed 0] [--timeout 10] [--workers 2] [--out DIR]
(a rerun with the same --out resumes).
"""

from __future__ import annotations

import argparse
import statistics
import sys
from dataclasses import replace
from pathlib import Path

from cli.exits import run_reporting
from danli_plan.comparison.problems import SubgoalTask
from danli_plan.comparison.report import coverage_plot
from danli_plan.comparison.runner import run_comparison
from danli_plan.problem_sets import generate_subgoal_problems

CONFIGS = (("A* h^max (DANLI)", "fast-downward-opt"), ("danli's default", "fast-downward"))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--problems", type=int, default=200)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--timeout", type=float, default=10.0)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--out", type=Path, default=Path("benchmark-pruning"))
    args = parser.parse_args()
    generated = generate_subgoal_problems(args.problems, args.seed, objects=(60, 130))
    pruned = [SubgoalTask(p.name, p.world, p.subgoals) for p in generated]
    unpruned = [replace(t, name=f"{t.name}/unpruned", prune=False) for t in pruned]
    records = run_comparison(pruned + unpruned, [planner for _, planner in CONFIGS], args.out, args.timeout, args.workers)
    sizes = [len(p.world["instances"]) for p in generated]
    print(f"{len(generated)} generated subgoal problems, scenes of {min(sizes)}-{max(sizes)} instances "
          f"(median {statistics.median(sizes):.0f}), {args.timeout:g} s limit per problem")
    print(f"{'planner':<22} {'pruning':<8} {'fail rate':>9} {'mean s':>8} {'median ms':>10} {'p95 ms':>8} {'objects':>8}")
    medians = {}
    for label, planner in CONFIGS:
        for prune in (False, True):
            mine = [r for r in records if r["planner"] == planner and r["problem"].endswith("/unpruned") != prune]
            times = sorted(r["time_s"] for r in mine)
            failed = sum(r["status"] != "solved" for r in mine)
            objects = statistics.mean(r.get("kept") or 0 for r in mine)
            medians[(planner, prune)] = statistics.median(times)
            print(f"{label:<22} {'yes' if prune else 'no':<8} {100 * failed / len(mine):>8.1f}% {statistics.mean(times):>8.2f} "
                  f"{statistics.median(times) * 1000:>10.0f} {times[int(0.95 * (len(times) - 1))] * 1000:>8.0f} {objects:>8.1f}")
    for label, planner in CONFIGS:
        print(f"{label}: unpruned / pruned median time {medians[(planner, False)] / medians[(planner, True)]:.1f}x")
    relabelled = [{**r, "planner": f"{r['planner']}{' unpruned' if r['problem'].endswith('/unpruned') else ''}"} for r in records]
    names = [f"{p}{suffix}" for _, p in CONFIGS for suffix in ("", " unpruned")]
    plot = coverage_plot(relabelled, names, args.out / "pruning-coverage.png")
    if plot:
        print(f"plot: {plot}")


if __name__ == "__main__":
    sys.exit(run_reporting(main, "pruning.py"))
