"""`danli planners`: the planners danli knows, whether each is installed, and what it supports."""

from __future__ import annotations

import argparse
from typing import Any

from cli.output import print_json
from danli_plan.planners import planner_infos
from danli_plan.planners.features import Feature
from danli_plan.planners.registry import PlannerInfo


def register(commands: Any) -> None:
    parser = commands.add_parser(
        "planners", help="list the planners, whether each is installed, and the PDDL features it supports",
        description="List every planner danli can run by name: the Fast Downward configurations, the "
                    "unified-planning engines, and planners registered under the entry-point group `danli.planners`. "
                    "`declares` is what the planner says it reads (Planner.supported_features(), from the features the "
                    "engine declares to unified-planning, which --json lists too); `route` is how a problem reaches it: "
                    "danli's grounding, with what the planner lacks (conditional effects, negative conditions, a "
                    "disjunctive goal, costs) compiled away by danli, or the lifted problem.")
    parser.add_argument("--json", action="store_true", help="print as JSON")
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    rows = [planner_row(info) for info in planner_infos().values()]
    if args.json:
        print_json(rows)
        return 0
    for row in rows:
        state = "installed" if row["installed"] else f"{row['problem']} (pip install {row['package']})"
        print(f"{row['name']:<22} {state}")
        print(f"{'':<22} {row['description']}")
        if row["declares"] is not None:
            print(f"{'':<22} declares: {', '.join(row['declares']) or 'nothing danli knows'}")
        if row["route"]:
            print(f"{'':<22} route: {row['route']}")
    return 0


def planner_row(info: PlannerInfo) -> dict[str, Any]:
    """One planner: installed or why not, its declared features, its route, and its engine's own features."""
    from danli_plan.planners.features import features_of, route_of
    from danli_plan.planners.up_bridge import engine_features

    problem = info.import_error()
    row: dict[str, Any] = {"name": info.name, "installed": problem is None, "problem": problem, "package": info.package,
                           "description": info.description, "declares": None, "route": None, "features": []}
    if problem is None:
        planner = info.factory()
        declared = features_of(planner)
        route = route_of(planner)
        row.update(declares=None if declared is None else [f.value for f in Feature if f in declared],
                   route=route.describe() if route else None,
                   features=sorted(engine_features(info.engine)) if info.engine else [])
    return row
