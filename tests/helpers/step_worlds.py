"""The gold steps of a generated episode (oracle instances included) and the world when each starts, replayed
from the game's start over the history and the reference actions (`extras.step_ends` says where steps end)."""

from __future__ import annotations

from danli_plan.domain import DomainSpec
from danli_plan.episode import Episode
from danli_plan.sim.gold_subgoals import GoldStep
from danli_plan.sim.replay import to_action
from danli_plan.sim.scene import Scene
from danli_plan.sim.simulator import Simulator
from danli_plan.subgoal import Subgoal
from danli_plan.world import WorldState
from danli_plan.world_io import world_from_dict
from learned.segments import step_bounds


def episode_steps(episode: Episode) -> list[GoldStep]:
    oracle = episode.extras["oracle_subgoals"]
    triples = [*oracle["completed"], *oracle["future"]]
    return [GoldStep(s, Subgoal(*t)) for s, t in zip((*episode.completed_subgoals, *episode.future_subgoals), triples, strict=True)]


def initial_world(episode: Episode, domain: DomainSpec) -> WorldState:
    initial = episode.extras.get("initial_world")
    return world_from_dict(initial, domain.ontology, episode.instance_id) if initial else episode.world


def step_worlds(episode: Episode, domain: DomainSpec) -> list[WorldState]:
    """The world when 0, 1, ... gold steps are done (one more than the steps)."""
    ends = episode.extras["step_ends"]
    actions = [*episode.driver_action_history, *episode.driver_actions_future]
    bounds = step_bounds(len(episode.driver_action_history), ends["history"], ends["future"])
    sim = Simulator(Scene(episode.floor_plan, initial_world(episode, domain), episode.instance_id, episode.split, episode.seed), None)
    worlds, done = [], 0
    for bound in bounds:
        for record in actions[done:bound]:
            sim.step(to_action(record))
        done = max(done, bound)
        worlds.append(sim.world())
    return worlds
