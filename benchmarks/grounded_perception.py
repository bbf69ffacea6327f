"""Perception from frames against oracle perception, side by side in one run (issue #13's targets).

On N generated unseen episodes with oracle subgoals: the agent with oracle perception, then with grounded
perception (grounding/) and the built-in detector at its default noise (default keyframes, then every frame
grounded), without noise, and with DANLI-like noise. For each: SR, GC, the share of the oracle's SR, the
grounding's own figures (instance precision and recall at 0.5 m, identity switches per episode, relation and
state accuracy, CPU ms per frame at the evaluation's frame size), the throughput (episodes per second of wall time,
and the oracle's over it; every configuration is run untimed on two episodes first, so that no row pays the
imports and the workers' start), and the CPU time (the sum of the records' `cpu_s`: each episode's worker and its
planners', so any --workers counts it all), per agent step, and the oracle's over it: the throughput per core, which
moves less than wall time on a shared machine. With --rounds R every configuration runs R times, in turn, and the
table gives the medians (the load drifts between rows; the same records' CPU moved by a quarter between runs here):
of each figure, and of each round's ratio to the oracle of the same round (the side-by-side figure; a ratio of two
medians could pair rounds run under different loads), followed by each round's ratios; then the failure reasons. Then the grounding's CPU time per
150x150 frame, on one core, over look-arounds in seeded kitchens with the default and the DANLI-like noise.
Run: python benchmarks/grounded_perception.py [--episodes DIR] [--n 200] [--workers 1] [--rounds 1] [--out DIR]
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from dataclasses import replace
from pathlib import Path
from typing import Any

from cli.exits import run_reporting
from danli_plan.agent.evaluation import AgentSettings, evaluate
from danli_plan.agent.report import summarize
from danli_plan.sim.episode_generation import generate_episodes

ORACLE = AgentSettings()
GROUNDED = replace(ORACLE, perception="grounded")
CONFIGURATIONS = (("oracle perception", ORACLE), ("grounded, default noise", GROUNDED),
                  ("grounded, default noise, every frame", replace(GROUNDED, keyframe_distance=0)),
                  ("grounded, no noise", replace(GROUNDED, detector_noise="none")),
                  ("grounded, DANLI-like noise", replace(GROUNDED, detector_noise="danli")))


def frame_times(scenes: int = 3, size: int = 150, noise: str = "default") -> tuple[float, int]:
    """Mean CPU milliseconds the grounding takes per frame (detection excluded) with the detector's `noise`, and
    the frames measured."""
    from danli_plan.agent.memory import WorldMemory
    from danli_plan.agent.perception import FrameSettings, make_perception
    from danli_plan.domain import load_domain
    from danli_plan.environment import Action
    from danli_plan.sim import Simulator, generate_scene

    domain = load_domain("teach")
    times: list[float] = []
    moves = ["Turn Left"] * 4 + ["Look Down"] + ["Turn Left"] * 4 + ["Forward", "Forward", "Turn Right"] * 4
    for seed in range(scenes):
        simulator = Simulator(generate_scene(seed), frame_size=(size, size), domain=domain)
        perception = make_perception("grounded", seed, FrameSettings(noise=noise, keyframe_distance=0), domain)  # every frame: the cost of one
        memory = WorldMemory()
        perception.update(memory, simulator.reset(), 0)
        for step, name in enumerate(moves, start=1):
            perception.update(memory, simulator.step(Action(name)).observation, step)
        times += perception.times.grounding  # type: ignore[attr-defined]
    return 1000 * sum(times) / len(times), len(times)


def steps_and_cpu(records: Path) -> tuple[int, float]:
    """The agent's steps and the CPU seconds (the workers' and their planners', as each record measured them)
    over the episodes of a records file."""
    with records.open(encoding="utf-8") as lines:
        rows = [json.loads(line) for line in lines if line.strip()]
    return sum(r.get("agent_length", 0) for r in rows), sum(r.get("cpu_s", 0.0) for r in rows)


def round_ratios(runs: list[tuple[float, int, float]], oracle_runs: list[tuple[float, int, float]]) -> tuple[float, float]:
    """The medians over the rounds of a configuration's episodes/s over the oracle's and of the oracle's CPU over
    its CPU, each round against the oracle's run of the same round."""
    rates = [rate / o_rate for (rate, _, _), (o_rate, _, _) in zip(runs, oracle_runs, strict=True)]
    cpus = [o_cpu / cpu if cpu else 0.0 for (_, _, cpu), (_, _, o_cpu) in zip(runs, oracle_runs, strict=True)]
    return statistics.median(rates), statistics.median(cpus)


def warm_up(paths: list[Path], workers: int, out: Path) -> None:
    """Each configuration on two episodes, untimed: the planners' and the grounding's imports and the workers'
    start are then paid by no row (the first row, the oracle's, paid them before and looked slower)."""
    for _, settings in CONFIGURATIONS:
        scratch = out / "warm-up.jsonl"
        scratch.unlink(missing_ok=True)
        evaluate(paths[:2], settings, scratch, workers, progress=False)
        scratch.unlink()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=Path, default=Path("benchmark-episodes/unseen"))
    parser.add_argument("--n", type=int, default=200)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--workers", type=int, default=1)
    parser.add_argument("--out", type=Path, default=Path("benchmark-grounding"))
    parser.add_argument("--rounds", type=int, default=1,
                        help="run every configuration this many times, in turn (the machine's load drifts between rows)")
    args = parser.parse_args()
    generate_episodes(args.episodes, args.n, seed=args.seed, split="unseen")
    paths = sorted(args.episodes.glob("unseen_*.json"))[:args.n]
    args.out.mkdir(parents=True, exist_ok=True)
    warm_up(paths, args.workers, args.out)
    runs: dict[str, list[tuple[float, int, float]]] = {name: [] for name, _ in CONFIGURATIONS}
    summaries: dict[str, dict[str, Any]] = {}
    for _ in range(args.rounds):
        for name, settings in CONFIGURATIONS:
            out = args.out / f"{name.replace(' ', '-').replace(',', '')}.jsonl"
            out.unlink(missing_ok=True)  # throughput needs a fresh run
            start = time.perf_counter()
            summaries[name] = summarize(evaluate(paths, settings, out, args.workers, progress=False))
            runs[name].append((len(paths) / (time.perf_counter() - start), *steps_and_cpu(out)))
    rows = [(name, summaries[name], *(statistics.median(figure) for figure in zip(*runs[name], strict=True)))
            for name, _ in CONFIGURATIONS]
    oracle_sr, oracle_runs = rows[0][1]["overall"]["SR"], runs[CONFIGURATIONS[0][0]]
    print(f"{len(paths)} unseen episodes, oracle subgoals, {args.workers} worker(s), {args.rounds} round(s): "
          "episodes/s, CPU and the ratios to the oracle the medians over the rounds")
    print("| perception | SR | GC | SR / oracle | precision | recall | id switches | relations | states | ms/frame | episodes/s "
          "| / oracle | CPU s | CPU ms/step | oracle CPU / CPU |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for name, summary, rate, taken, cpu in rows:
        m, p = summary["overall"], summary.get("perception")
        figures = (f"{p['precision']:.3f} | {p['recall']:.3f} | {p['identity_switches']:.1f} | {p['relation_accuracy']:.3f} | "
                   f"{p['state_accuracy']:.3f} | {p['ms_per_frame']:.1f}") if p else "- | - | - | - | - | -"
        share = m["SR"] / oracle_sr if oracle_sr else 0.0
        rate_share, cpu_share = round_ratios(runs[name], oracle_runs)
        print(f"| {name} | {m['SR']:.1f} | {m['GC']:.1f} | {share:.2f} | {figures} | {rate:.2f} | {rate_share:.2f} "
              f"| {cpu:.1f} | {1000 * cpu / max(taken, 1):.2f} | {cpu_share:.2f} |")
    if args.rounds > 1:
        for name, _ in CONFIGURATIONS[1:]:
            ratios = ", ".join(f"{rate / o_rate:.2f} ({o_cpu / cpu:.2f})"
                               for (rate, _, cpu), (o_rate, _, o_cpu) in zip(runs[name], oracle_runs, strict=True))
            print(f"{name} / oracle per round, episodes/s (CPU): {ratios}")
    print("failure reasons (failed episodes):")
    for name, summary, *_ in rows:
        reasons = ", ".join(f"{reason} {count}" for reason, count in summary["failures"].items() if count)
        print(f"  {name}: {reasons or 'none'}")
    for noise in ("default", "danli"):
        ms, frames = frame_times(noise=noise)
        print(f"grounding of a 150x150 frame: {ms:.1f} ms CPU per frame ({frames} frames, {noise} noise, detection excluded)")


if __name__ == "__main__":
    sys.exit(run_reporting(main, "grounded_perception.py"))
