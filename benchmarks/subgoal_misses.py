"""The next-steps sources on EDH-style segments: their scores and the kinds of their first-position patient misses.

For each folder (generated interleaved segments, `danli edh-segments --interleaved`, or TEACh's train split), the
`next-steps` source and, with --model, `next-steps-combined` are scored as `danli eval-subgoals` scores them (with
and without the incidental subgoals), and every segment whose first predicted patient is not the first gold one
is put in one kind: nothing predicted; a knife taken or put down on either side; an incidental gold subgoal
(learned.evaluation.incidental); a group predicted where gold has a member; a dish taken out first (a receptacle
put on a counter that the prediction then fills); a boiling or watering run; something held at the end; other.
Round 8 of docs/subgoal-predictor.md is this benchmark's error analysis. Never run it on valid_seen.
Run: python benchmarks/subgoal_misses.py FOLDER... [--model DIR] [--show KIND] [--json]
"""

from __future__ import annotations

import argparse
import json
import sys
from collections import Counter
from collections.abc import Sequence
from enum import Enum
from pathlib import Path
from typing import Any

from cli.exits import run_reporting
from danli_plan.agent.next_steps import NextStepReader
from danli_plan.domain import DomainSpec, load_domain
from danli_plan.subgoal import Subgoal
from danli_plan.subgoal_source import SubgoalPredictor
from learned.evaluation import commander_text, incidental, predicted_pairs, score, without_incidental
from learned.examples import Horizon, episode_files, gold_subgoals, read_instance
from learned.vocabulary import SubgoalVocabulary


class Miss(Enum):
    EMPTY = "nothing predicted"
    KNIFE = "a knife taken or put down"
    INCIDENTAL = "an incidental gold subgoal first"
    GROUP = "a group where gold has a member"
    DISH_OUT = "a dish taken out first"
    BOIL_WATER = "a boiling or watering run"
    HELD = "gold ends holding it"
    OTHER = "other"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folders", type=Path, nargs="+", help="EDH-style instance folders (never valid_seen)")
    parser.add_argument("--model", type=Path, help="the learned model of next-steps-combined (left out without it)")
    parser.add_argument("--show", default="", help="print the segments of this kind (a Miss name, or 'all')")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    domain = load_domain("teach")
    sources: dict[str, SubgoalPredictor] = {"next-steps": NextStepReader(domain=domain)}
    if args.model:
        from learned.predictor import load_predictor
        sources["next-steps-combined"] = NextStepReader(domain=domain, second_plan=load_predictor(args.model))
    report = {str(folder): {name: _folder(folder, source, domain, args.show) for name, source in sources.items()}
              for folder in args.folders}
    if args.json:
        print(json.dumps(report, indent=1))
        return
    for folder, rows in report.items():
        for name, row in rows.items():
            print(f"{folder} {name}: {row['line']}\n  without incidental: {row['without_incidental']}\n"
                  f"  first patient right {row['first_right']} of {row['segments']}; misses: "
                  + ", ".join(f"{kind} {count}" for kind, count in row["misses"].items()))


def _folder(folder: Path, source: SubgoalPredictor, domain: DomainSpec, show: str) -> dict[str, Any]:
    vocabulary = SubgoalVocabulary.of(domain)
    files = episode_files([folder])
    instances = [read_instance(f) for f in files]
    gold = [gold_subgoals(i, domain, vocabulary, str(f)) for f, i in zip(files, instances, strict=True)]
    predicted = predicted_pairs(source, instances, Horizon.SEGMENT)
    kinds: Counter[Miss] = Counter()
    right = segments = 0
    for path, instance, (_, todo), (_, future) in zip(files, instances, gold, predicted, strict=True):
        if not todo:
            continue
        segments += 1
        kind = miss_kind(todo, future, commander_text(instance), domain)
        if kind is None:
            right += 1
            continue
        kinds[kind] += 1
        if show in ("all", kind.name):
            print(f"{path.name} [{kind.value}]\n  gold {[str(s) for s in todo]}\n  pred {[str(s) for s in future[:len(todo) + 1]]}")
    return {"line": score(gold, predicted).line(), "segments": segments, "first_right": right,
            "without_incidental": score(without_incidental(gold, instances, domain),
                                        without_incidental(predicted, instances, domain)).line(),
            "misses": {kind.name: count for kind, count in kinds.most_common()}}


def miss_kind(gold: Sequence[Subgoal], predicted: Sequence[Subgoal], commander: str, domain: DomainSpec) -> Miss | None:
    """The kind of a first-position patient miss (None when the first patient is right)."""
    ontology = domain.ontology
    wanted, got = gold[0], predicted[0] if predicted else None
    if got is not None and got.patient == wanted.patient:
        return None
    knives = set(domain.predicates["isSliced"].tools)
    if got is None:
        return Miss.EMPTY
    if wanted.patient in knives or got.patient in knives:
        return Miss.KNIFE
    if incidental(wanted, commander, domain):
        return Miss.INCIDENTAL
    if got.patient in ontology.semantic_classes and wanted.patient in ontology.members(got.patient):
        return Miss.GROUP
    if _dish_taken_out(got, predicted, domain):
        return Miss.DISH_OUT
    if {got.predicate, wanted.predicate} & {"simbotIsBoiled"} or "HousePlant" in (got.patient, wanted.patient) \
            or any(s.predicate == "simbotIsBoiled" for s in gold):
        return Miss.BOIL_WATER
    return Miss.HELD if wanted.predicate == "isPickedUp" else Miss.OTHER


def _dish_taken_out(got: Subgoal, predicted: Sequence[Subgoal], domain: DomainSpec) -> bool:
    ontology = domain.ontology
    return (got.predicate == "parentReceptacles" and got.destination in domain.free_surfaces and ontology.has_class(got.patient)
            and ontology.affords(got.patient, "receptacle") and any(s.destination == got.patient for s in predicted))


if __name__ == "__main__":
    sys.exit(run_reporting(main, "subgoal_misses.py"))
