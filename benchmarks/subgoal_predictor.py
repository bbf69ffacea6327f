"""The learned subgoal predictor: training time, CPU inference time and accuracy, for the full model and the
paper's ablations (no action history, actions as symbols, no completed subgoals first).

Generates training and held-out episodes with the episode generator (held-out ones from another seed and the
unseen split), trains the chosen configuration for each variant on --threads CPU threads, and scores the held-out
episodes the way DANLI did (future subgoals aligned by position). `--real DIR` also scores EDH-layout files
with `danli_subgoals` (real TEACh instances annotated by the TEACh importer). Targets: training of the small
configuration at most 10 minutes, inference at most 50 ms per instance, accuracies above DANLI's 81.1 / 65.6 /
76.4 (patient / predicate / destination).
Run: python benchmarks/subgoal_predictor.py [--train 1000] [--test 200] [--variants full,no-history,...]
     [--config small] [--steps N] [--work DIR] [--real DIR] (a rerun with the same --work reuses episodes and models).
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
from pathlib import Path

import torch

from danli_plan.sim.episode_generation import generate_episodes
from learned.config import PRESETS
from learned.evaluation import SubgoalScores, score
from learned.examples import episode_files, gold_subgoals, read_instance
from learned.model_folder import CONFIG, ModelOptions
from learned.predictor import LearnedSubgoalPredictor, load_predictor
from learned.training import TrainRequest, train_subgoal_model

VARIANTS = {
    "full": ModelOptions(),
    "no-history": ModelOptions(history=False),
    "symbolic-actions": ModelOptions(symbolic_actions=True),
    "future-only": ModelOptions(future_only=True),
}
DANLI = {"patient": 81.1, "predicate": 65.6, "destination": 76.4}
DANLI_NO_HISTORY = {"patient": 71.4, "predicate": 60.1, "destination": 69.5}
LATENCY_SAMPLES = 50


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--train", type=int, default=1000, help="generated training episodes")
    parser.add_argument("--test", type=int, default=200, help="generated held-out episodes (another seed, unseen split)")
    parser.add_argument("--variants", default=",".join(VARIANTS), help=f"comma-separated, of {', '.join(VARIANTS)}")
    parser.add_argument("--config", default="small", choices=sorted(PRESETS))
    parser.add_argument("--steps", type=int, help="training steps (default: the config's)")
    parser.add_argument("--work", type=Path, default=Path("benchmark-subgoals"), help="episodes and models go here")
    parser.add_argument("--real", type=Path, help="EDH-layout files (TEACh instances; annotated from state_changes when "
                                                  "they have no danli_subgoals)")
    parser.add_argument("--threads", type=int, default=2, help="torch CPU threads (default 2)")
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    train_dir, test_dir = args.work / "episodes-train", args.work / "episodes-test"
    made = generate_episodes(train_dir, args.train, seed=0, split="seen")
    generate_episodes(test_dir, args.test, seed=1, split="unseen")
    print(f"episodes: {len(episode_files([train_dir]))} training (seed 0, seen), {args.test} held out (seed 1, unseen); "
          f"generation {made.seconds:.0f} s this run")
    rows = []
    for name in args.variants.split(","):
        folder = args.work / f"model-{args.config}-{name}"
        if not (folder / CONFIG).is_file():
            train_subgoal_model(TrainRequest((train_dir,), folder, PRESETS[args.config], args.steps, VARIANTS[name],
                                             threads=args.threads))
        predictor = load_predictor(folder)
        seconds = predictor.loaded.training.seconds
        generated, batched_ms = evaluate(predictor, test_dir)
        latency = single_latency_ms(predictor, test_dir)
        real = evaluate(predictor, args.real)[0] if args.real else None
        rows.append((name, predictor.loaded.training.step, seconds, latency, batched_ms, generated, real))
    print(f"\nconfiguration {args.config}, {args.threads} CPU thread(s); accuracy of the future subgoals by position (DANLI: "
          f"{DANLI['patient']} / {DANLI['predicate']} / {DANLI['destination']}, without history "
          f"{DANLI_NO_HISTORY['patient']} / {DANLI_NO_HISTORY['predicate']} / {DANLI_NO_HISTORY['destination']})")
    print(f"{'variant':<17} {'steps':>5} {'train':>7} {'ms/inst':>7} {'batched':>7} | {'patient':>7} {'pred':>6} "
          f"{'dest':>6} {'exact':>6} {'compl':>6} | real: {'patient':>7} {'pred':>6} {'dest':>6} {'exact':>6}")
    for name, steps, seconds, latency, batched, generated, real in rows:
        real_text = (f"{100 * real.patient:>7.1f} {100 * real.predicate:>6.1f} {100 * real.destination:>6.1f} "
                     f"{100 * real.exact_future:>6.1f}") if real else "not run (no --real)"
        print(f"{name:<17} {steps:>5} {seconds / 60:>5.1f} m {latency:>7.1f} {batched:>7.1f} | {100 * generated.patient:>7.1f} "
              f"{100 * generated.predicate:>6.1f} {100 * generated.destination:>6.1f} {100 * generated.exact_future:>6.1f} "
              f"{100 * generated.exact_completed:>6.1f} |       {real_text}")
    print(json.dumps({name: {"steps": steps, "train_s": round(seconds, 1), "ms_per_instance": round(latency, 1),
                             "batched_ms_per_instance": round(batched, 1), "generated": generated.to_dict(),
                             "real": real.to_dict() if real else None}
                      for name, steps, seconds, latency, batched, generated, real in rows}))


def evaluate(predictor: LearnedSubgoalPredictor, folder: Path) -> tuple[SubgoalScores, float]:
    """Scores on every episode under `folder`, and the batched prediction time per instance (ms)."""
    files = episode_files([folder])
    instances = [read_instance(p) for p in files]
    loaded = predictor.loaded
    gold = [gold_subgoals(i, loaded.domain, loaded.vocabulary, str(p)) for p, i in zip(files, instances, strict=False)]
    start = time.perf_counter()
    predicted = predictor.predict_many(instances)
    ms = 1000 * (time.perf_counter() - start) / max(1, len(files))
    return score(gold, [(p.completed, p.future) for p in predicted]), ms


def single_latency_ms(predictor: LearnedSubgoalPredictor, folder: Path) -> float:
    """Median time of `predict` on one instance at a time (text making included), as an agent calls it."""
    instances = [read_instance(p) for p in episode_files([folder])[:LATENCY_SAMPLES]]
    times = []
    for instance in instances:
        start = time.perf_counter()
        predictor.predict(instance)
        times.append(1000 * (time.perf_counter() - start))
    return statistics.median(times)


if __name__ == "__main__":
    main()
