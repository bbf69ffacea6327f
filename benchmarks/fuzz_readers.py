"""Fuzz every reader of the toolkit: N mutants of a valid file per reader (PDDL domain and problem, world state,
episode, EDH instance), each read as the command reads it; prints how many were accepted, how many were a
DanliError, and how many raised anything else (the target is 0), with the first few of those.

    python benchmarks/fuzz_readers.py --n 10000 --seed 0
"""

from __future__ import annotations

import argparse
import random
import sys
import tempfile
import time
import traceback
from collections import Counter
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from cli.exits import run_reporting
from danli_plan.errors import DanliError
from danli_plan.sim.episode_generation import generate_episodes
from tests.helpers.fuzzing import Reader, readers


def fuzz(reader: Reader, n: int, rng: random.Random, folder: Path) -> tuple[Counter[str], list[str]]:
    counts: Counter[str] = Counter()
    crashes: list[str] = []
    path = folder / f"mutant-{reader.name}"
    for _ in range(n):
        path.write_bytes(reader.mutant(rng))
        try:
            reader.read(path)
            counts["accepted"] += 1
        except DanliError:
            counts["DanliError"] += 1
        except Exception as error:  # noqa: BLE001 - what the benchmark counts
            counts["other"] += 1
            if len(crashes) < 5:
                crashes.append(f"{type(error).__name__}: {str(error)[:100]} at {traceback.extract_tb(error.__traceback__)[-1].name}")
    return counts, crashes


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=10_000, help="mutants per reader")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    rng = random.Random(args.seed)
    total_other = 0
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        generate_episodes(folder / "episodes", 1, seed=3, split="unseen", families=("Coffee",), progress=False)
        episode = next((folder / "episodes").glob("*.json"))
        print(f"{'reader':14} {'inputs':>7} {'accepted':>9} {'DanliError':>11} {'other':>6} {'time_s':>7}")
        for reader in readers(episode):
            start = time.perf_counter()
            counts, crashes = fuzz(reader, args.n, rng, folder)
            total_other += counts["other"]
            print(f"{reader.name:14} {args.n:>7} {counts['accepted']:>9} {counts['DanliError']:>11} {counts['other']:>6} "
                  f"{time.perf_counter() - start:>7.1f}")
            for crash in crashes:
                print(f"    {crash}")
    print(f"non-DanliError exceptions: {total_other} (target 0)")
    return 0


if __name__ == "__main__":
    sys.exit(run_reporting(main, "fuzz_readers.py"))
