"""Perception behind a protocol: an observation in, updates of the agent's WorldMemory out.

`OraclePerception` trusts the simulator's list of visible instances; `NoisyPerception` wraps any perception
with seeded noise (missed detections, wrong states), so that a learned perception (`grounding/`) can plug in
with the same interface and its effect on the agent be studied with the oracle's.
"""

from __future__ import annotations

import random
from dataclasses import dataclass, replace
from typing import Protocol, runtime_checkable

from danli_plan.agent.memory import WorldMemory
from danli_plan.environment import Observation
from danli_plan.registry import Entry, Registry
from danli_plan.subgoal import instance_class
from danli_plan.world import Instance

NOISY_STATES = ("isDirty", "isToggled", "isOpen", "isCooked", "isFilledWithLiquid", "isSliced")


@runtime_checkable
class Perception(Protocol):
    """Turns an observation into updates of the agent's memory; returns the ids it reported."""

    def update(self, memory: WorldMemory, observation: Observation, step: int) -> list[str]: ...


class OraclePerception:
    """The simulator's visible instances with their true states, classes and positions."""

    def update(self, memory: WorldMemory, observation: Observation, step: int) -> list[str]:
        memory.pose = observation.pose
        memory.holding = observation.holding
        for instance in observation.visible:
            memory.observe(instance, step)
        held = observation.holding
        if held and held not in memory.instances:  # held since before the agent looked: known by its id only
            memory.instances[held] = Instance(held, instance_class(held) or held.split("_")[0])
        if held:
            memory.picked_up(held)
        return [i.id for i in observation.visible]


@dataclass
class NoisyPerception:
    """Another perception with noise: each visible instance is missed with `miss_rate`, and each of its
    states in NOISY_STATES is reported flipped with `state_error_rate`; seeded, so runs repeat."""

    inner: Perception
    miss_rate: float = 0.1
    state_error_rate: float = 0.05
    seed: int = 0

    def __post_init__(self) -> None:
        self.rng = random.Random(self.seed)

    def update(self, memory: WorldMemory, observation: Observation, step: int) -> list[str]:
        kept = []
        for instance in observation.visible:
            if self.rng.random() < self.miss_rate:
                continue
            kept.append(self._perturb(instance))
        return self.inner.update(memory, replace(observation, visible=tuple(kept)), step)

    def _perturb(self, instance: Instance) -> Instance:
        states = dict(instance.states)
        for state in NOISY_STATES:
            if state in states and self.rng.random() < self.state_error_rate:
                states[state] = not states[state]
        return replace(instance, states=states) if states != dict(instance.states) else instance


PERCEPTIONS: Registry[Perception] = Registry(
    "perception", "danli.perceptions", Perception, "`update(memory, observation, step)` (the danli Perception protocol)", [
        Entry("oracle", "the simulator's visible instances", lambda seed: OraclePerception()),
        Entry("noisy", "missed detections and wrong states, seeded", lambda seed: NoisyPerception(OraclePerception(), seed=seed)),
    ])
"""Perceptions by name; each factory takes the episode's seed (a `package.module:Class` is called as `Class(seed)`)."""


def make_perception(name: str, seed: int = 0) -> Perception:
    """A perception by registry name (`oracle`, `noisy`, `package.module:Class`), seeded per episode."""
    return PERCEPTIONS.create(name, seed)
