"""`danli eval`: run an agent on episodes and report TEACh's metrics (SR, GC, PLW-SR, PLW-GC)."""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import Any

from cli.output import print_json
from danli_plan.agent.agents import AGENTS
from danli_plan.agent.environments import ENVIRONMENTS
from danli_plan.agent.perception import KEYFRAME_DISTANCE, PERCEPTIONS
from danli_plan.agent.subgoals import SOURCES
from danli_plan.detection import DETECTORS
from danli_plan.errors import DanliError
from danli_plan.jobs import BACKENDS
from danli_plan.planners import DEFAULT_PLANNER
from danli_plan.planners.registry import PLANNERS

EPILOG = """examples:
  danli sim generate --n 20 --seed 0 --split unseen --out episodes/
  danli eval episodes/ --agent danli --perception oracle --subgoals oracle --workers 2
  danli eval path/to/teach_edh/valid_seen/          # real TEACh EDH files, scored as TEACh scores them
  danli eval path/to/teach_edh/valid_seen/ --mode tfd --subgoals rules
  danli eval episodes/ --agent pap --out runs/pap.jsonl
  danli eval episodes/ --html-dir runs/failed/   # a viewer page for each failed episode
  danli eval episodes/ --perception noisy --subgoals rules --no-replan
  danli eval episodes/ --perception grounded --detector-noise danli,confusion=0.1
  danli eval episodes/ --perception grounded --keyframe-distance 0        # ground every frame (default: keyframes)
  danli eval episodes/ --subgoals learned --model models/subgoals --backend ray
A rerun with the same --out resumes: episodes already recorded with the same settings are not run again."""


def add_agent_options(parser: argparse.ArgumentParser) -> None:
    """The options that choose the agent, shared by `danli eval` and `danli run`."""
    parser.add_argument("--agent", default="danli", help=AGENTS.help("danli"))
    parser.add_argument("--perception", default="oracle", help=PERCEPTIONS.help("oracle"))
    parser.add_argument("--subgoals", default="oracle", help=SOURCES.help("oracle"))
    parser.add_argument("--environment", default="sim", help=ENVIRONMENTS.help("sim"))
    parser.add_argument("--detector", default="simulator", help="for --perception grounded: " + DETECTORS.help("simulator"))
    parser.add_argument("--detector-noise", default="default", metavar="PRESET[,FIELD=VALUE...]",
                        help="the built-in detector's noise: a preset (none, default, danli) with optional settings, e.g. "
                             "`danli,confusion=0.2,depth=0.01`; fields: min_pixels, miss, erode, confusion, depth, "
                             "state_accuracy, per_state, state_min_area, seed (default: default)")
    parser.add_argument("--keyframe-distance", type=float, default=KEYFRAME_DISTANCE, metavar="M",
                        help="for --perception grounded: ground a frame after a move only once the camera has moved M metres since "
                             "the last grounded frame at the same heading and pitch; frames after turns, looks and interactions, "
                             "and the latest frame whenever the agent clicks, ends a walk or plans, are always grounded "
                             f"(0: every frame; inf: a walk only where it turns, looks or ends; default {KEYFRAME_DISTANCE:g})")
    parser.add_argument("--model", metavar="DIR", help="the trained subgoal predictor's folder, for --subgoals learned")
    parser.add_argument("--no-prune", action="store_true", help="ablation: compile problems without relevance pruning")
    parser.add_argument("--no-replan", action="store_true", help="ablation: plan each subgoal once; exceptions that need a new plan give the "
                                                                 "subgoal up")
    parser.add_argument("--last-subgoal-only", action="store_true", help="ablation: execute only the last predicted subgoal")
    parser.add_argument("--joint", action="store_true", help="plan the subgoal at hand with the next one together (when it does not refer "
                                                             "back to it) if the joint problem plans within --joint-budget; exceptions are "
                                                             "recovered per subgoal (default: each subgoal alone)")
    parser.add_argument("--joint-budget", type=float, default=3.0, metavar="S", help="with --joint, the time a joint plan may take before the "
                                                                                     "agent plans the subgoal at hand alone (default 3)")
    parser.add_argument("--planner", default=DEFAULT_PLANNER, help=f"planner for --agent danli: {', '.join(PLANNERS.names())} "
                        f"or package.module:Class, with options as NAME@key=value (see `danli planners`; default {DEFAULT_PLANNER})")
    parser.add_argument("--plan-timeout", type=float, default=10.0, metavar="S", help="time limit per plan in seconds (default 10); a time-out is "
                                                                                      "an exception the agent handles")
    parser.add_argument("--seed", type=int, default=0, help="seed of the agent's own choices (default 0; each episode also uses its own seed)")
    parser.add_argument("--location-prior", default="default", metavar="FILE|none",
                        help="where the search expects each class: a prior file of `danli prior fit`, none (containers by volume "
                             "alone: the ablation), or default (the domain's location_prior.json, learned from training episodes)")
    parser.add_argument("--mode", default="edh", choices=("edh", "tfd"),
                        help="edh (default): from the instance's start, with the dialog and the driver's actions so far; tfd: from "
                             "the game's start with the whole dialog and no action history, to the whole task's end")


def settings_from(args: argparse.Namespace) -> Any:
    from danli_plan.agent.evaluation import AgentSettings

    settings = AgentSettings(agent=args.agent, perception=args.perception, subgoals=args.subgoals, model=args.model,
                             prune=not args.no_prune, replan=not args.no_replan, last_subgoal_only=args.last_subgoal_only,
                             joint=args.joint, joint_budget_s=args.joint_budget,
                             planner=args.planner, plan_timeout_s=args.plan_timeout, seed=args.seed, environment=args.environment,
                             mode=args.mode, detector=args.detector, detector_noise=args.detector_noise,
                             keyframe_distance=args.keyframe_distance,
                             location_prior=args.location_prior)
    settings.check()
    return settings


def register(commands: Any) -> None:
    parser = commands.add_parser(
        "eval", help="run an agent on episodes; SR, GC, PLW-SR, PLW-GC per task, failure reasons, exceptions",
        description="Run the agent on every episode (each in a fresh simulator), count the task's goal conditions on the "
                    "simulator's true world at the end (for a real TEACh instance, the goal conditions TEACh counts from its "
                    "state changes, in our simulator: not AI2-THOR), and report TEACh's metrics overall and per task, the reasons of the "
                    "failures, and the exceptions the agent met and handled. Each episode's record is appended to --out as it "
                    "finishes; a summary is written next to it (FILE.summary.json).",
        epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("episodes", nargs="+", type=Path,
                        help="folders of episode files (*.json) or episode files: generated episodes, TEACh EDH instances, or "
                             "episodes built from them by `danli teach episode`")
    add_agent_options(parser)
    parser.add_argument("--workers", type=int, default=1, metavar="N", help="episodes run at once (default 1)")
    parser.add_argument("--backend", default="local", help=f"where episodes run: {' or '.join(BACKENDS)} (a local Ray instance, or RAY_ADDRESS)")
    parser.add_argument("--out", type=Path, default=Path("danli-eval.jsonl"), metavar="FILE.jsonl", help="results file (default ./danli-eval.jsonl)")
    parser.add_argument("--html-dir", type=Path, metavar="DIR", help="write a viewer page (docs/viewer.md) for each failed episode run now, "
                        "as DIR/<episode file>.html")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.add_argument("--json", action="store_true", help="print the summary as JSON")
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from danli_plan.agent.evaluation import evaluate, find_episodes
    from danli_plan.agent.report import render, summarize
    from danli_plan.files import atomic_write
    from danli_plan.jobs import check_backend

    if args.workers < 1:
        raise DanliError(f"eval: --workers must be at least 1, found {args.workers}")
    settings = settings_from(args)
    check_backend(args.backend)
    paths, bad = find_episodes(args.episodes)
    for line in bad:
        print(f"skipped {line}", file=sys.stderr)
    start = time.perf_counter()
    records = evaluate(paths, settings, args.out, args.workers, args.backend, progress=not args.no_progress, html_dir=args.html_dir)
    elapsed = time.perf_counter() - start
    summary = {"settings": settings.label, **summarize(records), "skipped_files": bad}
    atomic_write(args.out.with_suffix(".summary.json"), json.dumps(summary, indent=1) + "\n")
    if args.json:
        print_json(summary)
    else:
        print(render(summary, settings.label), end="")
        print(f"{len(paths)} episode(s) in {elapsed:.1f} s; records in {args.out}, summary in {args.out.with_suffix('.summary.json')}")
    if bad:
        print(f"danli eval: {len(bad)} file(s) could not be read and were skipped (listed above)", file=sys.stderr)
        return 2
    return 0
