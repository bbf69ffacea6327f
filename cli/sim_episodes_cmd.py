"""`danli sim generate` and `danli sim show`: write episode files, and look at one. Registered in the `sim`
group by cli/sim_cmd.py's SUBCOMMANDS."""

from __future__ import annotations

import argparse
import re
from pathlib import Path
from typing import Any

from cli.output import print_json
from danli_plan.errors import DanliError, did_you_mean
from danli_plan.planners import REFERENCE_PLANNER

TASKS_HELP = ("comma-separated task families (default: all twelve): " "Water Plant, Coffee, Plate Of Toast, Boil X, "
              "N Slices Of X In Y, N Cooked Slices Of X In Y, Clean All X, Put All X On Y, Put All X In One Y, Sandwich, "
              "Salad, Breakfast; case, spaces and dashes do not matter (`plate-of-toast`)")


def _squash(name: str) -> str:
    return re.sub(r"[^a-z0-9]", "", name.lower())


def parse_families(text: str | None) -> tuple[str, ...]:
    """Family names from `--tasks` (`coffee,Water Plant,put-all-x-on-y`), checked, with a hint."""
    from danli_plan.tasks.families import FAMILIES

    if text is None:
        return FAMILIES
    by_key = {_squash(f): f for f in FAMILIES}
    chosen = []
    for part in (p.strip() for p in text.split(",")):
        if not part:
            continue
        if _squash(part) not in by_key:
            raise DanliError(f"--tasks: unknown task family `{part}`; expected one of {', '.join(FAMILIES)}{did_you_mean(part, FAMILIES)}")
        chosen.append(by_key[_squash(part)])
    if not chosen:
        raise DanliError("--tasks: expected at least one task family")
    return tuple(dict.fromkeys(chosen))


# -- danli sim generate ---------------------------------------------------------------------------
def add_generate(group: Any) -> None:
    parser = group.add_parser(
        "generate", help="generate episodes: scene, task, dialog, gold subgoals, oracle reference actions",
        description="Write N episode files (docs/episodes.md) into OUT: a seeded kitchen, a TEACh task that fits it, a "
                    "Commander-Driver dialog, the gold DANLI subgoals, an optional history of driver actions (EDH style) "
                    "and the oracle's reference actions, checked in the simulator to reach the goal (an episode whose "
                    "oracle fails is regenerated). Deterministic for the seed; an interrupted run resumes, keeping the "
                    "episodes already written.")
    parser.add_argument("--n", type=int, default=100, help="number of episodes (default: 100)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the run (default: 0)")
    parser.add_argument("--out", type=Path, required=True, metavar="DIR", help="folder for the episode files <split>_<nnnn>.json")
    parser.add_argument("--tasks", metavar="LIST", help=TASKS_HELP)
    parser.add_argument("--split", choices=("seen", "unseen"), default="seen",
                        help="seen floor plans, or the unseen ones no seen scene uses (default: seen)")
    parser.add_argument("--planner", "-p", default=REFERENCE_PLANNER,
                        help=f"planner of the oracle (see `danli planners`; default {REFERENCE_PLANNER}, which has no time budget inside, "
                             "so the same seed gives the same files on any machine)")
    parser.add_argument("--incidental", type=float, default=0.0, metavar="P",
                        help="probability per gold step of an incidental move before it, as real TEACh drivers make "
                             "(an object cleared out of the sink, the apple put on the counter before slicing, a thing "
                             "picked up and put back); recorded in extras.incidental, never undoing a step or changing "
                             "the goal conditions (default 0: none, the files of before; docs/episodes.md)")
    parser.add_argument("--workers", type=int, default=1, help="processes generating episodes side by side (default: 1); "
                                                               "the files do not depend on it")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.add_argument("--json", action="store_true", help="print the summary as JSON")
    parser.set_defaults(run=run_generate)


def run_generate(args: argparse.Namespace) -> int:
    from danli_plan.sim.episode_generation import generate_episodes

    if args.n < 0:
        raise DanliError(f"--n: expected a number of episodes >= 0, found {args.n}")
    if args.workers < 1:
        raise DanliError(f"--workers: expected a number of processes >= 1, found {args.workers}")
    summary = generate_episodes(args.out, args.n, args.seed, args.split, parse_families(args.tasks), args.planner,
                                progress=not args.no_progress, workers=args.workers, incidental=args.incidental)
    data = summary.to_dict()
    if args.json:
        print_json(data)
        return 0
    print(f"{args.out}: {summary.written} episodes written, {summary.resumed} kept from before, {summary.seconds:.1f} s; "
          f"{summary.regenerated} regenerated ({summary.extra_attempts} extra attempts)")
    for reason, count in summary.reasons.most_common():
        print(f"  regenerated because {reason}: {count}")
    print(f"  {'task':<28} {'episodes':>8} {'mean actions':>13} {'min':>5} {'max':>5}")
    lengths: dict[str, dict[str, float]] = data["reference_lengths"]  # type: ignore[assignment]
    for name, row in lengths.items():
        print(f"  {name:<28} {row['episodes']:>8} {row['mean']:>13} {row['min']:>5} {row['max']:>5}")
    return 0


# -- danli sim show -------------------------------------------------------------------------------
def add_show(group: Any) -> None:
    parser = group.add_parser(
        "show", help="summarise an episode file; write its map with the reference path",
        description="Print an episode's task, goal conditions, dialog, gold subgoals and reference length, after "
                    "replaying the reference actions in the simulator; with --png, write the top-down map with the "
                    "path they walk.")
    parser.add_argument("episode", type=Path, metavar="EPISODE", help="an episode file written by `danli sim generate`")
    parser.add_argument("--png", type=Path, metavar="OUT", help="write the top-down map here")
    parser.add_argument("--json", action="store_true", help="print the summary as JSON")
    parser.set_defaults(run=run_show)


def run_show(args: argparse.Namespace) -> int:
    from danli_plan.episode import load_episode
    from danli_plan.sim import write_map_png
    from danli_plan.sim.replay import episode_scene, replay

    episode = load_episode(args.episode)
    replayed = replay(episode)
    if args.png:
        write_map_png(episode_scene(episode), args.png, path_poses=list(replayed.path))
    summary = {
        "instance_id": episode.instance_id, "split": episode.split, "task": episode.task.to_dict(),
        "description": episode.task.description, "instances": len(episode.world.instances),
        "goal_conditions": {"total": episode.init_goal_conditions_total, "satisfied": episode.init_goal_conditions_satisfied},
        "dialog_history": [list(t) for t in episode.dialog_history],
        "subgoals": {"completed": [str(s) for s in episode.completed_subgoals], "future": [str(s) for s in episode.future_subgoals]},
        "history_actions": len(episode.driver_action_history), "reference_actions": len(episode.driver_actions_future),
        "replay": {"failed_actions": replayed.failed_actions, **replayed.status.to_dict()},
    }
    if args.json:
        print_json(summary)
        return 0
    params = ", ".join(f"{k}={v}" for k, v in episode.task.params.items() if v not in (0, "0"))
    print(f"{episode.instance_id} ({episode.split}): {episode.task.name}{f' ({params})' if params else ''}: {episode.task.description}")
    print(f"  {len(episode.world.instances)} instances; goal conditions at the start: "
          f"{episode.init_goal_conditions_satisfied} of {episode.init_goal_conditions_total} met")
    print("  dialog:")
    for role, text in episode.dialog_history:
        print(f"    {role}: {text}")
    if episode.completed_subgoals:
        print(f"  done already ({len(episode.driver_action_history)} driver actions): "
              + "; ".join(str(s) for s in episode.completed_subgoals))
    print("  gold subgoals to do: " + "; ".join(str(s) for s in episode.future_subgoals))
    verdict = "reaches the goal" if replayed.status.success else f"does NOT reach the goal ({'; '.join(replayed.status.unsatisfied[:3])})"
    print(f"  reference: {len(episode.driver_actions_future)} actions; replayed: {replayed.failed_actions} failed, {verdict}")
    if args.png:
        print(f"  map: {args.png}")
    return 0
