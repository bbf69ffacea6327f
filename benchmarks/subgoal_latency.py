"""Per-instance time of each subgoal source, for code trees side by side (main's against a branch's).

Each source of each tree runs in a process of its own (`PYTHONPATH` = the tree), which loads the source, warms it
on two instances and times `predict` on every instance one at a time, as an agent calls it (loading and imports
not counted). Rounds alternate the order of the trees, so that a load that changes while it runs weighs on both;
the median of the rounds is printed with its ratio to the first tree, and whether every tree predicted the
same (a SHA-256 of all the predictions). Target: at most 50 ms per instance for next-steps-combined.
Run: python benchmarks/subgoal_latency.py DIR... --model MODEL_DIR [--trees /work/main,.]
     [--sources rules,next-steps,learned,next-steps-combined] [--rounds 3] [--limit N] [--threads 1]
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

from cli.exits import run_reporting

SOURCES = "rules,next-steps,learned,next-steps-combined"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("data", type=Path, nargs="+", metavar="DIR", help="episode folders or files (EDH layout)")
    parser.add_argument("--model", type=Path, help="the model folder of the sources with a learned part")
    parser.add_argument("--trees", default=".", help="comma-separated code trees to compare (the first is the base)")
    parser.add_argument("--sources", default=SOURCES, help=f"comma-separated subgoal sources (default {SOURCES})")
    parser.add_argument("--rounds", type=int, default=3, help="runs of every source and tree (default 3)")
    parser.add_argument("--limit", type=int, default=0, help="time the first N instances only (default all)")
    parser.add_argument("--threads", type=int, default=1, help="torch CPU threads (default 1)")
    parser.add_argument("--child", metavar="SOURCE", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        print(json.dumps(_time_source(args.child, args.data, args.model, args.limit, args.threads)))
        return
    trees = [Path(t).resolve() for t in args.trees.split(",") if t]
    sources = [s for s in args.sources.split(",") if s]
    runs: dict[tuple[str, Path], list[dict[str, Any]]] = {}
    for round_ in range(args.rounds):
        for tree in trees if round_ % 2 == 0 else trees[::-1]:
            for source in sources:
                runs.setdefault((source, tree), []).append(_run_child(tree, source, args))
    print(f"ms per instance, median of {args.rounds} rounds (mean over the instances in each), load "
          f"{os.getloadavg()[0]:.1f} at the end")
    print(f"{'source':<22} " + " ".join(f"{str(t)[-28:]:>30}" for t in trees) + "   same predictions")
    for source in sources:
        medians = [statistics.median(r["ms"] for r in runs[source, t]) for t in trees]
        digests = {r["digest"] for t in trees for r in runs[source, t]}
        cells = [f"{m:>10.1f} ({m / medians[0]:4.2f}x)" for m in medians]
        print(f"{source:<22} " + " ".join(f"{c:>30}" for c in cells) + f"   {'yes' if len(digests) == 1 else 'NO'}"
              f" ({runs[source, trees[0]][0]['instances']} instances)")


def _run_child(tree: Path, source: str, args: argparse.Namespace) -> dict[str, Any]:
    command = [sys.executable, __file__, *map(str, args.data), "--child", source, "--limit", str(args.limit),
               "--threads", str(args.threads), *(["--model", str(args.model)] if args.model else [])]
    done = subprocess.run(command, env={**os.environ, "PYTHONPATH": str(tree)}, capture_output=True, text=True, check=False)
    if done.returncode != 0:
        raise SystemExit(f"{tree}: source {source} failed: {done.stderr.strip().splitlines()[-1:]}")
    result: dict[str, Any] = json.loads(done.stdout.strip().splitlines()[-1])
    return result


def _time_source(name: str, data: list[Path], model: Path | None, limit: int, threads: int) -> dict[str, Any]:
    """In the tree's own process: the mean and median ms of `predict` per instance, and a digest of the predictions."""
    import torch

    from danli_plan.agent.subgoals import make_subgoal_source
    from learned.examples import episode_files, read_instance

    torch.set_num_threads(threads)
    source = make_subgoal_source(name, model)
    instances = [read_instance(p) for p in episode_files(data)]
    instances = instances[:limit] if limit else instances
    for instance in instances[:2]:
        source.predict(instance)
    times, predictions = [], []
    for instance in instances:
        start = time.perf_counter()
        prediction = source.predict(instance)
        times.append(1000 * (time.perf_counter() - start))
        predictions.append([[[s.patient, s.predicate, s.destination] for s in part]
                            for part in (prediction.completed, prediction.future)])
    digest = hashlib.sha256(json.dumps(predictions).encode()).hexdigest()
    return {"ms": sum(times) / len(times), "median_ms": statistics.median(times), "instances": len(instances), "digest": digest}


if __name__ == "__main__":
    sys.exit(run_reporting(main, "subgoal_latency.py"))
