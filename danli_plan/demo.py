"""The built-in demonstration: a TEACh-size kitchen and one subgoal per predicate, planned in turn; then the
agent carrying out one generated episode in the simulator."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from typing import Any

from danli_plan.domain import BUILTIN_DOMAINS
from danli_plan.planning import PlanResult, plan_subgoals
from danli_plan.subgoal import Subgoal, parse_subgoal
from danli_plan.world_io import load_world_and_domain

EXAMPLE_KITCHEN = BUILTIN_DOMAINS.parent / "examples" / "kitchen.json"

DEMO_GOALS = (
    ("make coffee in a clean mug", ["Mug simbotIsFilledWithCoffee"]),
    ("rinse the dirty plate", ["Plate isClean"]),
    ("slice the bread and toast two slices", ["Bread isSliced", "2 BreadSliced isCooked"]),
    ("boil a potato", ["Potato simbotIsBoiled"]),
    ("water the plant", ["HousePlant isFilledWithLiquid"]),
    ("put a tomato slice on a plate", ["TomatoSliced parentReceptacles Plate"]),
    ("make a sandwich", ["Sandwich parentReceptacles DiningTable"]),
    ("pick up the kettle", ["Kettle isPickedUp"]),
)


def run_demo(world_path: Path = EXAMPLE_KITCHEN, planner: str = "fast-downward",
             timeout_s: float = 60.0) -> Iterator[tuple[str, list[Subgoal], PlanResult]]:
    """Plan each demonstration task on the world state; yields as each one is planned."""
    domain, world = load_world_and_domain(world_path)
    for title, texts in DEMO_GOALS:
        subgoals = [s for t in texts for s in parse_subgoal(t)]
        result, _ = plan_subgoals(domain, world, subgoals, planner, timeout_s=timeout_s)
        yield title, subgoals, result


DEMO_EPISODE: dict[str, Any] = {"index": 3, "seed": 0, "split": "unseen", "families": ("Coffee",)}
"""A generated Coffee episode whose agent run is short enough for the quick start."""


def run_agent_demo() -> tuple[Any, dict[str, Any]]:
    """Generate the demonstration episode and run the DANLI agent on it: the episode and the agent's record."""
    from danli_plan.agent.evaluation import AgentSettings, episode_record
    from danli_plan.agent.runnable import from_episode
    from danli_plan.domain import load_domain
    from danli_plan.episode_mode import Mode
    from danli_plan.sim.episode_generation import generate_episode

    domain = load_domain("teach")
    episode = generate_episode(**DEMO_EPISODE, domain=domain).episode
    return episode, episode_record(from_episode(episode, Mode.EDH, domain), AgentSettings(), domain)
