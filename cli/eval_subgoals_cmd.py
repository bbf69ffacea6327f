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
    parser.add_argument("--model", type=Path, metavar="MODEL_DIR",
                        help="a trained model folder (needed by --source learned; next-steps predicts whole-task episodes with it)")
    parser.add_argument("--source", default="learned", metavar="NAME",
                        help="the subgoal source to score: learned (default), rules, next-steps (the run up to the "
                             "driver's next turn, from the rules' plan less what the history did; "
                             "whole-task episodes from the --model), next-steps-learned (the same from the --model's plan), "
                             "next-steps-combined (the rules' plan followed by the --model's next steps and whole-task steps that it lacks), "
                             "or package.module:Class")
    parser.add_argument("--threads", type=int, default=2, help="CPU threads for torch (default 2)")
    parser.add_argument("--horizon", choices=("task", "segment"),
                        help="predict to the end of the task, or the next steps up to the driver's next turn (TEACh EDH); "
                             "default: each instance's own (danli episodes: task, TEACh instances: segment)")
    parser.add_argument("--json", action="store_true", help="print as JSON")
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    require_learned_extra("danli eval-subgoals")
    import torch

    from danli_plan.agent.subgoals import make_subgoal_source
    from danli_plan.domain import load_domain
    from danli_plan.errors import SubgoalModelError
    from learned.evaluation import score, without_incidental
    from learned.examples import Horizon, episode_files, gold_subgoals, read_instance
    from learned.predictor import LearnedSubgoalPredictor, load_predictor
    from learned.vocabulary import SubgoalVocabulary

    torch.set_num_threads(args.threads)
    if args.source == "learned" and args.model is None:
        raise SubgoalModelError("--model: --source learned needs a trained model folder (MODEL_DIR); "
                                "or score another source: --source rules|next-steps")
    source = load_predictor(args.model) if args.source == "learned" else make_subgoal_source(args.source, args.model)
    domain = source.loaded.domain if isinstance(source, LearnedSubgoalPredictor) else load_domain("teach")
    files = episode_files(args.data)
    instances = [read_instance(path) for path in files]
    def predict_all(chosen: list[dict[str, Any]], paths: list[Path]) -> list[Any]:
        """The source's predictions for the instances (their files name them in the model's errors); called once
        untimed on the first instance first, so that the time per instance leaves out torch's and the model's start."""
        if isinstance(source, LearnedSubgoalPredictor):
            return source.predict_many(chosen, [str(p) for p in paths], horizon=Horizon(args.horizon) if args.horizon else None)
        return [source.predict({**i, "danli_horizon": args.horizon} if args.horizon else i) for i in chosen]

    gold = [gold_subgoals(i, domain, SubgoalVocabulary.of(domain), str(p)) for p, i in zip(files, instances, strict=False)]
    predict_all(instances[:1], files[:1])
    start = time.perf_counter()
    predicted = predict_all(instances, files)
    seconds = time.perf_counter() - start
    pairs = [(p.completed, p.future) for p in predicted]
    scores = score(gold, pairs)
    said = score(without_incidental(gold, instances, domain), without_incidental(pairs, instances, domain))
    name = str(args.model) if args.source == "learned" else args.source + (f" ({args.model})" if args.model else "")
    ms = 1000 * seconds / max(1, len(files))
    if args.json:
        flags_json = vars(source.loaded.options) if isinstance(source, LearnedSubgoalPredictor) else {}
        print_json({"model": str(args.model) if args.model else None, "source": args.source, "options": flags_json,
                    "scores": scores.to_dict(), "without_incidental": said.to_dict(), "ms_per_instance": round(ms, 2)})
        return 0
    if isinstance(source, LearnedSubgoalPredictor):
        options = source.loaded.options
        flags = ", ".join(k for k, v in {"no history": not options.history, "symbolic actions": options.symbolic_actions,
                                         "future only": options.future_only}.items() if v) or "full model"
        name += f" ({flags})"
    print(f"{name}: {scores.line()}")
    print(f"without incidental subgoals: {said.line()}")
    print(f"{ms:.1f} ms per instance")
    return 0
