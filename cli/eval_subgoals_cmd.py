"""`danli eval-subgoals`: score a trained subgoal model on episodes with gold subgoals."""

from __future__ import annotations

import argparse
import time
from pathlib import Path
from typing import Any

from cli.output import print_json
from learned import require_learned_extra


def register(commands: Any) -> None:
    parser = commands.add_parser(
        "eval-subgoals", help="score a trained subgoal model: patient, predicate, destination accuracy, exact match",
        description="Predict the subgoals of every episode under DIR (EDH layout with danli_subgoals) and score the "
                    "future subgoals as DANLI did: aligned by position (position i of the gold sequence against "
                    "position i of the prediction; a missing prediction is wrong), patient, predicate and "
                    "destination separately, plus exact match of the whole future and completed sequences. The "
                    "model's ablation flags (no history, symbolic actions, future only) are those it was trained with.")
    parser.add_argument("data", type=Path, nargs="+", metavar="DIR", help="episode folders or files")
    parser.add_argument("--model", type=Path, required=True, metavar="MODEL_DIR", help="a trained model folder")
    parser.add_argument("--threads", type=int, default=2, help="CPU threads for torch (default 2)")
    parser.add_argument("--horizon", choices=("task", "segment"),
                        help="predict to the end of the task, or the next steps up to the driver's next turn (TEACh EDH); "
                             "default: each instance's own (danli episodes: task, TEACh instances: segment)")
    parser.add_argument("--json", action="store_true", help="print as JSON")
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    require_learned_extra("danli eval-subgoals")
    import torch

    from learned.evaluation import score
    from learned.examples import Horizon, episode_files, gold_subgoals, read_instance
    from learned.predictor import load_predictor

    torch.set_num_threads(args.threads)
    predictor = load_predictor(args.model)
    loaded = predictor.loaded
    files = episode_files(args.data)
    instances = [read_instance(path) for path in files]
    gold = [gold_subgoals(i, loaded.domain, loaded.vocabulary, str(p)) for p, i in zip(files, instances, strict=False)]
    start = time.perf_counter()
    predicted = predictor.predict_many(instances, [str(p) for p in files],
                                       horizon=Horizon(args.horizon) if args.horizon else None)
    seconds = time.perf_counter() - start
    scores = score(gold, [(p.completed, p.future) for p in predicted])
    options = vars(loaded.options)
    if args.json:
        print_json({"model": str(args.model), "options": options, "scores": scores.to_dict(),
                    "ms_per_instance": round(1000 * seconds / max(1, len(files)), 2)})
        return 0
    flags = ", ".join(k for k, v in {"no history": not loaded.options.history, "symbolic actions": loaded.options.symbolic_actions,
                                     "future only": loaded.options.future_only}.items() if v) or "full model"
    print(f"{args.model} ({flags}): {scores.line()}")
    print(f"{1000 * seconds / max(1, len(files)):.1f} ms per instance")
    return 0
