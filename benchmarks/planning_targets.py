"""Issues #2 and #19's targets: compile+plan time per subgoal on the example kitchen, pruned and unpruned.

For every predicate and several patients each, plan with pruning (default planner) and without, side by
side in one run, and print the floor (the fastest subgoal's median), the median, p95 and max of
compile+plan+validate time, failures, and the ratios; `--before-19` adds the pruned runs as they were before
issue #19 (grounding in a sandboxed child, the planner looked up per call), `--danli` DANLI's configuration
(A* h^max on unpruned problems).
Run: python benchmarks/planning_targets.py [--world examples/kitchen.json] [--repeat 3] [--unpruned-timeout 60]
     [--pruned-only] [--before-19] [--danli]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from contextlib import nullcontext
from pathlib import Path
from unittest import mock

from cli.exits import run_reporting
from danli_plan.pddl.grounder import STATIC_GROUNDINGS
from danli_plan.planners import fd_planner, get_planner
from danli_plan.planning import PlanResult, plan_subgoals
from danli_plan.subgoal import parse_subgoal
from danli_plan.world_io import load_world_and_domain

SUBGOALS = [
    "Mug simbotIsFilledWithCoffee", "Coffee parentReceptacles DiningTable", "Cup isFilledWithLiquid",
    "Plate isClean", "Mug isClean", "Bowl isClean", "Pan isClean",
    "Potato isCooked", "BreadSliced isCooked", "Toast parentReceptacles Plate", "PotatoSliced isCooked",
    "Potato simbotIsBoiled", "Egg simbotIsBoiled",
    "Bread isSliced", "Tomato isSliced", "Lettuce isSliced", "Potato isSliced",
    "HousePlant isFilledWithLiquid", "Pot isFilledWithLiquid", "Bowl isFilledWithLiquid",
    "Mug isPickedUp", "Knife isPickedUp", "Apple isPickedUp",
    "Apple parentReceptacles Plate", "TomatoSliced parentReceptacles Plate", "Mug parentReceptacles DiningTable",
    "Fork parentReceptacles Tables", "Potato parentReceptacles Fridge",
    "SinkBasin_0 isClear",
    "Sandwich parentReceptacles DiningTable", "Salad parentReceptacles DiningTable", "PlateOfToast parentReceptacles DiningTable",
]


def percentile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, round(q * (len(ordered) - 1)))]


def measure(world_path: Path, prune: bool, repeat: int, timeout_s: float, planner: str = "fast-downward",
            before_19: bool = False, replan: bool = False) -> tuple[list[list[float]], list[tuple[str, PlanResult]]]:
    """Times per subgoal (one per repeat) and each subgoal's last result; every call grounds afresh, except with
    `replan` (one untimed call first, then the static grounding it left is reused); `before_19` grounds every
    problem in the sandboxed child and looks the planner up for every call, as before issue #19."""
    domain, world = load_world_and_domain(world_path)
    times: list[list[float]] = []
    results = []
    with mock.patch.object(fd_planner, "INLINE_OBJECTS", -1) if before_19 else nullcontext():
        for text in SUBGOALS:
            subgoals = parse_subgoal(text)
            times.append([])
            if replan:
                plan_subgoals(domain, world, subgoals, planner, prune=prune, timeout_s=timeout_s)
            for _ in range(repeat):
                if not replan:
                    STATIC_GROUNDINGS.clear()
                start = time.perf_counter()
                engine = get_planner(planner) if before_19 else planner
                result, _ = plan_subgoals(domain, world, subgoals, engine, prune=prune, timeout_s=timeout_s)
                times[-1].append(time.perf_counter() - start)
            results.append((text, result))
    return times, results


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--world", type=Path, default=Path(__file__).resolve().parent.parent / "examples" / "kitchen.json")
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--unpruned-timeout", type=float, default=60.0)
    parser.add_argument("--pruned-only", action="store_true", help="skip the (slow) unpruned runs")
    parser.add_argument("--replan", action="store_true", help="also the default's calls on a problem grounded before "
                                                              "(static grounding reused, as in the agent's replans)")
    parser.add_argument("--before-19", action="store_true", help="also the pruned runs as before issue #19 (sandboxed grounding, "
                                                                 "planner looked up per call)")
    parser.add_argument("--danli", action="store_true", help="also DANLI's configuration: A* h^max (fast-downward-opt) unpruned")
    parser.add_argument("--compare", default="fast-downward-translator",
                        help="planners to run on the pruned problems beside the default, comma-separated ('' for none)")
    args = parser.parse_args()
    measure(args.world, True, 1, 10.0)  # warm caches (domain parse, translator import)
    rows: dict[str, tuple[list[list[float]], list[tuple[str, PlanResult]]]] = {}
    modes: list[tuple[str, str, bool, float, bool, bool]] = [("pruned", "fast-downward", True, 60.0, False, False)]
    modes += [("pruned, replanned", "fast-downward", True, 60.0, False, True)] if args.replan else []
    modes += [("pruned, before #19", "fast-downward", True, 60.0, True, False)] if args.before_19 else []
    modes += [(f"pruned, {name}", name, True, 60.0, False, False) for name in filter(None, args.compare.split(","))]
    if not args.pruned_only:
        modes.append(("unpruned", "fast-downward", False, args.unpruned_timeout, False, False))
    if args.danli:
        modes.append(("DANLI's (A* h^max, unpruned)", "fast-downward-opt", False, args.unpruned_timeout, False, False))
    for label, planner, prune, timeout, before_19, replan in modes:
        rows[label] = measure(args.world, prune, args.repeat if prune else 1, timeout, planner, before_19, replan)
    print(f"{len(SUBGOALS)} subgoals on {args.world} (compile + plan + validate per subgoal; default planner fast-downward)")
    print(f"{'':<36} {'floor':>9} {'median':>9} {'p95':>9} {'max':>9} {'solved':>8} {'objects':>9} {'cost':>7}")
    for label, (per_subgoal, results) in rows.items():
        times = [t for ts in per_subgoal for t in ts]
        floor = min(statistics.median(ts) for ts in per_subgoal)
        solved = sum(r.solved for _, r in results)
        objects = statistics.mean(r.kept_objects for _, r in results)
        cost = sum(r.cost or 0 for _, r in results if r.solved)
        print(f"{label:<36} {floor * 1000:>7.0f}ms {statistics.median(times) * 1000:>7.0f}ms {percentile(times, 0.95) * 1000:>7.0f}ms "
              f"{max(times) * 1000:>7.0f}ms {solved:>4}/{len(results):<3} {objects:>9.1f} {cost:>7g}")
    pruned = statistics.median(t for ts in rows["pruned"][0] for t in ts)
    for label in rows:
        if label != "pruned":
            ratio = statistics.median(t for ts in rows[label][0] for t in ts) / pruned
            capped = f" (unpruned runs capped at {args.unpruned_timeout:g} s)" if "unpruned" in label else ""
            print(f"{label} / pruned median time: {ratio:.1f}x{capped}")
    for text, result in rows["pruned"][1]:
        if not result.solved:
            print(f"FAILED with pruning: {text}: {result.status} {result.message.splitlines()[0] if result.message else ''}")
    print("\nper subgoal (pruned): steps, cost, kept objects, plan ms")
    for text, result in rows["pruned"][1]:
        print(f"  {text:<45} {len(result.plan):>3} {result.cost or 0:>6g} {result.kept_objects:>4} {result.plan_s * 1000:>6.0f}")


if __name__ == "__main__":
    sys.exit(run_reporting(main, "planning_targets.py"))
