"""`danli predict-subgoals`: the completed and future subgoals a trained model reads in an EDH instance."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from cli.output import print_json
from learned import require_learned_extra


def register(commands: Any) -> None:
    parser = commands.add_parser(
        "predict-subgoals", help="predict an EDH instance's completed and future subgoals with a trained model",
        description="Read the dialog and the driver's action history of EDH-layout instances and print the "
                    "subgoals a model trained by `danli train subgoals` predicts: those the history completed, "
                    "then those still to do. Loading is offline (safetensors and JSON).")
    parser.add_argument("instances", type=Path, nargs="+", metavar="EDH.json", help="instance files")
    parser.add_argument("--model", type=Path, required=True, metavar="MODEL_DIR", help="a trained model folder")
    parser.add_argument("--text", action="store_true", help="also print the text the model reads")
    parser.add_argument("--horizon", choices=("task", "segment"),
                        help="predict to the end of the task, or the next steps up to the driver's next turn (TEACh EDH); "
                             "default: each instance's own (danli episodes: task, TEACh instances: segment)")
    parser.add_argument("--json", action="store_true", help="print as JSON")
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    require_learned_extra("danli predict-subgoals")
    import torch

    from learned.examples import Horizon, read_instance
    from learned.predictor import load_predictor

    torch.set_num_threads(2)
    predictor = load_predictor(args.model)
    instances = [read_instance(path) for path in args.instances]
    predictions = predictor.predict_many(instances, [str(p) for p in args.instances],
                                         horizon=Horizon(args.horizon) if args.horizon else None)
    rows = [{"instance": str(path), "completed": [str(s) for s in p.completed], "future": [str(s) for s in p.future],
             **({"text": predictor.text(i, str(path), Horizon(args.horizon) if args.horizon else None)} if args.text else {})}
            for path, i, p in zip(args.instances, instances, predictions, strict=False)]
    if args.json:
        print_json(rows if len(rows) > 1 else rows[0])
        return 0
    for row in rows:
        print(f"{row['instance']}:")
        if args.text:
            print(f"  text: {row['text']}")
        print(f"  completed: {', '.join(row['completed']) or '(none)'}")
        print(f"  future: {', '.join(row['future']) or '(none)'}")
    return 0
