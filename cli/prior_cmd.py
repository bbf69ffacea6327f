"""`danli prior fit|show`: learn where each object class usually is from training episodes, and print it."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from cli.output import print_json

EPILOG = """examples:
  danli sim generate --n 300 --seed 1 --split seen --out train-episodes/
  danli prior fit train-episodes/ --out my-prior.json
  danli prior show my-prior.json --class Knife
  danli eval episodes/ --location-prior my-prior.json     # or --location-prior none: the ablation"""


def register(commands: Any) -> None:
    parser = commands.add_parser("prior", help="the search's learned prior of where each object class is",
                                 description="Fit or show P(receptacle class | object class), counted on training episodes' start "
                                             "states; the agent's search opens containers in the order of this chance per action.",
                                 epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    actions = parser.add_subparsers(dest="action", metavar="ACTION", required=True)
    fit = actions.add_parser("fit", help="count where each pickupable class sits in the start states of training episodes",
                             description="Count, in the start state of every episode, the receptacle class of each pickupable "
                                         "instance, and write the prior file (smoothed over the receptacles the ontology allows). "
                                         "Use training episodes (--split seen), never the evaluation set.")
    fit.add_argument("episodes", nargs="+", type=Path, help="folders of episode files (*.json) or episode files")
    fit.add_argument("--out", type=Path, required=True, metavar="FILE.json", help="the prior file to write")
    fit.add_argument("--domain", default="teach", help="domain name or folder (default teach)")
    fit.add_argument("--no-progress", action="store_true", help="no progress bar")
    fit.add_argument("--json", action="store_true", help="print the prior as JSON")
    fit.set_defaults(run=run_fit)
    show = actions.add_parser("show", help="print a prior: per object class, the chance of each receptacle class",
                              description="Print a prior file's distributions (default: the domain's location_prior.json).")
    show.add_argument("prior", nargs="?", type=Path, help="a prior file (default: the domain's)")
    show.add_argument("--domain", default="teach", help="domain name or folder (default teach)")
    show.add_argument("--class", dest="classes", action="append", metavar="CLASS", help="only these object classes (repeatable)")
    show.add_argument("--json", action="store_true", help="print the prior as JSON")
    show.set_defaults(run=run_show)


def run_fit(args: argparse.Namespace) -> int:
    from danli_plan.agent.location_prior import fit_prior_from_episodes, save_prior
    from danli_plan.domain import load_domain

    prior = fit_prior_from_episodes(args.episodes, load_domain(args.domain).ontology, progress=not args.no_progress)
    save_prior(prior, args.out)
    if args.json:
        print_json(prior.to_dict())
        return 0
    print(f"prior of {len(prior.counts)} object classes from {prior.trained_on}; written to {args.out}")
    return 0


def run_show(args: argparse.Namespace) -> int:
    from danli_plan.agent.location_prior import default_prior_path, load_prior
    from danli_plan.domain import load_domain

    prior = load_prior(args.prior or default_prior_path(load_domain(args.domain).folder))
    if args.json:
        print_json(prior.to_dict())
        return 0
    print(f"trained on {prior.trained_on} (smoothing {prior.smoothing:g})")
    for cls in args.classes or sorted(prior.counts):
        distribution = sorted(prior.distribution([cls]).items(), key=lambda item: -item[1])
        print(f"  {cls}: " + (", ".join(f"{place} {p:.2f}" for place, p in distribution) or "(unknown class)"))
    return 0
