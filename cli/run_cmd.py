"""`danli run`: run the agent on one episode and print what it did: subgoals, plans, actions, exceptions,
the recovery decisions and the outcome."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from cli.eval_cmd import add_agent_options, settings_from
from cli.output import print_json

EPILOG = """examples:
  danli run episodes/unseen_0003.json
  danli run episodes/unseen_0003.json --agent pap --perception noisy
  danli run episodes/unseen_0003.json --html trace.html
  danli run episodes/unseen_0003.json --json | jq '.trace[] | select(.event == "decision")'"""


def register(commands: Any) -> None:
    parser = commands.add_parser(
        "run", help="run the agent on one episode and print its trace",
        description="Run the agent on one episode in the simulator and print the trace: each subgoal, the plans made for it, "
                    "the actions sent, the exceptions met and the recovery decisions with their reasons, then the scores. "
                    "Exit status 0 when the task succeeded, 1 when not.",
        epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("episode", type=Path, help="an episode file")
    add_agent_options(parser)
    parser.add_argument("--json", action="store_true", help="print the record with the whole trace as JSON")
    parser.add_argument("--html", type=Path, metavar="FILE.html", help="also write the episode's viewer: one self-contained HTML page with "
                        "a timeline of the agent's frames, map, instance table, subgoals, plans and recovery decisions (docs/viewer.md)")
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from danli_plan.agent.evaluation import evaluate_episode, find_episodes
    from danli_plan.agent.report import render_trace
    from danli_plan.viewer import ViewerOutput

    settings = settings_from(args)
    path = find_episodes([args.episode])[0][0]
    record = evaluate_episode(str(path), settings, keep_trace=True, viewer=ViewerOutput(args.html) if args.html else None)
    if args.json:
        print_json(record)
    else:
        print(render_trace(record), end="")
    return 0 if record.get("success") else 1
