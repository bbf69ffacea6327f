"""The oracle driver: plans subgoals one after another on the simulator's true world and carries each plan
out as primitive TEACh actions, giving the reference action sequence of an episode.

`Goto` becomes the shortest path to a viewpoint of the target (danli_plan.navigation); every interaction
first turns and looks to the target, then clicks a point inside its mask (`point_on`), recorded with the
instance id in `oid` as TEACh records it. A plan whose action fails in the simulator is planned again from
where the world is now (a few times), as an online agent would.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from dataclasses import dataclass, replace

from danli_plan.domain import DomainSpec
from danli_plan.environment import Action
from danli_plan.episode import ActionRecord
from danli_plan.errors import DanliError
from danli_plan.navigation import OccupancyGrid, facing_actions, plan_to_instance
from danli_plan.plan import PlanStep
from danli_plan.planners import DEFAULT_PLANNER
from danli_plan.planning import plan_subgoals
from danli_plan.sim.floorplan import FloorPlan
from danli_plan.sim.simulator import Simulator
from danli_plan.sim.view import point_on
from danli_plan.subgoal import Subgoal
from danli_plan.world import WorldState

log = logging.getLogger(__name__)

MAX_REPLANS = 4
PLAN_TIMEOUT_S = 30.0
# Plan action -> (TEACh action, index of the argument the agent clicks on).
INTERACTIONS = {"Pickup": ("Pickup", 0), "Place": ("Place", 1), "Open": ("Open", 0), "Close": ("Close", 0),
                "ToggleOn": ("ToggleOn", 0), "ToggleOff": ("ToggleOff", 0), "Slice": ("Slice", 0),
                "PourToFillable": ("Pour", 1), "PourToSink": ("Pour", 1)}


class OracleError(DanliError):
    """The oracle found no plan for a subgoal, or could not carry one out in the simulator."""


@dataclass(frozen=True)
class OracleRun:
    """What the oracle did: its actions, how many plans it made, and how many actions failed."""

    actions: tuple[ActionRecord, ...]
    plans: int
    failed_actions: int


def all_observed(world: WorldState) -> WorldState:
    """The oracle knows everything: every instance observed."""
    return replace(world, instances=tuple(i if i.observed else replace(i, observed=True) for i in world.instances))


class _Driver:
    def __init__(self, sim: Simulator, floor_plan: FloorPlan, domain: DomainSpec) -> None:
        self.sim, self.floor_plan, self.domain = sim, floor_plan, domain
        self.records: list[ActionRecord] = []
        self.failed = 0

    def act(self, action: Action, record: ActionRecord) -> bool:
        result = self.sim.step(action)
        self.records.append(record)
        if not result.success:
            self.failed += 1
            log.debug("oracle action %s failed: %s", record, result.reason)
        return result.success

    def move(self, names: Sequence[str]) -> bool:
        return all(self.act(Action(name), ActionRecord(name)) for name in names)

    def execute(self, plan: Sequence[PlanStep]) -> bool:
        """Carry out the plan; False as soon as something fails (the caller plans again)."""
        grid = OccupancyGrid.from_scene(self.floor_plan, self.sim.world(), self.domain.ontology)
        for step in plan:
            world = self.sim.world()
            if step.action == "Goto":
                target = world.by_id.get(step.args[1])
                route = plan_to_instance(grid, self.sim.observation().pose, target) if target else None
                if route is None or not self.move(route[0]):
                    return False
                continue
            if step.action not in INTERACTIONS:
                raise OracleError(f"the oracle cannot carry out `{step}` (it knows every object, so it never searches)")
            name, k = INTERACTIONS[step.action]
            target = world.by_id.get(step.args[k])
            if target is None:
                return False
            turns = facing_actions(self.sim.observation().pose, target) or []
            if not self.move(turns):
                return False
            point = point_on(self.sim.observation(), target.id)
            if point is None:
                action, record = Action(name, instance=target.id), ActionRecord(name, target.id)
            else:
                action, record = Action(name, point=point), ActionRecord(name, target.id, round(point[1], 4), round(point[0], 4))
            if not self.act(action, record):
                return False
        return True

    def level_camera(self) -> None:
        """Look straight ahead again, so that an episode can start from this pose (world states keep no pitch)."""
        pitch = self.sim.observation().pose.pitch
        self.move(["Look Up" if pitch > 0 else "Look Down"] * (abs(pitch) // 30))


def run_oracle(sim: Simulator, floor_plan: FloorPlan, domain: DomainSpec, subgoals: Sequence[Subgoal],
               planner: str = DEFAULT_PLANNER, level_camera: bool = False) -> OracleRun:
    """Plan and carry out the subgoals in order on the simulator; an OracleError when one cannot be done."""
    driver = _Driver(sim, floor_plan, domain)
    plans = 0
    for subgoal in subgoals:
        for _ in range(MAX_REPLANS):
            result, _ = plan_subgoals(domain, all_observed(sim.world()), [subgoal], planner, timeout_s=PLAN_TIMEOUT_S)
            plans += 1
            if not result.solved:
                raise OracleError(f"no plan for `{subgoal}` ({result.status}): {result.message}")
            if driver.execute(result.plan):
                break
        else:
            raise OracleError(f"could not carry out a plan for `{subgoal}` in {MAX_REPLANS} tries")
    if level_camera:
        driver.level_camera()
    return OracleRun(tuple(driver.records), plans, driver.failed)
