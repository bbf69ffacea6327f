"""Thread CPU per grounded frame of the built-in simulator's frame work: the render, the visible-instance
finding (sights), the built-in detector and its depth noise, each without what it calls of the others.

Runs `evaluate_episode` in this process on the first N episodes of a folder (after one warm-up episode),
with the grounded perception and Fast Downward first (planning kept out of the figures), and times the four
functions with `time.thread_time`, so other processes on a shared machine count little. For an A/B against
another checkout, run a copy of this file from outside both with PYTHONPATH set to each in turn.

Usage: python benchmarks/sim_frame_cost.py EPISODES_DIR [N=50] [--detector-noise default]
"""

from __future__ import annotations

import argparse
import collections
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parents[1]
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

from cli.exits import run_reporting
from danli_plan.agent.evaluation import AgentSettings, evaluate_episode
from danli_plan.sim import detector, rendered_observation, simulator

PARTS = ("render", "sights", "detect", "depth")


class Clock:
    """Exclusive thread CPU per timed function: a timed call's time less that of the timed calls inside it."""

    def __init__(self) -> None:
        self.spent: dict[str, float] = collections.defaultdict(float)
        self.calls: dict[str, int] = collections.defaultdict(int)
        self._inner: list[float] = []

    def wrap(self, owner: Any, name: str, label: str, when: Callable[..., bool] | None = None) -> None:
        """Time `owner.name` under `label` (only the calls for which `when(*args)` holds, if given)."""
        function = getattr(owner, name)

        def timed(*args: Any, **kwargs: Any) -> Any:
            if when is not None and not when(*args):
                return function(*args, **kwargs)
            self._inner.append(0.0)
            start = time.thread_time()
            try:
                return function(*args, **kwargs)
            finally:
                spent = time.thread_time() - start
                inner = self._inner.pop()
                self.spent[label] += spent - inner
                self.calls[label] += 1
                if self._inner:
                    self._inner[-1] += spent

        setattr(owner, name, timed)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("episodes", type=Path, help="a folder of generated episodes (unseen_*.json)")
    parser.add_argument("n", type=int, nargs="?", default=50, help="how many of them (the first n)")
    parser.add_argument("--detector-noise", default="default")
    args = parser.parse_args()
    clock = Clock()
    clock.wrap(rendered_observation.RenderedObservation, "_render", "render", when=lambda o: o._frames is not None)
    clock.wrap(simulator.Simulator, "_sights", "sights")
    clock.wrap(detector.SimDetector, "detect", "detect")
    clock.wrap(detector.SimDetector, "depth", "depth")
    settings = AgentSettings(perception="grounded", planner="fast-downward-first", detector_noise=args.detector_noise)
    paths = sorted(args.episodes.glob("unseen_*.json"))[:args.n]
    evaluate_episode(str(paths[0]), settings)
    clock.spent.clear()
    clock.calls.clear()
    steps = 0
    cpu = 0.0
    for path in paths:
        record = evaluate_episode(str(path), settings)
        steps += record["agent_length"]
        cpu += record["cpu_s"]
    frames = max(clock.calls["detect"], 1)
    print(f"{len(paths)} episodes, {steps} steps, {frames} grounded frames, records' cpu_s {cpu:.2f}")
    for part in PARTS:
        print(f"  {part:7s} {1000 * clock.spent[part] / frames:6.3f} ms per grounded frame ({clock.calls[part]} calls)")
    print(f"  {'total':7s} {1000 * sum(clock.spent[p] for p in PARTS) / frames:6.3f} ms per grounded frame")


if __name__ == "__main__":
    sys.exit(run_reporting(main, "sim_frame_cost.py"))
