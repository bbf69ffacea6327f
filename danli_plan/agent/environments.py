"""Environments by name: what an episode is run in for an evaluation. `sim` is the built-in simulator.

Each factory takes the episode (a `danli_plan.agent.runnable.Runnable`: `instance_id`, `floor_plan`, `world`,
generated or a real TEACh instance, in EDH or TfD mode) and the domain and returns an `EvaluatedEnvironment`: an `Environment` that
also gives its true world, on which the episode's goal conditions are counted at the end. A user's own is
named as `package.module:Class` (called as `Class(episode, domain)`) or registered under `danli.environments`.
The built-in one also takes the frame size (larger for a perception from frames).
"""

from __future__ import annotations

from typing import Any, Protocol, runtime_checkable

from danli_plan.domain import DomainSpec
from danli_plan.environment import Environment
from danli_plan.registry import Entry, Registry
from danli_plan.world import WorldState

FRAME_SIZE = (64, 64)
"""Frames small enough to render fast, large enough for a click inside a mug's mask."""
GROUNDED_FRAME_SIZE = (128, 128)
"""Frames for a perception from frames: large enough that a potato slice in a pan covers a few pixels."""


@runtime_checkable
class EvaluatedEnvironment(Environment, Protocol):
    """An environment whose true world the evaluation can read to score the episode."""

    def world(self) -> WorldState: ...


def _simulator(episode: Any, domain: DomainSpec, frame_size: tuple[int, int] = FRAME_SIZE) -> EvaluatedEnvironment:
    from danli_plan.sim import Scene, Simulator

    return Simulator(Scene(episode.floor_plan, episode.world, episode.instance_id), frame_size=frame_size, domain=domain)


ENVIRONMENTS: Registry[EvaluatedEnvironment] = Registry(
    "environment", "danli.environments", EvaluatedEnvironment,
    "`reset()`, `step(action)`, `observation()` and `world()` (the danli Environment protocol and the true world)", [
        Entry("sim", "the built-in household simulator", _simulator),
    ])
