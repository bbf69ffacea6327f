"""Replaying an episode's recorded driver actions in the simulator: the path walked, the actions that
failed, and the goal conditions at the end (the check that a reference sequence reaches the goal)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from danli_plan.environment import Action, Pose
from danli_plan.episode import ActionRecord, Episode
from danli_plan.sim.scene import Scene
from danli_plan.sim.simulator import Simulator
from danli_plan.tasks.families import GoalStatus, check_goal
from danli_plan.world import WorldState


@dataclass(frozen=True)
class Replay:
    """The poses the agent went through, how many actions failed, the goal status and the world at the end."""

    path: tuple[Pose, ...]
    failed_actions: int
    status: GoalStatus
    world: WorldState


def episode_scene(episode: Episode) -> Scene:
    """The scene an episode starts in (its floor plan and its world after the history)."""
    return Scene(episode.floor_plan, episode.world, episode.instance_id, episode.split, episode.seed)


def to_action(record: ActionRecord) -> Action:
    """A recorded action as the simulator takes it: by its view point when it has one, else by instance."""
    if record.x is not None and record.y is not None:
        return Action(record.action_name, point=(record.y, record.x))
    return Action(record.action_name, instance=record.oid)


def replay(episode: Episode, actions: Sequence[ActionRecord] | None = None) -> Replay:
    """Carry out `actions` (the episode's reference sequence by default) from the episode's start."""
    sim = Simulator(episode_scene(episode), None)
    failed = 0
    poses = [sim.observation().pose]
    for record in episode.driver_actions_future if actions is None else actions:
        failed += not sim.step(to_action(record)).success
        poses.append(sim.observation().pose)
    world = sim.world()
    return Replay(tuple(poses), failed, check_goal(episode.task, world), world)
