"""The agent on real TEACh instances: each EDH file's scene in the built-in simulator, then the agent's
TEACh metrics with oracle, rule and (with --model) learned subgoals, in EDH and TfD mode.

    python benchmarks/teach_real.py ../shared/data/teach_edh [--model models/subgoals] [--out runs/teach_real] [--workers 1]

First one row per instance: objects, where positions came from, parents given / inferred / failing to place,
how the agent's start was found, and the goal conditions at the start against the file's. Then, per folder
of instances (train, valid_seen, ...), one row per subgoal source and mode. These are figures of our
simulator with its default object boxes and inferred parents, not of AI2-THOR: they are not comparable
with published TEACh results. Records go to --out (one JSONL per folder, source and mode) and resume.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from cli.exits import run_reporting
from danli_plan.agent.evaluation import AgentSettings, evaluate, find_episodes
from danli_plan.agent.report import summarize
from danli_plan.domain import load_domain
from danli_plan.episode_mode import Mode
from danli_plan.errors import DanliError
from danli_plan.teach.real_episode import teach_episode

INFERRED = ("footprint", "surface", "container")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("folder", type=Path, help="a folder of EDH files, or of folders of them (train/, valid_seen/)")
    parser.add_argument("--model", type=Path, help="a trained subgoal predictor's folder: adds the learned rows")
    parser.add_argument("--modes", default="edh,tfd", help="modes to run, comma-separated (default edh,tfd)")
    parser.add_argument("--out", type=Path, default=Path("runs/teach_real"), help="folder for the records (default runs/teach_real)")
    parser.add_argument("--workers", type=int, default=1, help="episodes run at once (default 1)")
    args = parser.parse_args(argv)
    groups = sorted(p for p in args.folder.iterdir() if p.is_dir() and any(p.glob("*.json"))) or [args.folder]
    modes = [Mode(m) for m in args.modes.split(",")]
    scene_table(groups)
    sources = ["oracle", "rules"] + (["learned"] if args.model else [])
    print()
    print("| instances | subgoals | mode | N | SR | GC | PLW-SR | PLW-GC | failures |")
    print("|---|---|---|---|---|---|---|---|---|")
    for group in groups:
        paths, bad = find_episodes([group])
        for mode in modes:
            for source in sources:
                settings = AgentSettings(subgoals=source, model=str(args.model) if source == "learned" else None, mode=mode.value)
                out = args.out / f"{group.name}.{source}.{mode.value}.jsonl"
                summary = summarize(evaluate(paths, settings, out, args.workers, progress=False))
                m = summary["overall"]
                failures = ", ".join(f"{k} {v}" for k, v in summary["failures"].items() if v) or "-"
                print(f"| {group.name} | {source} | {mode.value.upper()} | {m['episodes']} | {m['SR']:.1f} | {m['GC']:.1f} "
                      f"| {m['PLW-SR']:.1f} | {m['PLW-GC']:.1f} | {failures} |")
                sys.stdout.flush()
        for line in bad:
            print(f"skipped: {line}")
    return 0


def scene_table(groups: list[Path]) -> None:
    """One row per instance: what the scene builder was given and what it inferred."""
    domain = load_domain("teach")
    print("| instance | objects | positions from ids / records | parents given / history / part / inferred / floor / unplaced "
          "| agent | goal conditions at the start (ours / file) |")
    print("|---|---|---|---|---|---|")
    totals: dict[str, int] = {}
    matches = checked = 0
    for group in groups:
        for path in sorted(group.glob("*.json")):
            try:
                summary = teach_episode(path, domain, Mode.EDH).built.summary.to_dict()
            except DanliError as error:
                print(f"| {path.name} | could not build: {error} | | | | |")
                continue
            row = _counts(summary)
            for key, value in row.items():
                totals[key] = totals.get(key, 0) + value
            init, expected = summary["init_goal_conditions"], summary["expected_init_goal_conditions"]
            checked += expected[0] is not None
            matches += bool(summary["matches_expected"])
            print(f"| {group.name}/{path.name.removesuffix('.json')} | {summary['objects']} | {row['ids']} / {row['records']} "
                  f"| {row['given']} / {row['history']} / {row['part']} / {row['inferred']} / {row['floor']} / {row['none']} "
                  f"| {summary['agent']} | {init[1]}/{init[0]} vs {expected[1]}/{expected[0]} |")
    print(f"all: {totals.get('objects', 0)} objects; parents given {totals.get('given', 0)}, from the history {totals.get('history', 0)}, "
          f"from the objectId {totals.get('part', 0)}, inferred {totals.get('inferred', 0)}, on the floor {totals.get('floor', 0)}, "
          f"fitting nothing {totals.get('none', 0)}; goal conditions at the start equal to the file's: {matches} of {checked}")


def _counts(summary: dict[str, Any]) -> dict[str, int]:
    parents, positions = summary["parents"], summary["positions"]
    return {"objects": summary["objects"], "ids": positions.get("object id", 0),
            "records": positions.get("record", 0) + positions.get("position", 0),
            "given": parents.get("given", 0), "history": parents.get("history", 0), "part": parents.get("part", 0),
            "inferred": sum(parents.get(k, 0) for k in INFERRED), "floor": parents.get("floor", 0), "none": parents.get("none", 0)}


if __name__ == "__main__":
    sys.exit(run_reporting(main, "teach_real.py"))
