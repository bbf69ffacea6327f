"""Entry point of `danli`: subcommands, and the rule that bad input is one line on stderr, exit 2."""

from __future__ import annotations

import argparse
import logging
import sys
from collections.abc import Sequence

from cli import (
    compare_cmd,
    demo_cmd,
    domain_cmd,
    eval_cmd,
    eval_subgoals_cmd,
    plan_cmd,
    planners_cmd,
    predict_subgoals_cmd,
    prior_cmd,
    recovery_cmd,
    run_cmd,
    segments_cmd,
    sim_cmd,
    teach_cmd,
    train_cmd,
    validate_cmd,
)
from cli.exits import run_reporting

DESCRIPTION = """danli: a deliberative instruction-following toolkit. It keeps a symbolic world model (an
object-instance table), compiles subgoals such as `Mug isFilledWithCoffee` into PDDL problems (with dummy
objects for what is not seen yet and relevance pruning), and plans them with a real planner."""


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="danli", description=DESCRIPTION)
    parser.add_argument("-v", "--verbose", action="store_true", help="log what the library does (to stderr)")
    commands = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for module in (demo_cmd, plan_cmd, validate_cmd, planners_cmd, compare_cmd, domain_cmd, sim_cmd, run_cmd, eval_cmd,
                   recovery_cmd, prior_cmd, teach_cmd, train_cmd, segments_cmd, predict_subgoals_cmd, eval_subgoals_cmd):
        module.register(commands)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO if args.verbose else logging.WARNING, format="%(name)s: %(message)s")
    return run_reporting(lambda: args.run(args))


if __name__ == "__main__":
    sys.exit(main())
