"""Steps per second of the built-in simulator, on one core: without frames (the fast path: visibility and
the rules only) and with depth + segmentation frames (150x150 by default).

The agent takes a seeded mix of actions on generated kitchens: navigation mostly, and one step in five an
interaction by instance id on a visible instance (most of which fail for a reason, as a learning agent's
do). Both configurations replay the same action sequence in the same run. Targets: 5,000 steps/s without
frames, 300 with 150x150 frames.

Usage: python benchmarks/sim_speed.py [--steps 20000] [--frame-steps 3000] [--size 150] [--seeds 3]
"""

from __future__ import annotations

import os

for _variable in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_variable, "1")  # one core, as the target says

import argparse
import random
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

from cli.exits import run_reporting
from danli_plan.environment import INTERACTION_ACTIONS, NAVIGATION_ACTIONS, Action
from danli_plan.sim import Simulator, generate_scene


def run(sim: Simulator, steps: int, seed: int) -> tuple[float, int]:
    """CPU seconds of this process for `steps` steps of the seeded action mix (the machine may be shared,
    so CPU time is what one core spends), and how many failed."""
    rng = random.Random(seed)
    observation = sim.reset()
    start = time.process_time()
    for _ in range(steps):
        if observation.visible and rng.random() < 0.2:
            action = Action(rng.choice(INTERACTION_ACTIONS), instance=rng.choice(observation.visible).id)
        else:
            action = Action(rng.choice(NAVIGATION_ACTIONS))
        observation = sim.step(action).observation
    return time.process_time() - start, sim.failed_actions


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--steps", type=int, default=20000, help="steps without frames, per scene")
    parser.add_argument("--frame-steps", type=int, default=3000, help="steps with frames, per scene")
    parser.add_argument("--size", type=int, default=150, help="frame height and width in pixels")
    parser.add_argument("--seeds", type=int, default=3, help="generated kitchens to run on (seeds 0..n-1)")
    args = parser.parse_args()
    totals = {"none": [0.0, 0], "frames": [0.0, 0]}
    for seed in range(args.seeds):
        scene = generate_scene(seed)
        for key, size, steps in (("none", None, args.steps), ("frames", (args.size, args.size), args.frame_steps)):
            seconds, failed = run(Simulator(scene, frame_size=size), steps, seed)
            totals[key][0] += seconds
            totals[key][1] += steps
            label = "no frames" if size is None else f"{args.size}x{args.size} frames"
            print(f"{scene.name} ({len(scene.world.instances)} instances), {label}: {steps / seconds:8.0f} steps/s "
                  f"({failed} of {steps} actions failed)")
    none, frames = (totals[k][1] / totals[k][0] for k in ("none", "frames"))
    print(f"overall (per CPU second of one core): {none:.0f} steps/s without frames (target 5000), "
          f"{frames:.0f} steps/s with {args.size}x{args.size} depth + segmentation (target 300)")


if __name__ == "__main__":
    sys.exit(run_reporting(main, "sim_speed.py"))
