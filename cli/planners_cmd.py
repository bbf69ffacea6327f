"""`danli planners`: the planners danli knows, whether each is installed, and what it supports."""

from __future__ import annotations

import argparse
from typing import Any

from cli.output import print_json
from danli_plan.planners import planner_infos


def register(commands: Any) -> None:
    parser = commands.add_parser(
        "planners", help="list the planners, whether each is installed, and the PDDL features it supports",
        description="List every planner danli can run by name: the Fast Downward configurations, the "
                    "unified-planning engines, and planners registered under the entry-point group `danli.planners`. "
                    "Features are those the engine declares to unified-planning; danli compiles away what an engine "
                    "lacks (quantifiers, conditional effects, ...) where it can.")
    parser.add_argument("--json", action="store_true", help="print as JSON")
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from danli_plan.planners.up_bridge import engine_features

    rows: list[dict[str, Any]] = []
    for info in planner_infos().values():
        problem = info.import_error()
        installed = problem is None
        features = sorted(engine_features(info.engine)) if installed and info.engine else []
        rows.append({"name": info.name, "installed": installed, "problem": problem, "package": info.package,
                     "description": info.description, "features": features})
    if args.json:
        print_json(rows)
        return 0
    for row in rows:
        state = "installed" if row["installed"] else f"{row['problem']} (pip install {row['package']})"
        print(f"{row['name']:<22} {state}")
        print(f"{'':<22} {row['description']}")
        if row["features"]:
            print(f"{'':<22} features: {', '.join(f.lower() for f in row['features'])}")
    return 0
