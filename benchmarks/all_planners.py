"""Every installed planner on the generated TEACh subgoal problems of benchmarks/pruning.py (pruned).

Prints coverage, time, cost and gap per planner (danli_plan.comparison.report), the median grounding +
compilation time of the engines on danli's ground route, the disagreements, and writes the coverage plot.
Run: python benchmarks/all_planners.py [--problems 200] [--seed 0] [--timeout 30] [--workers 1] [--out DIR]
[--planners all] (a rerun with the same --out resumes, and runs with different --planners share the results);
`--report-only`: the table of what `--out` holds so far, running nothing; `--compile-only`: only danli's grounding +
compilation for each engine's declared features, on every problem, in this process.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

from cli.exits import run_reporting
from danli_plan.comparison.problems import SubgoalTask
from danli_plan.comparison.report import coverage_plot, failure_lines, summarize, table
from danli_plan.comparison.runner import run_comparison
from danli_plan.files import atomic_write
from danli_plan.jobs import JsonlRecords
from danli_plan.planners.registry import installed_planners
from danli_plan.problem_sets import generate_subgoal_problems


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--problems", type=int, default=200)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--timeout", type=float, default=30.0)
    parser.add_argument("--workers", type=int, default=1)
    parser.add_argument("--planners", default="all", help="comma-separated names, or `all` (every installed planner)")
    parser.add_argument("--out", type=Path, default=Path("benchmark-planners"))
    parser.add_argument("--compile-only", action="store_true", help="time grounding + compilation only (no engine runs)")
    parser.add_argument("--report-only", action="store_true", help="print the table of the results in --out so far, running nothing")
    args = parser.parse_args()
    planners = installed_planners() if args.planners == "all" else args.planners.split(",")
    generated = generate_subgoal_problems(args.problems, args.seed, objects=(60, 130))
    tasks = [SubgoalTask(p.name, p.world, p.subgoals) for p in generated]
    if args.compile_only:
        compile_times(tasks, planners)
        return
    if args.report_only:
        names = {t.name for t in tasks}
        records = [r for r in JsonlRecords(args.out / "results.jsonl").earlier() if r["problem"] in names]
        done = {p: sum(r["planner"] == p for r in records) for p in planners}
        print(f"results so far in {args.out}: problems finished per planner (of {len(tasks)}): "
              + ", ".join(f"{p} {n}" for p, n in done.items()))
    else:
        records = run_comparison(tasks, planners, args.out, args.timeout, args.workers)
    print(f"{len(tasks)} generated subgoal problems (pruned), {args.timeout:g} s limit per problem, planners: {', '.join(planners)}")
    print(table(summarize(records, planners)), end="")
    ground = [r["details"]["ground_s"] for r in records if "up_problem_s" in r.get("details", {})]
    if ground:
        print(f"grounding + compilation for the unified-planning engines: median {1000 * statistics.median(ground):.0f} ms, "
              f"max {1000 * max(ground):.0f} ms over {len(ground)} solves")
    for line in failure_lines(records, planners, limit=40):
        print(f"  {line}")
    plot = coverage_plot(records, planners, args.out / "planners-coverage.png")
    atomic_write(args.out / "summary.json", json.dumps(summarize(records, planners), indent=1) + "\n")
    if plot:
        print(f"plot: {plot}")


def compile_times(tasks: list[SubgoalTask], planners: list[str]) -> None:
    """Median and max of danli's grounding + compilation (and of building the unified-planning problem) per
    distinct declaration among `planners`."""
    from danli_plan.compiler import compile_problem
    from danli_plan.domain import load_domain
    from danli_plan.pddl.grounder import Grounder
    from danli_plan.planners import get_planner
    from danli_plan.planners.features import Feature, features_of
    from danli_plan.planners.ground_compile import compile_ground
    from danli_plan.planners.up_ground import to_up_ground_problem
    from danli_plan.subgoal import parse_subgoal
    from danli_plan.world_io import world_from_dict

    domain = load_domain("teach")
    problems = []
    for task in tasks:
        world = world_from_dict(task.world, domain.ontology, task.name)
        problems.append(compile_problem(domain, world, [s for text in task.subgoals for s in parse_subgoal(text)]).problem)
    declarations: dict[frozenset[Feature], list[str]] = {}
    for name in planners:
        declared = features_of(get_planner(name))
        if declared is not None and name.split("@")[0] not in ("fast-downward", "fast-downward-opt", "fast-downward-blind",
                                                                "fast-downward-translator"):
            declarations.setdefault(declared, []).append(name)
    print(f"{len(problems)} problems: danli's grounding + compilation, then the unified-planning problem, per declaration")
    for declared, names in declarations.items():
        compile_s, build_s, actions = [], [], []
        for problem in problems:
            start = time.perf_counter()
            ground = Grounder(domain.pddl, problem).ground()
            if isinstance(ground.goal, bool):
                continue
            compiled = compile_ground(ground, declared)
            compile_s.append(time.perf_counter() - start)
            start = time.perf_counter()
            to_up_ground_problem(compiled)
            build_s.append(time.perf_counter() - start)
            actions.append(len(compiled.actions))
        print(f"  {', '.join(names)}: grounding + compilation median {1000 * statistics.median(compile_s):.0f} ms, "
              f"max {1000 * max(compile_s):.0f} ms; unified-planning problem median {1000 * statistics.median(build_s):.0f} ms, "
              f"max {1000 * max(build_s):.0f} ms; actions median {statistics.median(actions):.0f}, max {max(actions)}")


if __name__ == "__main__":
    sys.exit(run_reporting(main, "all_planners.py"))
