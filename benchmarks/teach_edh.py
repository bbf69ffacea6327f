"""Real-data check: import, annotate and plan every EDH instance of a folder, and print the figures.

    python benchmarks/teach_edh.py ../shared/data/teach_edh [--each] [--planner NAME] [--timeout S]

One row per instance (objects, subgoals completed and future, goal conditions at the start against the
file's expected values, plan status, steps and time), then the summary of `danli teach plan --summary`.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from cli.exits import run_reporting
from danli_plan.domain import load_domain
from danli_plan.errors import DanliError
from danli_plan.planners import DEFAULT_PLANNER
from danli_plan.teach.pipeline import PlannedInstance, plan_instance, read_instance, summarise


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("folder", type=Path, help="folder searched for *.json EDH instances (recursively)")
    parser.add_argument("--each", action="store_true", help="one plan per subgoal instead of one for all")
    parser.add_argument("--planner", default=DEFAULT_PLANNER, help=f"planner (default {DEFAULT_PLANNER})")
    parser.add_argument("--timeout", type=float, default=60.0, help="seconds per plan (default 60)")
    args = parser.parse_args(argv)
    domain = load_domain("teach")
    records, failures = [], []
    print("| instance | objects | completed | future | goal conditions (ours / file) | plans solved | steps | time |")
    print("|---|---|---|---|---|---|---|---|")
    for path in sorted(args.folder.rglob("*.json")):
        try:
            read = read_instance(path, domain)
        except DanliError as error:
            failures.append(str(error))
            continue
        record = PlannedInstance(read, plan_instance(read, domain, args.planner, args.timeout, args.each)).to_dict()
        records.append(record)
        plans, goals = record["plans"], record["goal_conditions"]
        solved = sum(p["status"] == "solved" for p in plans)
        seconds = sum(p["times"]["compile_s"] + p["times"]["plan_s"] + p["times"]["validate_s"] for p in plans)
        print(f"| {read.edh.instance_id} | {record['objects']} | {len(read.annotation.completed)} | {len(read.future_subgoals)} "
              f"| {goals['init_satisfied']}/{goals['init_total']} vs {goals['expected_init_satisfied']}/{goals['expected_init_total']} "
              f"| {solved}/{len(plans)} | {sum(len(p['plan']) for p in plans)} | {seconds:.2f} s |")
        sys.stdout.flush()
    summary = summarise(records, failures)
    times = summary["plan_time_s"] or {"median": 0.0, "p95": 0.0, "max": 0.0}
    print()
    print(f"instances imported: {summary['instances']} of {summary['instances'] + summary['failed_to_read']}")
    if summary["objects"]:
        print(f"objects per instance: min {summary['objects']['min']}, median {summary['objects']['median']}, max {summary['objects']['max']}")
    print(f"subgoals annotated: {summary['completed_subgoals']} completed, {summary['future_subgoals']} future")
    print(f"plans solved: {summary['plans_solved']} of {summary['plans']}; subgoals planned {summary['subgoals_planned']} of "
          f"{summary['subgoals_to_plan']}")
    print(f"time per plan: median {times['median'] * 1000:.0f} ms, p95 {times['p95'] * 1000:.0f} ms, max {times['max'] * 1000:.0f} ms")
    print(f"goal conditions at the start equal to the file's: {summary['goal_conditions_match_expected']} of {summary['goal_conditions_checked']}")
    for failure in summary["failures"]:
        print(f"failure: {failure}")
    return 0


if __name__ == "__main__":
    sys.exit(run_reporting(main, "teach_edh.py"))
