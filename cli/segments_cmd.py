"""`danli edh-segments`: EDH-style training instances cut from generated episodes, annotated as TEACh's are."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from cli.output import print_json


def register(commands: Any) -> None:
    parser = commands.add_parser(
        "edh-segments", help="cut generated episodes into EDH-style instances annotated from their state changes",
        description="Cut every generated episode under EPISODES at PER_EPISODE points: the history grows by the "
                    "reference actions before the cut, the future is the next 1 to 8 interactions, and the instance "
                    "is written in TEACh's EDH layout with danli_subgoals annotated from the state changes of that "
                    "future, as real TEACh instances are (incidental moves included). The subgoal predictor trains on "
                    "them as instances whose horizon is the next steps (docs/subgoal-predictor.md). Deterministic for "
                    "the seed; an interrupted run resumes.")
    parser.add_argument("episodes", type=Path, nargs="+", metavar="EPISODES", help="episode folders or files")
    parser.add_argument("--out", type=Path, required=True, metavar="DIR", help="folder for the instance files")
    parser.add_argument("--per-episode", type=int, default=2, metavar="N", help="cuts per episode (default 2)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the cut points (default 0)")
    parser.add_argument("--interleaved", action="store_true",
                        help="cut where the commander has just told a step, with the dialog said step by step and "
                             "stopped at the cut, the driver's turns as Text actions in the history and the future "
                             "up to the driver's next turn (episodes generated with step records only)")
    parser.add_argument("--teach-diff", action="store_true",
                        help="record each instance's scene as TEACh does, a diff: init_state_diff holds only what "
                             "changed since the episode began (default: every true state), for judging subgoal sources on "
                             "what a real instance records; the scene cannot be rebuilt from it")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.add_argument("--json", action="store_true", help="print the count as JSON")
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from danli_plan.domain import load_domain
    from learned.segments import write_segments

    written = write_segments(args.episodes, args.out, load_domain("teach"), args.per_episode, args.seed, not args.no_progress,
                             args.interleaved, args.teach_diff)
    if args.json:
        print_json({"out": str(args.out), "written": written})
    else:
        print(f"wrote {written} EDH segments into {args.out}")
    return 0
