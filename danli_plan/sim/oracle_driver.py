"""The oracle driver: plans subgoals one after another on the simulator's true world and carries each plan
out as primitive TEACh actions, giving the reference action sequence of an episode.

`Goto` becomes the shortest path to a viewpoint of the target (danli_plan.navigation); every interaction
first turns and looks to the target, then clicks a view point that selects it (`Simulator.point_for`),
recorded with the instance id in `oid` as TEACh records it. A plan whose action fails in the simulator is
planned again from where the world is now (a few times), as an online agent would. With `incidentals`, the
driver may pick things up and put them down on the way before a step, as real drivers do
(danli_plan.sim.incidental); the run records which actions those were.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from dataclasses import dataclass, replace

from danli_plan.domain import DomainSpec
from danli_plan.environment import Action
from danli_plan.episode import ActionRecord
from danli_plan.errors import DanliError
from danli_plan.floor_plan import FloorPlan
from danli_plan.navigation import (
    REACH,
    OccupancyGrid,
    facing_actions,
    plan_to_instance,
    viewpoints,
)
from danli_plan.plan import PlanStep
from danli_plan.plan_actions import interaction
from danli_plan.planners import REFERENCE_PLANNER
from danli_plan.planning import PlanResult, plan_subgoals
from danli_plan.sim.incidental import IncidentalKind, IncidentalMove, Incidentals, as_seen_from, same_goal
from danli_plan.sim.scene import Scene
from danli_plan.sim.simulator import Simulator
from danli_plan.subgoal import Subgoal, instance_class
from danli_plan.world import Instance, WorldState

log = logging.getLogger(__name__)

MAX_REPLANS = 4
LOW = 0.6  # objects lower than this (metres) may be out of reach or sight of a camera 1.5 m up
# Receptacles a kitchen has one or two of, cleared when full rather than avoided.
CLEAR_FIRST = frozenset({"Sink", "SinkBasin", "StoveBurner", "CoffeeMachine", "Toaster", "Microwave", "Pot", "Pan"})
PLAN_TIMEOUT_S = 30.0
# Plan action -> (TEACh action, index of the argument the agent clicks on).
class OracleError(DanliError):
    """The oracle found no plan for a subgoal, or could not carry one out in the simulator."""


@dataclass(frozen=True)
class OracleRun:
    """What the oracle did: its actions, how many plans it made, and how many actions failed."""

    actions: tuple[ActionRecord, ...]
    plans: int
    failed_actions: int
    step_ends: tuple[int, ...] = ()
    """How many of the actions were done when each subgoal was reached (which actions do which step)."""
    incidental: tuple[IncidentalMove, ...] = ()
    """The incidental moves made on the way, with the actions that made them."""


def oracle_world(world: WorldState, hidden: frozenset[str] | set[str] = frozenset()) -> WorldState:
    """What the oracle plans on: every instance observed (it knows everything), without the receptacles
    in `hidden` (found full), whose contents then stand where those receptacles stood."""
    parents = {i.id: i.parents for i in world.instances}
    instances = []
    for i in world.instances:
        if i.id in hidden:
            continue
        up = tuple(dict.fromkeys(q for p in i.parents for q in ((p,) if p not in hidden else parents[p]) if q not in hidden))
        instances.append(replace(i, observed=True, parents=up))
    return replace(world, instances=tuple(instances))


class _Driver:
    def __init__(self, sim: Simulator, floor_plan: FloorPlan, domain: DomainSpec) -> None:
        self.sim, self.floor_plan, self.domain = sim, floor_plan, domain
        self.records: list[ActionRecord] = []
        self.failed = 0
        self.last_failure = ""
        self.full: set[str] = set()  # receptacles found full, objects out of reach: the planner does not see them
        self.blocked: str | None = None  # the receptacle the last failed Place found full

    def act(self, action: Action, record: ActionRecord) -> bool:
        result = self.sim.step(action)
        self.records.append(record)
        if not result.success:
            self.failed += 1
            self.last_failure = f"{record.action_name} {record.oid or ''}".strip() + f": {result.reason}"
            log.debug("oracle action %s failed: %s", record, result.reason)
        return result.success

    def move(self, names: Sequence[str]) -> bool:
        return all(self.act(Action(name), ActionRecord(name)) for name in names)

    def goto(self, grid: OccupancyGrid, target: Instance, must_reach: bool) -> bool:
        """Walk to a pose from which the target can be clicked (DANLI's 1.35 m first, then the simulator's
        reach); unless `must_reach`, to any viewpoint when none is clear (the target is in a closed box)."""
        pose = self.sim.observation().pose
        def clear(p):
            return self.sim.can_interact(target.id, p)
        limit, camera = self.sim.reach, self.sim.camera
        route = (plan_to_instance(grid, pose, target, REACH, clear, limit, camera=camera)
                 or plan_to_instance(grid, pose, target, limit, clear, limit, camera=camera)
                 or (None if must_reach else plan_to_instance(grid, pose, target, limit, None, limit, camera=camera)))
        if route is None:
            self.last_failure = f"no path to {target.id}"
            return False
        return self.move(route[0])

    def execute(self, plan: Sequence[PlanStep]) -> bool:
        """Carry out the plan; False as soon as something fails (the caller plans again)."""
        grid = OccupancyGrid.from_scene(self.floor_plan, self.sim.world(), self.domain.ontology)
        for step in plan:
            world = self.sim.world()
            if step.action == "Goto":
                target = world.by_id.get(step.args[1])
                if target is None or not self.goto(grid, target, must_reach=False):
                    return False
                continue
            known = interaction(step)
            if known is None:
                raise OracleError(f"the oracle cannot carry out `{step}` (it knows every object, so it never searches)")
            name, target_id = known
            target = world.by_id.get(target_id)
            if target is None:
                self.last_failure = f"no instance {target_id} for `{step}`"
                return False
            if not self.sim.can_interact(target.id) and not self.goto(grid, target, must_reach=True):
                return False
            if not self.move(facing_actions(self.sim.observation().pose, target, self.sim.camera) or []):
                return False
            point = self.sim.point_for(target.id)
            if point is None:
                action, record = Action(name, instance=target.id), ActionRecord(name, target.id)
            else:
                action, record = Action(name, point=point), ActionRecord(name, target.id, point[1], point[0])
            if not self.act(action, record):
                if name == "Place" and self.last_failure.endswith("receptacle full"):
                    self.blocked = target.id
                return False
        return True

    def move_incidentally(self, incidentals: Incidentals, kind: IncidentalKind, ident: str) -> IncidentalMove | None:
        """Pick the object up and put it down where `incidentals` says (else back where it was); None when no
        action was taken (the way to it failed at once); an OracleError when it stays in hand or the task's goal
        conditions changed."""
        start, world = len(self.records), self.sim.world()
        before, source = incidentals.goal(world), world.by_id[ident].parents[0]
        targets = incidentals.destinations(self.sim, ident, self.domain)
        put = None
        if self.execute([PlanStep("Goto", ("start", ident)), PlanStep("Pickup", (ident,))]) and self.sim.holding == ident:
            put = next((t for t in dict.fromkeys([*targets, source])
                        if self.execute([PlanStep("Goto", ("start", t)), PlanStep("Place", (ident, t))])), None)
        self.blocked = None
        if self.sim.holding == ident:
            raise OracleError(f"an incidental pick-up of {ident} found nowhere to put it down (last: {self.last_failure})")
        if not same_goal(before, incidentals.goal(as_seen_from(self.sim.world(), world))):
            raise OracleError(f"an incidental move of {ident} changed the goal conditions")
        return IncidentalMove(kind, ident, source, put, start, len(self.records)) if len(self.records) > start else None

    def level_camera(self) -> None:
        """Look straight ahead again, so that an episode can start from this pose (world states keep no pitch)."""
        pitch = self.sim.observation().pose.pitch
        self.move(["Look Up" if pitch > 0 else "Look Down"] * (abs(pitch) // 30))


def unreachable(floor_plan: FloorPlan, world: WorldState, domain: DomainSpec, reach: float) -> frozenset[str]:
    """Objects that can be picked up but that cannot be clicked from any pose of the agent's region of the
    floor (the largest one, where scenes start it), even with every cabinet, drawer and fridge open: too far
    (deep in a low cabinet) or out of sight (under the counter). The oracle leaves them alone."""
    ontology = domain.ontology
    opened = replace(world, instances=tuple(replace(i, states={**i.states, "isOpen": True})
                                            if ontology.affords(i.class_name, "openable") else i for i in world.instances))
    sim = Simulator(Scene(floor_plan, opened), None, domain=domain)
    grid = sim.grid
    region = set(grid.largest_region())
    result = set()
    for i in world.instances:
        if i.centroid is None or not ontology.affords(i.class_name, "pickupable"):
            continue
        if i.centroid[1] > LOW and not any(ontology.affords(world.by_id[p].class_name, "openable") for p in i.parents):
            continue  # in the open and not near the floor: always within reach in these kitchens
        def clear(p, ident=i.id):
            return grid.cell_of(p.x, p.z) in region and sim.can_interact(ident, p)
        if not viewpoints(grid, i, reach, reach, clear, camera=sim.camera):
            result.add(i.id)
    return frozenset(result)


def run_oracle(sim: Simulator, floor_plan: FloorPlan, domain: DomainSpec, subgoals: Sequence[Subgoal],
               planner: str = REFERENCE_PLANNER, level_camera: bool = False, avoid: frozenset[str] = frozenset(),
               incidentals: Incidentals | None = None) -> OracleRun:
    """Plan and carry out the subgoals in order on the simulator; an OracleError when one cannot be done.
    The planner does not see the instances in `avoid` (those `unreachable` gives). A Place into a full
    receptacle is recovered as DANLI does: clear it first (`SinkBasin_0 isClear`) when it is a tool there is
    usually one of, else plan without it. With `incidentals`, each subgoal may be preceded by incidental
    moves; what each subgoal's own actions pick up is protected from later ones."""
    driver = _Driver(sim, floor_plan, domain)
    driver.full |= avoid
    plans = 0
    cleared: set[str] = set()
    ends: list[int] = []
    moves: list[IncidentalMove] = []

    def plan(subgoal: Subgoal) -> PlanResult:
        nonlocal plans
        hidden = driver.full - {subgoal.patient, subgoal.destination}
        result, _ = plan_subgoals(domain, oracle_world(sim.world(), hidden), [subgoal], planner, timeout_s=PLAN_TIMEOUT_S)
        plans += 1
        if hidden and result.solved and any(step.action == domain.search_action for step in result.plan):
            # Hiding a full receptacle left the planner without one of its class (a sink basin, say).
            result, _ = plan_subgoals(domain, oracle_world(sim.world()), [subgoal], planner, timeout_s=PLAN_TIMEOUT_S)
            plans += 1
        if not result.solved:
            raise OracleError(f"no plan for `{subgoal}` ({result.status}): {result.message}")
        return result

    for subgoal in subgoals:
        choice = None if incidentals is None else incidentals.choose(sim, subgoal, domain, driver.full)
        if incidentals is not None and choice is not None:
            kind, idents = choice
            for ident in idents:
                if incidentals.movable(sim, ident, domain, driver.full):
                    moves += [m for m in [driver.move_incidentally(incidentals, kind, ident)] if m is not None]
                    incidentals.moved.add(ident)
        start = len(driver.records)
        for _ in range(MAX_REPLANS):
            if driver.execute(plan(subgoal).plan):
                break
            blocked, driver.blocked = driver.blocked, None
            if blocked is None:
                continue
            if blocked == subgoal.destination:
                raise OracleError(f"could not carry out a plan for `{subgoal}`: {blocked} is full")
            if instance_class(blocked) in CLEAR_FIRST and blocked not in cleared:
                cleared.add(blocked)
                if driver.execute(plan(Subgoal(blocked, "isClear")).plan):
                    continue
            driver.full.add(blocked)
        else:
            raise OracleError(f"could not carry out a plan for `{subgoal}` in {MAX_REPLANS} tries (last: {driver.last_failure})")
        ends.append(len(driver.records))
        if incidentals is not None:
            incidentals.handled(r.oid for r in driver.records[start:] if r.action_name == "Pickup" and r.oid)
    if level_camera:
        driver.level_camera()
    return OracleRun(tuple(driver.records), plans, driver.failed, tuple(ends), tuple(moves))
