"""`danli demo`: plan the demonstration tasks on the example kitchen, run the agent on one generated episode,
and print what happened."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from cli.output import print_json
from danli_plan.demo import EXAMPLE_KITCHEN, run_agent_demo, run_demo


def register(commands: Any) -> None:
    parser = commands.add_parser(
        "demo", help="plan household tasks on the example kitchen, then run the agent on an episode (the quick start)",
        description="Load the example TEACh-size kitchen (over 100 instances) and plan one task per kind of subgoal "
                    "(coffee, rinsing, slicing and toasting, boiling, watering, placing, a sandwich) with the default "
                    "planner, printing each validated plan and its compile and plan times. Then generate one episode "
                    "(a kitchen, a Coffee task, a Commander-Driver dialog) and let the DANLI agent carry it out in the "
                    "built-in simulator, printing its subgoals and TEACh's goal conditions at the end. Exit status 1 "
                    "when a task has no plan or the agent fails.")
    parser.add_argument("--world", type=Path, default=EXAMPLE_KITCHEN, help="world-state file (default: the example kitchen)")
    parser.add_argument("--planner", "-p", default="fast-downward", help="planner name (see `danli planners`)")
    parser.add_argument("--brief", action="store_true", help="one line per task instead of the plans")
    parser.add_argument("--no-agent", action="store_true", help="plan only: skip the agent's episode in the simulator")
    parser.add_argument("--json", action="store_true", help="print the results as JSON ({plans, agent})")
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
    agent = None if args.no_agent else _agent_part(args)
    failures += agent is not None and not agent["success"]
    if args.json:
        print_json({"plans": rows, "agent": agent})
    return 1 if failures else 0


def _agent_part(args: argparse.Namespace) -> dict[str, Any]:
    episode, record = run_agent_demo()
    if not args.json:
        print(f"the agent in the simulator: episode {episode.instance_id} ({episode.task.name}, "
              f"{len(episode.world.instances)} instances)")
        if not args.brief:
            for role, text in episode.dialog_history:
                print(f"  {role}: {text}")
            for outcome in record["subgoals"]:
                verdict = "achieved" if outcome["achieved"] else f"failed: {outcome['reason']}"
                print(f"  subgoal {outcome['executed']}: {verdict} ({outcome['plans']} plan(s))")
        verdict = "success" if record["success"] else f"failure ({record['failure']})"
        print(f"  {verdict}: {record['final_satisfied']} of {record['final_total']} goal conditions met, "
              f"{record['agent_length']} actions (the oracle's reference: {record['reference_length']}); "
              "`danli sim generate` and `danli run` for more")
    return record
