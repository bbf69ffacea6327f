"""How often drivers pick things up on the way: incidental pick-ups counted by rule in EDH instances or danli
episodes (histories and futures together), to compare the generator's `--incidental P` with real TEACh.

A pick-up followed by a placement is incidental when the object is a slicing tool put down without cutting,
an object the commander never names (`learned.evaluation.incidental`), or a named object put on a free
surface and picked up again later. Usage: `python benchmarks/incidental_rate.py DIR [DIR ...]`.
"""

from __future__ import annotations

import argparse
import json
import re
from collections import Counter
from pathlib import Path

from danli_plan.domain import DomainSpec, load_domain
from danli_plan.subgoal import Subgoal
from learned.evaluation import incidental

KINDS = ("tool set down unused", "never named", "set down on the way")


def _class(oid: str | None) -> str:
    """The class of a TEACh objectId (`Mug|+01.0|...`) or a danli instance id (`Mug_0`)."""
    return re.split(r"[|_]", oid or "")[0]


def count(path: Path, domain: DomainSpec) -> tuple[int, Counter[str], Counter[str]]:
    """Pick-ups, incidental pick-ups by kind and runs (consecutive pick-ups of one kind) by kind, in one file."""
    data = json.loads(path.read_text())
    said = " ".join(u for s, u in data["dialog_history"] if s == "Commander").lower()
    acts = [(a["action_name"], _class(a["oid"])) for part in ("driver_action_history", "driver_actions_future")
            for a in data[part] if a["action_name"] in ("Pickup", "Place", "Slice")]
    tools = set(domain.predicates["isSliced"].tools)
    kinds: Counter[str] = Counter()
    runs: Counter[str] = Counter()
    pickups, previous = 0, None
    for n, (name, cls) in enumerate(acts):
        if name != "Pickup":
            continue
        pickups += 1
        then = next((k for k in range(n + 1, len(acts)) if acts[k][0] in ("Place", "Pickup")), None)
        kind = None
        if then is not None and acts[then][0] == "Place":
            destination = acts[then][1]
            if cls in tools:
                kind = None if any(a[0] == "Slice" for a in acts[n:then]) else KINDS[0]
            elif incidental(Subgoal(cls, "parentReceptacles", destination), said, domain):
                kind = KINDS[1]
            elif destination in domain.free_surfaces and ("Pickup", cls) in acts[then + 1:]:
                kind = KINDS[2]
        if kind is not None:
            kinds[kind] += 1
            runs[kind] += kind != previous
        previous = kind
    return pickups, kinds, runs


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folders", type=Path, nargs="+", metavar="DIR", help="folders of EDH instances or episodes")
    args = parser.parse_args()
    domain = load_domain("teach")
    for folder in args.folders:
        files = sorted(folder.glob("*.json"))
        pickups, instances, kinds, runs = 0, 0, Counter[str](), Counter[str]()
        for path in files:
            p, k, r = count(path, domain)
            pickups, instances = pickups + p, instances + bool(k)
            kinds.update(k)
            runs.update(r)
        total = sum(kinds.values())
        print(f"{folder}: {len(files)} files, {pickups} pick-ups, {total} incidental ({100 * total / max(pickups, 1):.1f} %), "
              f"in {instances} files")
        for kind in KINDS:
            print(f"  {kind}: {kinds[kind]} pick-ups in {runs[kind]} runs")


if __name__ == "__main__":
    main()
