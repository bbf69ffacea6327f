"""Cross-validated figures of the subgoal predictor on the real TEACh train instances (k folds).

For each fold, a model is fine-tuned from --base on the generated data (--data, --segments) and the real
instances of the other folds up-sampled (--real-times), then the held-out fold is scored; the predictions of
every fold are pooled into one figure per source (all the real instances, each scored by a model that never
saw it). Sources: the fine-tuned model alone (`model`), the rules' runs followed by its plan's missing steps
(`combined`, next-steps-combined with the fine-tuned model as the second plan), its plan cut into runs
(`learned-plan`), and, the same on every fold since they train nothing, `next-steps` and `combined-base`
(next-steps-combined with --base). With --real-times 0 one model (no real instance) serves every fold.
Models and the figures go under --work; a rerun resumes an interrupted training and reuses finished ones.
Run: python benchmarks/subgoal_cv.py --real teach_edh/train --base MODEL --data EPISODES [--segments DIR...]
     [--folds 3] [--real-times 10] [--steps 300] [--lr 5e-4] [--generated DIR] [--work DIR] [--threads 1]
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import torch

from cli.exits import run_reporting
from danli_plan.agent.next_steps import NextStepReader
from danli_plan.domain import load_domain
from danli_plan.files import atomic_write
from danli_plan.subgoal_source import SubgoalPredictor
from learned.cross_validation import Fold, copy_files, folds
from learned.evaluation import Pair, predicted_pairs, score, without_incidental
from learned.examples import Horizon, episode_files, gold_subgoals, read_instance
from learned.model_folder import CONFIG, ModelOptions, load_folder
from learned.predictor import LearnedSubgoalPredictor, load_predictor
from learned.training import TrainRequest, train_subgoal_model
from learned.vocabulary import SubgoalVocabulary


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--real", type=Path, required=True, help="the real instances to cross-validate (TEACh's train split)")
    parser.add_argument("--base", type=Path, required=True, help="the trained model to fine-tune (and the whole-task model)")
    parser.add_argument("--data", type=Path, nargs="+", required=True, help="generated episode folders to train on")
    parser.add_argument("--segments", type=Path, nargs="+", default=[],
                        help="folders of EDH segments cut from generated episodes, trained on once each")
    parser.add_argument("--folds", type=int, default=3)
    parser.add_argument("--real-times", type=int, default=10, help="up-sampling of the real training instances (0: none)")
    parser.add_argument("--steps", type=int, default=300, help="fine-tuning steps per fold")
    parser.add_argument("--lr", type=float, default=5e-4, help="peak learning rate of the fine-tuning")
    parser.add_argument("--generated", type=Path, help="generated held-out episodes: the first fold's model scored on them")
    parser.add_argument("--work", type=Path, default=Path("benchmark-subgoal-cv"))
    parser.add_argument("--threads", type=int, default=1)
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    files = episode_files([args.real])
    split = folds(files, args.folds)
    base = load_predictor(args.base)
    pooled: dict[str, list[tuple[Path, Pair]]] = {}
    for fold in split:
        model = load_predictor(_train(fold, args))
        held = [read_instance(f) for f in fold.held]
        for name, source in _sources(model, base).items():
            pooled.setdefault(name, []).extend(zip(fold.held, predicted_pairs(source, held, Horizon.SEGMENT), strict=True))
        print(f"fold {fold.index}: {len(fold.train)} trained on, held out {', '.join(f.name[:8] for f in fold.held)}", flush=True)
    rows = {name: _scores(pairs) for name, pairs in pooled.items()}
    if args.generated:
        first = load_predictor(_model_dir(split[0], args))
        rows["model (fold 0) on generated held-out"] = {"all": _generated(first, args.generated)}
    report = {"folds": args.folds, "real_times": args.real_times, "steps": args.steps, "lr": args.lr,
              "base": str(args.base), "data": [str(d) for d in args.data], "segments": [str(s) for s in args.segments],
              "fine_tune_seconds": [round(load_folder(_model_dir(f, args)).training.seconds, 1) for f in split],
              "rows": rows}
    atomic_write(args.work / "cv.json", json.dumps(report, indent=1) + "\n")
    for name, row in rows.items():
        cells = " | ".join(f"{k}: {_triple(v)}" for k, v in row.items())
        print(f"{name:<40} {cells}")


def _model_dir(fold: Fold, args: argparse.Namespace) -> Path:
    return args.work / ("model" if args.real_times == 0 else f"fold-{fold.index}")


def _train(fold: Fold, args: argparse.Namespace) -> Path:
    """The fold's fine-tuned model, trained unless a finished one is there (an unfinished one is resumed)."""
    out = _model_dir(fold, args)
    if (out / CONFIG).is_file() and load_folder(out).training.step >= args.steps:
        return out
    upsample = [(folder, 1) for folder in args.segments]
    if args.real_times:
        upsample.append((copy_files(fold.train, args.work / f"fold-{fold.index}-real"), args.real_times))
    train_subgoal_model(TrainRequest(tuple(args.data), out, load_folder(args.base).config, args.steps,
                                     ModelOptions(horizon_words=True), held_out_percent=0, threads=args.threads,
                                     upsample=tuple(upsample), init_from=args.base, learning_rate=args.lr,
                                     resume=(out / CONFIG).is_file()))
    return out


def _sources(model: LearnedSubgoalPredictor, base: LearnedSubgoalPredictor) -> dict[str, SubgoalPredictor]:
    return {"model": model,
            "combined": NextStepReader(whole_task=base, second_plan=model),
            "learned-plan": NextStepReader(plan_source=model, whole_task=base),
            "next-steps": NextStepReader(whole_task=base),
            "combined-base": NextStepReader(whole_task=base, second_plan=base)}


def _scores(pairs: Sequence[tuple[Path, Pair]]) -> dict[str, Any]:
    """Pooled scores of the held-out predictions against the annotation, with and without the incidental subgoals."""
    domain = load_domain("teach")
    vocabulary = SubgoalVocabulary.of(domain)
    instances = [read_instance(f) for f, _ in pairs]
    gold = [gold_subgoals(i, domain, vocabulary, str(f)) for (f, _), i in zip(pairs, instances, strict=True)]
    predicted = [p for _, p in pairs]
    return {"all": score(gold, predicted).to_dict(),
            "without_incidental": score(without_incidental(gold, instances, domain),
                                        without_incidental(predicted, instances, domain)).to_dict()}


def _generated(model: LearnedSubgoalPredictor, folder: Path) -> dict[str, Any]:
    domain = load_domain("teach")
    vocabulary = SubgoalVocabulary.of(domain)
    files = episode_files([folder])
    instances = [read_instance(f) for f in files]
    gold = [gold_subgoals(i, domain, vocabulary, str(f)) for f, i in zip(files, instances, strict=True)]
    return score(gold, predicted_pairs(model, instances, Horizon.TASK)).to_dict()


def _triple(scores: Mapping[str, Any]) -> str:
    return f"{100 * scores['patient']:5.1f} {100 * scores['predicate']:5.1f} {100 * scores['destination']:5.1f}"


if __name__ == "__main__":
    sys.exit(run_reporting(main, "subgoal_cv.py"))
