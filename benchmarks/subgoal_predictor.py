"""The learned subgoal predictor: training time, CPU inference time and accuracy of each lever, on generated
held-out episodes and on real TEACh instances (train and valid_seen scored apart).

Generates training and held-out episodes with the episode generator (held-out ones from another seed and the
unseen split), cuts EDH-style segments from the training episodes (`learned.segments`), trains each variant
on --threads CPU threads and scores it the way DANLI did (future subgoals aligned by position): generated
held-out episodes to the end of the task, real instances to the driver's next turn, with and without the
incidental subgoals (learned.evaluation.incidental). `--real DIR` is a folder with TEACh's `train/` (which the
variants marked +real train on, up-sampled) and `valid_seen/` (never trained on). Targets: default training
at most 15 minutes, inference at most 50 ms per instance, generated held-out at least 80 / 80 / 80, real above
DANLI's 81.1 / 65.6 / 76.4 (patient / predicate / destination).
Held-out segments are cut from the held-out episodes too (a generated check of the next-step horizon).
`--sources rules,next-steps,next-steps+learned-plan,next-steps+learned-tail` adds rows that need no training (docs/subgoal-predictor.md).
Run: python benchmarks/subgoal_predictor.py [--train 700] [--test 150] [--variants scratch,pretrained+real+segments]
     [--sources next-steps] [--steps N] [--work DIR] [--real DIR] (a rerun with the same --work reuses episodes,
     segments and models).
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import torch

from cli.exits import run_reporting
from danli_plan.agent.dialog_rules import DialogRules
from danli_plan.agent.next_steps import NextStepReader
from danli_plan.domain import load_domain
from danli_plan.sim.episode_generation import generate_episodes
from danli_plan.subgoal_source import SubgoalPredictor
from learned.config import PRESETS
from learned.evaluation import Pair, predicted_pairs, score, without_incidental
from learned.examples import Horizon, episode_files, gold_subgoals, read_instance
from learned.model_folder import CONFIG, ModelOptions
from learned.predictor import LearnedSubgoalPredictor, load_predictor
from learned.segments import write_segments
from learned.training import TrainRequest, train_subgoal_model
from learned.vocabulary import SubgoalVocabulary


@dataclass(frozen=True)
class Variant:
    config: str
    options: ModelOptions
    real: bool = False
    segments: bool = False


WORDS = ModelOptions(horizon_words=True)
VARIANTS = {
    "scratch": Variant("small", ModelOptions()),
    "scratch+real": Variant("small", WORDS, real=True),
    "scratch+real+segments": Variant("small", WORDS, real=True, segments=True),
    "pretrained": Variant("pretrained", ModelOptions()),
    "pretrained+real": Variant("pretrained", WORDS, real=True),
    "pretrained+segments": Variant("pretrained", WORDS, segments=True),
    "pretrained+real+segments": Variant("pretrained", WORDS, real=True, segments=True),
    "pretrained+real+segments+dialog-first": Variant("pretrained", ModelOptions(horizon_words=True, dialog_first=True),
                                                     real=True, segments=True),
    "scratch+no-history": Variant("small", ModelOptions(history=False)),
    "scratch+symbolic-actions": Variant("small", ModelOptions(symbolic_actions=True)),
    "scratch+future-only": Variant("small", ModelOptions(future_only=True)),
}
DANLI = {"patient": 81.1, "predicate": 65.6, "destination": 76.4}
LATENCY_SAMPLES = 50


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--train", type=int, default=700, help="generated training episodes")
    parser.add_argument("--test", type=int, default=150, help="generated held-out episodes (another seed, unseen split)")
    parser.add_argument("--variants", default="scratch,pretrained+real+segments", help=f"comma-separated, of {', '.join(VARIANTS)}")
    parser.add_argument("--steps", type=int, help="training steps (default: each config's)")
    parser.add_argument("--segments", type=int, default=2, help="EDH segments cut from each training episode (default 2)")
    parser.add_argument("--real-times", type=int, default=10, help="up-sampling of the real train instances (default 10)")
    parser.add_argument("--work", type=Path, default=Path("benchmark-subgoals"), help="episodes and models go here")
    parser.add_argument("--real", type=Path, help="TEACh EDH folder with train/ and valid_seen/ (annotated from state_changes)")
    parser.add_argument("--threads", type=int, default=2, help="torch CPU threads (default 2)")
    parser.add_argument("--sources", default="", help=f"comma-separated subgoal sources scored without training, of "
                        f"{', '.join(SOURCE_ROWS)}; those with a learned part use the first variant's model")
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    train_dir, test_dir, segment_dir = args.work / "episodes-train", args.work / "episodes-test", args.work / "segments-train"
    made = generate_episodes(train_dir, args.train, seed=0, split="seen")
    generate_episodes(test_dir, args.test, seed=1, split="unseen")
    segments = write_segments([train_dir], segment_dir, load_domain("teach"), args.segments) if args.segments else 0
    test_segments = args.work / "segments-test"
    write_segments([test_dir], test_segments, load_domain("teach"), 2)
    print(f"episodes: {len(episode_files([train_dir]))} training (seed 0, seen), {args.test} held out (seed 1, unseen); "
          f"generation {made.seconds:.0f} s this run; {len(episode_files([segment_dir])) if segment_dir.is_dir() else 0} "
          f"EDH segments ({segments} new), "
          f"{len(episode_files([test_segments]))} held-out segments (of the held-out episodes)")
    rows: dict[str, dict[str, Any]] = {}
    models: list[LearnedSubgoalPredictor] = []
    for name in [v for v in args.variants.split(",") if v]:
        variant = VARIANTS[name]
        folder = args.work / f"model-{name}"
        if not (folder / CONFIG).is_file():
            upsample = [(segment_dir, 1)] if variant.segments else []
            if variant.real:
                if args.real is None:
                    raise SystemExit(f"variant {name} trains on real instances: give --real DIR")
                upsample.append((args.real / "train", args.real_times))
            train_subgoal_model(TrainRequest((train_dir,), folder, PRESETS[variant.config], args.steps, variant.options,
                                             threads=args.threads, upsample=tuple(upsample)))
        predictor = load_predictor(folder)
        models.append(predictor)
        rows[name] = {"steps": predictor.loaded.training.step, "train_s": round(predictor.loaded.training.seconds, 1),
                      **scores(predictor, test_dir, test_segments, args.real)}
    for name in [s for s in args.sources.split(",") if s]:
        rows[name] = {"steps": 0, "train_s": 0.0, **scores(SOURCE_ROWS[name](models[0] if models else None), test_dir,
                                                           test_segments, args.real)}
    print_table(rows)
    print(json.dumps(rows))


Row = Callable[[LearnedSubgoalPredictor | None], SubgoalPredictor]


def _with_model(name: str, make: Callable[[LearnedSubgoalPredictor], SubgoalPredictor]) -> Row:
    """A row that needs the first variant's model."""
    def row(model: LearnedSubgoalPredictor | None) -> SubgoalPredictor:
        if model is None:
            raise SystemExit(f"source {name} needs a trained variant: give --variants")
        return make(model)
    return row


SOURCE_ROWS: dict[str, Row] = {
    "rules": lambda model: DialogRules(),
    "next-steps": lambda model: NextStepReader(whole_task=model),
    "next-steps+learned-plan": _with_model("next-steps+learned-plan", lambda m: NextStepReader(plan_source=m, whole_task=m)),
    "next-steps+learned-tail": _with_model("next-steps+learned-tail", lambda m: NextStepReader(whole_task=m, second_plan=m)),
}
"""Rows without training: the rules, and the next steps from the rules' plan (whole-task episodes from the
first variant's model when there is one), from the model's own plan, or from the rules' plan followed by the
model's steps that it lacks (the `next-steps-combined` source)."""


def scores(source: SubgoalPredictor, test_dir: Path, test_segments: Path, real: Path | None) -> dict[str, Any]:
    """A row's figures: latency, generated held-out episodes (to the end of the task) and segments (to the next
    turn), real train and valid_seen with and without the incidental subgoals."""
    row: dict[str, Any] = {"ms_per_instance": round(single_latency_ms(source, test_dir), 1),
                           "generated": evaluate(source, test_dir, Horizon.TASK),
                           "generated_segments": evaluate(source, test_segments, Horizon.SEGMENT)}
    for split in ("train", "valid_seen") if real else ():
        assert real is not None
        row[f"real_{split}"] = evaluate(source, real / split, Horizon.SEGMENT)
        row[f"real_{split}_without_incidental"] = evaluate(source, real / split, Horizon.SEGMENT, incidental=False)
    return row


def evaluate(source: SubgoalPredictor, folder: Path, horizon: Horizon, incidental: bool = True) -> dict[str, Any]:
    """Scores on every episode under `folder` (with or without the incidental subgoals, gold and predicted)."""
    files = episode_files([folder])
    instances = [read_instance(p) for p in files]
    domain = load_domain("teach")
    vocabulary = SubgoalVocabulary.of(domain)
    gold: list[Pair] = [gold_subgoals(i, domain, vocabulary, str(p)) for p, i in zip(files, instances, strict=True)]
    predicted = predicted_pairs(source, instances, horizon)
    if not incidental:
        gold, predicted = without_incidental(gold, instances, domain), without_incidental(predicted, instances, domain)
    return score(gold, predicted).to_dict()


def single_latency_ms(predictor: SubgoalPredictor, folder: Path) -> float:
    """Median time of `predict` on one instance at a time (text making included), as an agent calls it."""
    instances = [read_instance(p) for p in episode_files([folder])[:LATENCY_SAMPLES]]
    times = []
    for instance in instances:
        start = time.perf_counter()
        predictor.predict(instance)
        times.append(1000 * (time.perf_counter() - start))
    return statistics.median(times)


def _triple(scores: Mapping[str, Any]) -> str:
    return f"{100 * scores['patient']:5.1f} {100 * scores['predicate']:5.1f} {100 * scores['destination']:5.1f}"


def print_table(rows: Mapping[str, Mapping[str, Any]]) -> None:
    print(f"\naccuracy of the future subgoals by position, patient / predicate / destination (DANLI on TEACh: "
          f"{DANLI['patient']} / {DANLI['predicate']} / {DANLI['destination']})")
    print(f"{'variant':<40} {'steps':>5} {'train':>7} {'ms':>6} | {'generated':<17} | {'gen. segments':<17} | "
          f"{'real train':<17} | {'real valid_seen':<17} | {'valid_seen w/o incidental':<17}")
    for name, row in rows.items():
        real = [row.get(k) for k in ("real_train", "real_valid_seen", "real_valid_seen_without_incidental")]
        cells = " | ".join(_triple(r) if r else f"{'-':<17}" for r in real)
        print(f"{name:<40} {row['steps']:>5} {row['train_s'] / 60:>5.1f} m {row['ms_per_instance']:>6.1f} | "
              f"{_triple(row['generated'])} | {_triple(row['generated_segments'])} | {cells}")


if __name__ == "__main__":
    sys.exit(run_reporting(main, "subgoal_predictor.py"))
