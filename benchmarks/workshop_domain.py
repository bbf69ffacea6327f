"""Planning time on the workshop domain (domains/workshop): the subgoals its tests plan, on its three example
worlds. Target (formerly asserted in tests/test_workshop_domain.py): planning under 2 s for each.

Run: python benchmarks/workshop_domain.py [--repeat 3]
"""

from __future__ import annotations

import argparse
import statistics
import sys
from pathlib import Path

from cli.exits import run_reporting
from danli_plan.domain import load_domain
from danli_plan.planning import plan_subgoals
from danli_plan.subgoal import parse_subgoal
from danli_plan.world_io import load_world

DOMAIN = Path(__file__).resolve().parent.parent / "domains" / "workshop"
GOALS = {
    "bench.json": ["Frame isAssembled", "Phone isCharged", "Kit parentReceptacles Workbench", "Phone isStored", "Enclosure isAssembled"],
    "workshop.json": ["Frame isAssembled", "Chassis isAssembled", "Laptop isCharged, Phone isCharged", "Hammer_2 isPutAway",
                      "Kit parentReceptacles Workbench", "ReadyDrone isPickedUp"],
    "unseen_patient.json": ["Drone isCharged", "Phone isCharged", "Laptop isPickedUp", "Drone isAssembled"],
}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3, help="runs per subgoal (default 3); the median is shown")
    args = parser.parse_args()
    domain = load_domain(DOMAIN)
    print(f"{'world':<20} {'subgoals':<36} {'plan median':>12} {'max':>9} {'compile':>9} {'status':>8}")
    for name, goals in GOALS.items():
        world = load_world(DOMAIN / "examples" / name, domain.ontology)
        for text in goals:
            subgoals = [s for part in text.split(", ") for s in parse_subgoal(part)]
            results = [plan_subgoals(domain, world, subgoals)[0] for _ in range(args.repeat)]
            plan_s = [r.plan_s for r in results]
            print(f"{name:<20} {text:<36} {statistics.median(plan_s) * 1000:>10.0f}ms {max(plan_s) * 1000:>7.0f}ms "
                  f"{statistics.median(r.compile_s for r in results) * 1000:>7.0f}ms {results[-1].status:>8}")


if __name__ == "__main__":
    sys.exit(run_reporting(main, "workshop_domain.py"))
