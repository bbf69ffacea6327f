"""`danli teach import | annotate | plan | episode | export`: TEACh EDH instances in, our episodes out."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from cli.output import print_json, print_result
from danli_plan.domain import DomainSpec, load_domain
from danli_plan.errors import DanliError
from danli_plan.jobs import BatchProgress, RecordFiles, run_resumable
from danli_plan.planners import DEFAULT_PLANNER
from danli_plan.subgoal import Subgoal
from danli_plan.teach.pipeline import (
    PlannedInstance,
    ReadInstance,
    file_stem,
    plan_instance,
    read_instance,
    save_instance,
    summarise,
)

EPILOG = """examples:
  danli teach import data/edh/*.json --out imported/
  danli teach annotate data/edh/0a7f.edh4.json
  danli teach plan data/edh/0a7f.edh4.json --json
  danli teach plan data/edh/*.json --each --out plans/ --summary
  danli teach episode data/edh/*.json --out real_episodes/ && danli eval real_episodes/
  danli teach episode data/edh/0a7f.edh4.json --out real_tfd/ --mode tfd
  danli teach export episodes/ --out edh/"""


def register(commands: Any) -> None:
    parser = commands.add_parser(
        "teach", help="TEACh interop: import EDH instances as world states, annotate and plan their subgoals, export episodes",
        description="Read TEACh EDH instances (validated: a bad file is one line naming the file and field, and the "
                    "other files of a batch still run), import them as world states with the AI2-THOR objectId of "
                    "every instance, derive DANLI subgoals and TEACh's goal conditions from their state changes, plan "
                    "the future subgoals; and write danli episodes in the EDH layout. See docs/teach.md.",
        epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="teach_command", metavar="ACTION", required=True)

    imp = sub.add_parser("import", help="write each instance's world state and objectId mapping into DIR",
                         description="For each EDH file write DIR/<instance>.world.json (docs/world-state.md) and "
                                     "DIR/<instance>.teach.json (objectId of every instance, what could not be imported, "
                                     "the annotated subgoals, the goal conditions). Exit 2 if any file was bad.")
    _inputs(imp)
    imp.add_argument("--out", type=Path, required=True, metavar="DIR", help="folder for the world states (created if missing)")
    imp.add_argument("--json", action="store_true", help="print a JSON list with one record per instance")
    imp.set_defaults(run=run_import)

    ann = sub.add_parser("annotate", help="print the completed and future subgoals and the goal conditions",
                         description="Derive DANLI subgoals from init_state_diff (completed) and state_changes (future), "
                                     "and TEACh's goal conditions from state_changes, counted on the imported world state "
                                     "next to the file's expected_init_goal_conditions_*.")
    _inputs(ann)
    ann.add_argument("--json", action="store_true", help="print a JSON list with one record per instance (danli_subgoals, goal_conditions, ...)")
    ann.set_defaults(run=run_annotate)

    plan = sub.add_parser("plan", help="plan the annotated future subgoals on each imported world state",
                          description="Import each instance, annotate it (or take its own danli_subgoals), and plan the "
                                      "future subgoals together (one plan), or with --each one plan per subgoal from the "
                                      "start state. Exit status: 0 all planned, 1 some had no plan, 2 a file was bad.")
    _inputs(plan)
    plan.add_argument("--planner", "-p", default=DEFAULT_PLANNER, help=f"planner name (see `danli planners`; default {DEFAULT_PLANNER})")
    plan.add_argument("--timeout", type=float, default=60.0, metavar="S", help="planner time limit per plan in seconds (default 60)")
    plan.add_argument("--each", action="store_true", help="one plan per subgoal instead of one plan for all")
    plan.add_argument("--out", type=Path, metavar="DIR", help="write DIR/<instance>.plan.json; instances already there are "
                                                               "not planned again (resume after an interruption)")
    plan.add_argument("--summary", action="store_true", help="end with the figures over all instances (objects, subgoals, times, failures)")
    plan.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")
    plan.add_argument("--json", action="store_true", help='print one JSON object {"instances": [...], "summary": {...}} at the end')
    plan.set_defaults(run=run_plan)

    episode = sub.add_parser("episode", help="build each instance's scene in the simulator: a runnable episode file",
                             description="Turn each EDH instance into a runnable episode: every object at the position its "
                                         "objectId (or record) gives, with its class's default box where the record has "
                                         "none; parents the file does not give inferred (the nearest compatible "
                                         "receptacle below); the history's effects; a room around the objects; the agent "
                                         "at its logged pose. Writes DIR/<instance>.episode.json (.tfd.episode.json with "
                                         "--mode tfd), which `danli run` and `danli eval` take (as they take the EDH "
                                         "files themselves), and prints what was inferred. Exit 2 if any file was bad.")
    episode.add_argument("instances", type=Path, nargs="+", metavar="EDH.json", help="EDH instance files")
    episode.add_argument("--out", type=Path, required=True, metavar="DIR", help="folder for the episode files (created if missing)")
    episode.add_argument("--mode", default="edh", choices=("edh", "tfd"),
                         help="edh (default): the scene at the instance's start; tfd: the game's start, the whole dialog, the whole goal")
    episode.add_argument("--json", action="store_true", help="print a JSON list with each instance's file and scene summary")
    episode.set_defaults(run=run_episode)

    export = sub.add_parser("export", help="write danli episodes in TEACh's EDH layout",
                            description="Write each danli episode (a file, or the *.json of a folder) as DIR/<instance>.json "
                                        "in the EDH layout: AI2-THOR objectIds, object records, init_state_diff, "
                                        "state_changes, the dialog and action histories, danli_subgoals kept. Importing "
                                        "the result gives the episode's world back.")
    export.add_argument("episodes", type=Path, nargs="+", metavar="EPISODE", help="episode files or folders of them")
    export.add_argument("--out", type=Path, required=True, metavar="DIR", help="folder for the EDH files")
    export.set_defaults(run=run_export)


def _inputs(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("instances", type=Path, nargs="+", metavar="EDH.json", help="EDH instance files")
    parser.add_argument("--skip-unknown", action="store_true", help="leave out objects of classes the ontology does not know "
                                                                    "(listed in the notes) instead of refusing the file")


def _each_instance(args: argparse.Namespace, domain: DomainSpec, failures: list[str]) -> Any:
    """The instances that read well; each bad file is one line on stderr and joins `failures`."""
    for path in args.instances:
        try:
            yield read_instance(path, domain, args.skip_unknown)
        except DanliError as error:
            print(f"danli: error: {error}", file=sys.stderr)
            failures.append(str(error))


def run_import(args: argparse.Namespace) -> int:
    domain = load_domain("teach")
    failures: list[str] = []
    records = []
    for read in _each_instance(args, domain, failures):
        world_path, info_path = save_instance(read, args.out)
        if args.json:
            records.append({**read.to_dict(), "world": str(world_path), "info": str(info_path)})
            continue
        print(f"{read.edh.source} -> {world_path}: {len(read.scene.world.instances)} instances, "
              f"{len(read.annotation.completed)} completed and {len(read.annotation.future)} future subgoals")
        for note in read.scene.notes:
            print(f"  note: {note}")
    if args.json:
        print_json(records)
    return 2 if failures else 0


def run_annotate(args: argparse.Namespace) -> int:
    domain = load_domain("teach")
    failures: list[str] = []
    records = []
    for read in _each_instance(args, domain, failures):
        if args.json:
            records.append(read.to_dict())
            continue
        _print_annotation(read)
    if args.json:
        print_json(records)
    return 2 if failures else 0


def _triple(subgoal: Subgoal) -> str:
    destination = f", {subgoal.destination}" if subgoal.destination else ""
    return f"({subgoal.patient}, {subgoal.predicate}{destination})"


def _print_annotation(read: ReadInstance) -> None:
    print(f"{read.edh.instance_id} ({read.edh.source}): {len(read.scene.world.instances)} instances")
    print("  completed: " + (", ".join(_triple(s) for s in read.annotation.completed) or "none"))
    print("  future:    " + (", ".join(_triple(s) for s in read.future_subgoals) or "none"))
    for line in read.annotation.skipped:
        print(f"  skipped:   {line}")
    expected = read.edh.expected_init_total, read.edh.expected_init_satisfied
    shown = f" (the file expects {expected[1]} of {expected[0]})" if expected[0] is not None else ""
    print(f"  goal conditions: {len(read.components)} components; at the start {read.start.satisfied} of {read.start.total} met{shown}")


def run_plan(args: argparse.Namespace) -> int:
    if args.timeout <= 0:
        raise DanliError(f"--timeout: expected a positive number of seconds, found {args.timeout:g}")
    domain = load_domain("teach")
    failures: list[str] = []
    reads = list(_each_instance(args, domain, failures))
    keys = [read.edh.instance_id for read in reads]
    paths = {key: args.out / f"{file_stem(key)}.plan.json" for key in keys} if args.out else {}
    jobs = [(key, (read, domain, args.planner, args.timeout, args.each, not args.json)) for key, read in zip(keys, reads, strict=True)]
    progress = BatchProgress("instances", lambda record: False, "", enabled=len(args.instances) > 1 and not args.no_progress)
    by_key = {record["instance_id"]: record for record in run_resumable(
        jobs, _plan_instance, RecordFiles(paths, lambda record: record["instance_id"]), lambda record: record["instance_id"],
        progress=progress)}
    records = [by_key[key] for key in keys]
    summary = summarise(records, failures)
    if args.json:
        print_json({"instances": records, "summary": summary})
    elif args.summary:
        _print_summary(summary)
    if failures:
        return 2
    return 0 if summary["plans"] == summary["plans_solved"] else 1


def _plan_instance(read: ReadInstance, domain: DomainSpec, planner: str, timeout: float, each: bool, show: bool) -> dict[str, Any]:
    """The plan record of one instance (a job of `run_resumable`), printed as it comes when `show`."""
    planned = PlannedInstance(read, plan_instance(read, domain, planner, timeout, each))
    if show:
        _print_plans(planned)
    return planned.to_dict()


def _print_plans(planned: PlannedInstance) -> None:
    _print_annotation(planned.read)
    classes = {i.id: i.class_name for i in planned.read.scene.world.instances}
    if not planned.plans:
        print("  nothing to plan")
    for plan in planned.plans:
        title = "  " + ", ".join(str(s) for s in plan.subgoals)
        print_result(plan.result, title, classes)
    print()


def _print_summary(summary: dict[str, Any]) -> None:
    objects, times = summary["objects"], summary["plan_time_s"]
    print(f"instances read: {summary['instances']} ({summary['failed_to_read']} failed)")
    if objects:
        print(f"objects per instance: min {objects['min']}, median {objects['median']}, max {objects['max']}")
    print(f"subgoals annotated: {summary['completed_subgoals']} completed, {summary['future_subgoals']} future")
    print(f"plans: {summary['plans_solved']} of {summary['plans']} solved; subgoals planned {summary['subgoals_planned']} of "
          f"{summary['subgoals_to_plan']}")
    if times:
        print(f"time per plan (compile + plan + validate): median {times['median'] * 1000:.0f} ms, p95 {times['p95'] * 1000:.0f} ms, max "
              f"{times['max'] * 1000:.0f} ms")
    print(f"goal conditions at the start equal to the file's expected values: {summary['goal_conditions_match_expected']} of "
          f"{summary['goal_conditions_checked']}")
    for failure in summary["failures"]:
        print(f"failure: {failure}")


def run_episode(args: argparse.Namespace) -> int:
    from danli_plan.episode_mode import mode_of
    from danli_plan.teach.real_episode import save_episode, teach_episode

    domain = load_domain("teach")
    mode = mode_of(args.mode)
    failures = 0
    records = []
    for path in args.instances:
        try:
            episode = teach_episode(path, domain, mode)
        except DanliError as error:
            print(f"danli: error: {error}", file=sys.stderr)
            failures += 1
            continue
        target = save_episode(episode, args.out)
        summary = episode.built.summary.to_dict()
        records.append({"source": str(path), "episode": str(target), "summary": summary})
        if not args.json:
            _print_scene(path, target, summary)
    if args.json:
        print_json(records)
    return 2 if failures else 0


def _print_scene(path: Path, target: Path, summary: dict[str, Any]) -> None:
    parents = ", ".join(f"{k} {v}" for k, v in summary["parents"].items())
    positions = ", ".join(f"{k} {v}" for k, v in summary["positions"].items())
    init, expected = summary["init_goal_conditions"], summary["expected_init_goal_conditions"]
    shown = f" (the file expects {expected[1]} of {expected[0]})" if expected[0] is not None else ""
    print(f"{path} -> {target}: {summary['objects']} objects; positions: {positions}; parents: {parents}; "
          f"agent: {summary['agent']}; goal conditions at the start {init[1]} of {init[0]}{shown}")
    for warning in summary["warnings"]:
        print(f"  warning: {warning}")


def run_export(args: argparse.Namespace) -> int:
    from danli_plan.teach.export import export_episodes
    written = export_episodes(args.episodes, args.out, load_domain("teach"))
    for source, target in written:
        print(f"{source} -> {target}")
    return 0
