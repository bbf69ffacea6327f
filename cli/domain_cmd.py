"""`danli domain check | new | show`: author and inspect domains."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from cli.output import print_json
from danli_plan.domain import find_domain
from danli_plan.domain_check import check_domain
from danli_plan.domain_show import describe_domain, render_domain
from danli_plan.errors import PDDLError
from danli_plan.files import read_text
from danli_plan.pddl.parser import parse_domain
from danli_plan.scaffold import new_domain


def register(commands: Any) -> None:
    parser = commands.add_parser("domain", help="check, scaffold or show a domain (domain.pddl, ontology.json, planning.json)",
                                 description="Author domains: `check` finds what is wrong before planning, `new` scaffolds a "
                                             "folder that plans at once, `show` prints the types, predicates and actions.")
    sub = parser.add_subparsers(dest="domain_command", metavar="ACTION", required=True)
    check = sub.add_parser("check", help="check a domain folder or a bare domain.pddl (exit 0 clean, 1 warnings, 2 errors)",
                           description="Parse with danli's parser, unified-planning's reader and Fast Downward's translator "
                                       "(file:line:col for syntax errors, undeclared names, type cycles, types with several "
                                       "parents and the rewrite), report predicates no action uses, ontology states the "
                                       "domain lacks, errors in planning.json, actions that can never apply from the example "
                                       "world states (relaxed reachability), and which installed planners support the "
                                       "domain's features. Exit status 0 clean, 1 warnings, 2 errors.")
    check.add_argument("path", type=Path, help="a domain folder, or a domain.pddl file")
    check.add_argument("--examples", type=Path, nargs="+", metavar="WORLD", help="world states for the reachability check (default: "
                                                                                 "PATH/examples/*.json)")
    check.add_argument("--no-planners", action="store_true", help="skip the planner support table (it imports unified-planning)")
    check.add_argument("--json", action="store_true", help="print the findings as JSON")
    check.set_defaults(run=run_check)
    new = sub.add_parser("new", help="scaffold a domain folder that `danli plan` works on at once",
                         description="Write NAME/ with a small commented domain.pddl, ontology.json, planning.json, README.md, "
                                     "an example world state and a test that plans it.")
    new.add_argument("name", help="the domain's name (lowercase, e.g. workshop)")
    new.add_argument("--dir", type=Path, default=Path("."), help="where to create the folder (default: here)")
    new.set_defaults(run=run_new)
    show = sub.add_parser("show", help="print the type tree, predicates and actions with their costs and effects",
                          description="Describe a domain: a folder, a built-in domain's name, or a domain.pddl file.")
    show.add_argument("domain", help="a domain folder, a built-in name (teach) or a domain.pddl file")
    show.add_argument("--json", action="store_true", help="print as JSON")
    show.set_defaults(run=run_show)


def run_check(args: argparse.Namespace) -> int:
    report = check_domain(args.path, args.examples, planners=not args.no_planners)
    if args.json:
        print_json({"path": str(args.path), "exit_status": report.exit_status,
                    "findings": [{"level": f.level, "message": f.message} for f in report.findings], "planners": report.planners})
        return report.exit_status
    for finding in report.findings:
        print(f"{finding.level}: {finding.message}")
    if report.planners:
        print("planners:")
        for name, support in report.planners.items():
            print(f"  {name:<26} {support}")
    counts = {level: sum(f.level == level for f in report.findings) for level in ("error", "warning")}
    print(f"{args.path}: {counts['error']} error(s), {counts['warning']} warning(s)")
    return report.exit_status


def run_new(args: argparse.Namespace) -> int:
    folder = new_domain(args.name, args.dir)
    print(f"created {folder}/ (domain.pddl, ontology.json, planning.json, README.md, examples/example.json, tests/)")
    print(f"next: danli plan {folder / 'examples' / 'example.json'} --goal \"Book parentReceptacles Shelf\" --explain")
    return 0


def run_show(args: argparse.Namespace) -> int:
    path = Path(args.domain)
    pddl_path = path if path.suffix == ".pddl" else find_domain(args.domain) / "domain.pddl"
    text = read_text(pddl_path, PDDLError, "PDDL domain")
    description = describe_domain(parse_domain(text, str(pddl_path)))
    if args.json:
        print_json(description)
    else:
        print(render_domain(description))
    return 0
