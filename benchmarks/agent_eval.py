"""The agent's results table: DANLI against the PaP baseline and the ablations, with TEACh's metrics.

On N generated unseen episodes (made first with the episodes generator if the folder lacks them): the
planning agent with oracle perception and oracle subgoals (target SR >= 85%), DANLI-PaP, and the ablations
--no-prune, --no-replan and --last-subgoal-only on the first M episodes (side by side with the full agent
on the same M; pruning also at a tight planning limit, both ways), then noisy perception with rule-based subgoals,
then joint planning (`--joint`) and the search without its learned location prior (`--location-prior none`) on
the N episodes against the full agent.
Throughput (episodes per second, local backend) is measured on the full agent's run, which always starts from an empty results file.
Run: python benchmarks/agent_eval.py [--episodes DIR] [--n 200] [--ablation-n 50] [--workers 2] [--out DIR]
"""

from __future__ import annotations

import argparse
import sys
import time
from dataclasses import replace
from pathlib import Path

from cli.exits import run_reporting
from danli_plan.agent.evaluation import AgentSettings, evaluate
from danli_plan.agent.report import render, summarize
from danli_plan.sim.episode_generation import generate_episodes

FULL = AgentSettings()
ABLATIONS = (("no pruning", replace(FULL, prune=False)), ("no replanning", replace(FULL, replan=False)),
             ("last subgoal only", replace(FULL, last_subgoal_only=True)))
TIGHT_S = 2.0
"""A planning limit as tight, relative to unpruned planning times, as DANLI's 120 s was to its 94 s."""


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=Path, default=Path("benchmark-episodes/unseen"))
    parser.add_argument("--n", type=int, default=200)
    parser.add_argument("--ablation-n", type=int, default=50)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--out", type=Path, default=Path("benchmark-agent"))
    args = parser.parse_args()
    generate_episodes(args.episodes, args.n, seed=args.seed, split="unseen")
    paths = sorted(args.episodes.glob("unseen_*.json"))[:args.n]
    subset = paths[:args.ablation_n]
    args.out.mkdir(parents=True, exist_ok=True)

    fresh = args.out / "danli-oracle.jsonl"
    fresh.unlink(missing_ok=True)
    start = time.perf_counter()
    full = summarize(evaluate(paths, FULL, fresh, args.workers))
    elapsed = time.perf_counter() - start
    rows = [("DANLI (oracle perception, oracle subgoals)", len(paths), full)]
    pap = summarize(evaluate(paths, replace(FULL, agent="pap"), args.out / "pap.jsonl", args.workers))
    rows.append(("DANLI-PaP (procedures as programs)", len(paths), pap))
    rows.append(("DANLI, same episodes as the ablations", len(subset), summarize(evaluate(subset, FULL, fresh, args.workers))))
    for name, settings in ABLATIONS:
        rows.append((f"  {name}", len(subset), summarize(evaluate(subset, settings, args.out / f"{name.replace(' ', '-')}.jsonl", args.workers))))
    tight = replace(FULL, plan_timeout_s=TIGHT_S)
    rows.append((f"DANLI, {TIGHT_S:g} s planning limit", len(subset), summarize(evaluate(subset, tight, args.out / "tight.jsonl", args.workers))))
    rows.append((f"  no pruning, {TIGHT_S:g} s planning limit", len(subset),
                 summarize(evaluate(subset, replace(tight, prune=False), args.out / "tight-no-pruning.jsonl", args.workers))))
    noisy_settings = replace(FULL, perception="noisy", subgoals="rules")
    noisy = summarize(evaluate(paths, noisy_settings, args.out / "noisy-rules.jsonl", args.workers))
    rows.append(("DANLI (noisy perception, rule-based subgoals)", len(paths), noisy))
    joint = summarize(evaluate(paths, replace(FULL, joint=True), args.out / "joint.jsonl", args.workers))
    rows.append(("DANLI, joint planning (--joint)", len(paths), joint))
    no_prior = summarize(evaluate(paths, replace(FULL, location_prior="none"), args.out / "no-prior.jsonl", args.workers))
    rows.append(("DANLI, no location prior (--location-prior none)", len(paths), no_prior))

    print(f"\n{len(paths)} unseen episodes; {args.workers} local worker(s)")
    print(f"| {'agent':<46} | {'N':>4} | {'SR':>6} | {'GC':>6} | {'PLW-SR':>6} | {'PLW-GC':>6} |")
    print(f"|{'-' * 48}|{'-' * 6}|{'-' * 8}|{'-' * 8}|{'-' * 8}|{'-' * 8}|")
    for name, n, summary in rows:
        m = summary["overall"]
        print(f"| {name:<46} | {n:>4} | {m['SR']:>6.2f} | {m['GC']:>6.2f} | {m['PLW-SR']:>6.2f} | {m['PLW-GC']:>6.2f} |")
    rate = len(paths) / elapsed
    print(f"\nthroughput, full agent, local backend: {len(paths)} episodes in {elapsed:.1f} s = {rate:.2f} episodes/s "
          f"(target >= 2: {'met' if rate >= 2 else 'NOT met'})")
    sr = full["overall"]["SR"]
    print(f"SR with oracle perception and subgoals: {sr:.2f}% (target >= 85%: {'met' if sr >= 85 else 'NOT met'}); "
          f"beats PaP ({pap['overall']['SR']:.2f}%): {'yes' if sr > pap['overall']['SR'] else 'NO'}")
    for base_row, ablations in ((2, rows[3:6]), (6, rows[7:8])):
        base = rows[base_row][2]["overall"]["SR"]
        for name, _, summary in ablations:
            lowered = summary["overall"]["SR"] < base
            print(f"ablation {name.strip()}: SR {summary['overall']['SR']:.2f}% vs {base:.2f}% ({'lower' if lowered else 'NOT lower'})")
    gained = {m: joint["overall"][m] - full["overall"][m] for m in ("SR", "PLW-SR", "PLW-GC")}
    print(f"joint against per-subgoal planning: SR {gained['SR']:+.2f}, PLW-SR {gained['PLW-SR']:+.2f}, PLW-GC {gained['PLW-GC']:+.2f} "
          f"(target PLW-SR >= 88: {'met' if joint['overall']['PLW-SR'] >= 88 else 'NOT met'})")
    print(f"location prior against none: PLW-SR {full['overall']['PLW-SR'] - no_prior['overall']['PLW-SR']:+.2f}; "
          f"PLW-SR {full['overall']['PLW-SR']:.2f} (target >= 88: {'met' if full['overall']['PLW-SR'] >= 88 else 'NOT met'})")
    print()
    print(render(full, "DANLI, oracle perception, oracle subgoals"))
    print(render(pap, "DANLI-PaP"))
    print(render(noisy, "DANLI, noisy perception, rule-based subgoals"))


if __name__ == "__main__":
    sys.exit(run_reporting(main, "agent_eval.py"))
