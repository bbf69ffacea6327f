"""Overhead of running Fast Downward: the driver script vs danli's fork-and-exec runner.

Times, side by side and interleaved in one run, on the same small problem:

(a) the Fast Downward driver, ``python .../up_fast_downward/downward/fast-downward.py
    --plan-file PLAN DOMAIN PROBLEM --search SEARCH`` as a subprocess (a fresh interpreter that
    starts, imports and runs the translator, then the search binary);
(b) :func:`danli_plan.planners.fast_downward.run_fast_downward` (translator imported once
    in this process, translation in a forked child, search binary exec'd directly).

Prints the median and 95th percentile of each and their ratio.  The one-off cost of (b)'s first
call (which imports the translator) is measured and printed separately.

Usage: python benchmarks/fd_runner_overhead.py [--runs 20] [--search lama-first|astar-hmax|astar-blind]
       [--domain FILE --problem FILE]
By default the problem is `Mug isFilledWithCoffee` on examples/coffee_small.json, compiled by danli.
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

from cli.exits import run_reporting
from danli_plan.planners import fast_downward as fd

SEARCHES = {"lama-first": fd.LAMA_FIRST, "astar-hmax": fd.ASTAR_HMAX, "astar-blind": fd.ASTAR_BLIND}

def driver_script() -> Path:
    """``fast-downward.py`` next to the search binary's build tree."""
    script = fd.downward_binary().parents[3] / "fast-downward.py"
    if not script.is_file():
        raise FileNotFoundError(f"no Fast Downward driver at {script}")
    return script


def _cost_order(cost: float | None) -> tuple[bool, float]:
    """Plan costs in order, a missing one (no plan) last."""
    return cost is None, cost or 0.0


def percentile(values: list[float], q: float) -> float:
    """The q-th percentile (0..100), linear interpolation between closest ranks."""
    ordered = sorted(values)
    if len(ordered) == 1:
        return ordered[0]
    rank = (len(ordered) - 1) * q / 100.0
    low = int(rank)
    high = min(low + 1, len(ordered) - 1)
    return ordered[low] + (ordered[high] - ordered[low]) * (rank - low)


def read_cost(plan_file: Path) -> float | None:
    for line in plan_file.read_text().splitlines():
        if line.startswith(";") and "cost" in line and "=" in line:
            return float(line.split("=", 1)[1].split()[0])
    return None


def run_driver(script: Path, domain: Path, problem: Path, search: str, workdir: Path) -> tuple[float, float | None]:
    plan = workdir / "plan"
    for old in workdir.glob("plan*"):
        old.unlink()
    started = time.perf_counter()
    completed = subprocess.run(
        [sys.executable, str(script), "--plan-file", str(plan), str(domain), str(problem),
         "--search", search],
        cwd=workdir, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, check=False,
    )
    elapsed = time.perf_counter() - started
    if completed.returncode != 0:
        raise RuntimeError(f"driver exit code {completed.returncode}: {completed.stderr.decode()[-500:]}")
    return elapsed, read_cost(plan)


def choose_task(args: argparse.Namespace, search: str) -> tuple[str, str, str]:
    """The given PDDL pair, or the coffee corner of examples/coffee_small.json compiled by danli."""
    if args.domain and args.problem:
        return (Path(args.domain).read_text(), Path(args.problem).read_text(),
                f"{args.domain} + {args.problem}")
    from danli_plan.compiler import compile_problem
    from danli_plan.subgoal import parse_subgoal
    from danli_plan.world_io import load_world_and_domain

    domain, world = load_world_and_domain(REPO / "examples" / "coffee_small.json")
    compiled = compile_problem(domain, world, parse_subgoal("Mug isFilledWithCoffee"))
    return domain.pddl_text, compiled.problem_pddl(), "examples/coffee_small.json, `Mug isFilledWithCoffee`"

def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--runs", type=int, default=20)
    parser.add_argument("--search", choices=sorted(SEARCHES), default="lama-first")
    parser.add_argument("--domain")
    parser.add_argument("--problem")
    args = parser.parse_args()
    search = SEARCHES[args.search]

    started = time.perf_counter()
    fd.run_fast_downward(*choose_task(args, search)[:2], search)
    first_s = time.perf_counter() - started

    domain_text, problem_text, label = choose_task(args, search)
    script = driver_script()
    driver_times: list[float] = []
    runner_times: list[float] = []
    translate_times: list[float] = []
    search_times: list[float] = []
    driver_costs: set[float | None] = set()
    runner_costs: set[float | None] = set()
    with tempfile.TemporaryDirectory(prefix="fd-bench-") as tmp:
        workdir = Path(tmp)
        domain = workdir / "domain.pddl"
        problem = workdir / "problem.pddl"
        domain.write_text(domain_text)
        problem.write_text(problem_text)
        run_driver(script, domain, problem, search, workdir)  # page cache, .pyc files
        fd.run_fast_downward(domain_text, problem_text, search)
        for _ in range(args.runs):  # interleaved, so drift hits both alike
            elapsed, cost = run_driver(script, domain, problem, search, workdir)
            driver_times.append(elapsed)
            driver_costs.add(cost)
            started = time.perf_counter()
            result = fd.run_fast_downward(domain_text, problem_text, search)
            runner_times.append(time.perf_counter() - started)
            if result.status != "solved":
                raise RuntimeError(f"run_fast_downward: {result.status}: {result.message}")
            runner_costs.add(result.cost)
            translate_times.append(result.translate_s)
            search_times.append(result.search_s)

    ms = 1000.0
    print(f"task: {label}; search: {args.search}; {args.runs} runs each, interleaved; "
          f"python {sys.version.split()[0]}")
    print(f"first run_fast_downward (imports the translator into this process): {first_s * ms:.1f} ms")
    print(f"{'':28} {'median':>10} {'p95':>10} {'min':>10}")
    for name, times in (("(a) fast-downward.py driver", driver_times),
                        ("(b) run_fast_downward", runner_times)):
        print(f"{name:28} {statistics.median(times) * ms:8.1f}ms {percentile(times, 95) * ms:8.1f}ms "
              f"{min(times) * ms:8.1f}ms")
    print(f"{'    of which translate':28} {statistics.median(translate_times) * ms:8.1f}ms "
          f"{percentile(translate_times, 95) * ms:8.1f}ms {min(translate_times) * ms:8.1f}ms")
    print(f"{'    of which search':28} {statistics.median(search_times) * ms:8.1f}ms "
          f"{percentile(search_times, 95) * ms:8.1f}ms {min(search_times) * ms:8.1f}ms")
    print(f"ratio (a)/(b): median {statistics.median(driver_times) / statistics.median(runner_times):.2f}x, "
          f"p95 {percentile(driver_times, 95) / percentile(runner_times, 95):.2f}x")
    print(f"plan costs: driver {sorted(driver_costs, key=_cost_order)}, runner {sorted(runner_costs, key=_cost_order)}")


if __name__ == "__main__":
    sys.exit(run_reporting(main, "fd_runner_overhead.py"))
