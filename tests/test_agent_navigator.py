"""The navigator takes the room's outline and the camera from the environment's observations."""

from __future__ import annotations

import numpy as np
import pytest

from danli_plan.agent.actor import Actor, Limits, Trace
from danli_plan.agent.navigator import Navigator, NavigatorError
from danli_plan.agent.perception import OraclePerception
from danli_plan.domain import DomainSpec
from danli_plan.environment import Action, Observation, Pose, StepResult
from tests.helpers.sim_worlds import kitchen_sim


class Outlineless:
    """An environment whose observations describe no floor plan."""

    def reset(self) -> Observation:
        return self.observation()

    def step(self, action: Action) -> StepResult:
        return StepResult(self.observation(), True)

    def observation(self) -> Observation:
        return Observation(Pose(0.5, 0.5), None)


def test_the_map_is_the_observations_floor_plan_minus_seen_furniture(teach: DomainSpec) -> None:
    sim = kitchen_sim()
    actor = Actor(sim, OraclePerception(), Limits(), Trace())
    actor.start()
    grid = Navigator(teach.ontology).grid(actor)
    plan = sim.scene.floor_plan
    assert (grid.origin, grid.cell) == (plan.origin, plan.cell)
    assert not (grid.free & ~plan.inside).any()  # nothing outside the room is free
    assert np.count_nonzero(grid.free) < np.count_nonzero(plan.inside)  # the seen counter blocks cells


def test_an_environment_without_a_floor_plan_is_named_in_the_error(teach: DomainSpec) -> None:
    actor = Actor(Outlineless(), OraclePerception(), Limits(), Trace())
    actor.start()
    with pytest.raises(NavigatorError, match="observation has no `floor_plan`"):
        Navigator(teach.ontology).grid(actor)
