"""The navigator takes the room's outline and the camera from the environment's observations."""

from __future__ import annotations

import numpy as np
import pytest

from danli_plan.agent.actor import Actor, Limits, Trace
from danli_plan.agent.memory import WorldMemory
from danli_plan.agent.navigator import Navigator, NavigatorError
from danli_plan.agent.perception import OraclePerception
from danli_plan.domain import DomainSpec
from danli_plan.environment import Action, Observation, Pose, StepResult
from danli_plan.world import Instance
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


def test_with_frames_an_instance_hidden_from_one_viewpoint_is_looked_for_from_another(teach: DomainSpec) -> None:
    from danli_plan.detection import look_alikes
    from danli_plan.sim.detector import SimDetector
    from grounding.grounder import GroundingSettings
    from grounding.perception import GroundedPerception

    sim = kitchen_sim(frame_size=(96, 96))
    start = sim.pose

    class HiddenFromStart(GroundedPerception):
        """Frames from the start pose's cell never show anything (as if it stood behind a post)."""

        def update(self, memory: WorldMemory, observation: Observation, step: int) -> list[str]:
            self.here = (observation.pose.x, observation.pose.z)
            return super().update(memory, observation, step)

        def sees(self, ident: str) -> bool:
            return self.here != (start.x, start.z) and super().sees(ident)

    perception = HiddenFromStart(SimDetector(), teach.ontology, GroundingSettings(look_alikes=look_alikes(teach.folder)))
    actor = Actor(sim, perception, Limits(), Trace())
    actor.start()
    mug = next(i for i in actor.memory.instances.values() if i.class_name == "Mug")
    assert Navigator(teach.ontology).face(actor, mug)
    assert (actor.memory.pose.x, actor.memory.pose.z) != (start.x, start.z) and perception.sees(mug.id)


def _blind_to_the_mug(teach: DomainSpec) -> tuple[Actor, Navigator, Instance]:
    """A grounded actor in the kitchen whose frames never show the instance it faces, its navigator and the mug."""
    from danli_plan.detection import look_alikes
    from danli_plan.sim.detector import SimDetector
    from grounding.grounder import GroundingSettings
    from grounding.perception import GroundedPerception

    class Blind(GroundedPerception):
        def sees(self, ident: str) -> bool:
            return False

    perception = Blind(SimDetector(), teach.ontology, GroundingSettings(look_alikes=look_alikes(teach.folder)))
    actor = Actor(kitchen_sim(frame_size=(96, 96)), perception, Limits(), Trace())
    actor.start()
    navigator = Navigator(teach.ontology)
    mug = next(i for i in actor.memory.instances.values() if i.class_name == "Mug")
    return actor, navigator, mug


def test_an_instance_in_view_from_nowhere_is_looked_for_from_other_viewpoints_each_once(teach: DomainSpec) -> None:
    """Where a step back from a viewpoint left the agent is not the viewpoint: Goto does not lead back to it."""
    actor, navigator, mug = _blind_to_the_mug(teach)
    reached: list[tuple[float, float]] = [(actor.memory.pose.x, actor.memory.pose.z)]
    goto = navigator.goto

    def recorded(actor: Actor, instance: Instance, *args: object, **kwargs: object) -> str | None:
        error = goto(actor, instance, *args, **kwargs)  # type: ignore[arg-type]
        reached.append((actor.memory.pose.x, actor.memory.pose.z))
        return error
    navigator.goto = recorded  # type: ignore[method-assign]
    assert not navigator.face(actor, mug)
    assert len(reached) > 2 and len(set(reached)) == len(reached)


def test_an_instance_faced_without_elsewhere_is_looked_for_from_where_the_agent_stands_only(teach: DomainSpec) -> None:
    """A search looking into a container it opened, from a step closer, does not walk to other viewpoints of it."""
    actor, navigator, mug = _blind_to_the_mug(teach)
    walked: list[str] = []
    navigator.goto = lambda actor, instance, *args, **kwargs: walked.append(instance.id)  # type: ignore[method-assign,assignment,return-value]
    assert not navigator.face(actor, mug, elsewhere=False)
    assert walked == []


def test_looks_for_an_instance_not_in_view_stay_within_the_cameras_pitch_limits(teach: DomainSpec) -> None:
    """Something low in front is faced looking down as far as the camera goes: the look further down that
    a small thing missed by the view's centre gets is not sent (it would fail on the pitch limit)."""
    from danli_plan.detection import look_alikes
    from danli_plan.sim.detector import SimDetector
    from grounding.grounder import GroundingSettings
    from grounding.perception import GroundedPerception

    perception = GroundedPerception(SimDetector(), teach.ontology, GroundingSettings(look_alikes=look_alikes(teach.folder)))
    actor = Actor(kitchen_sim(frame_size=(96, 96)), perception, Limits(), Trace())
    actor.start()
    Navigator(teach.ontology).look_around(actor)
    low = Instance("Candle_0", "Candle", centroid=(actor.memory.pose.x, 0.1, 0.3), size=(0.05, 0.1, 0.05))
    assert not Navigator(teach.ontology).face(actor, low)
    looks = [e for e in actor.trace.events if e["event"] == "action" and e["action"].startswith("Look")]
    assert looks and all(e["success"] for e in looks)


def test_with_frames_the_cells_free_before_the_agent_opens_a_container_stay_free_near_it(teach: DomainSpec) -> None:
    """A door or drawer opened reaches into the aisle and the frames block the cells around it; within DOOR_M of the
    container they stay free (unless bumped into), farther away the frames' map holds."""
    from danli_plan.agent.navigator import DOOR_M
    from danli_plan.detection import look_alikes
    from danli_plan.navigation import OccupancyGrid, floor_distance
    from danli_plan.sim.detector import SimDetector
    from grounding.grounder import GroundingSettings
    from grounding.perception import GroundedPerception

    class Shut(GroundedPerception):
        """Once `shut`, the map the frames give blocks every cell."""

        shut = False

        def occupancy(self) -> OccupancyGrid | None:
            grid = super().occupancy()
            if grid is None or not self.shut:
                return grid
            return OccupancyGrid(np.zeros_like(grid.free), grid.origin, grid.cell)

    perception = Shut(SimDetector(), teach.ontology, GroundingSettings(look_alikes=look_alikes(teach.folder)))
    actor = Actor(kitchen_sim(frame_size=(96, 96)), perception, Limits(), Trace())
    actor.start()
    navigator = Navigator(teach.ontology)
    navigator.look_around(actor)
    before = navigator.grid(actor).free.copy()
    container = min((i for i in actor.memory.instances.values() if teach.ontology.affords(i.class_name, "openable")
                     and i.centroid is not None), key=lambda i: floor_distance(actor.memory.pose.x, actor.memory.pose.z, i))
    navigator.click(actor, "Open", container.id)
    perception.shut = True
    bumped = next(iter(navigator.kept_free))
    navigator.bumped.add(bumped)
    after = navigator.grid(actor)
    kept = {(int(r), int(c)) for r, c in zip(*np.nonzero(after.free), strict=True)}
    here = after.cell_of(actor.memory.pose.x, actor.memory.pose.z)
    assert kept - {here} and bumped not in kept
    for row, column in kept - {here}:
        x, z = after.centre(row, column)
        assert before[row, column] and floor_distance(x, z, container) <= DOOR_M


def test_where_the_map_shows_no_way_walls_one_cell_thick_are_tried_but_not_a_cell_bumped_into(teach: DomainSpec) -> None:
    from danli_plan.navigation import OccupancyGrid

    free = np.ones((5, 7), dtype=bool)
    free[:, 3] = False  # a wall one cell thick across the room (noisy depth can block a line of cells)
    free[:, 5:] = False  # and a thick one
    navigator = Navigator(teach.ontology)
    navigator.bumped.add((0, 3))
    opened = navigator._opened(OccupancyGrid(free, (0.0, 0.0), 0.25))
    assert opened.free[1:, 3].all() and not opened.free[0, 3], "the thin wall opens, except where the agent bumped"
    assert not opened.free[:, 5:].any(), "a wall two cells thick stays"
    assert opened.free[:, :3].all() and opened.free[:, 4].all()


def test_with_frames_a_step_closer_goes_nearer_than_where_the_interaction_failed(teach: DomainSpec, monkeypatch) -> None:
    """A thing low in a cabinet is never within CLOSE_M (1 m) of a camera 1.5 m up: the step closer after an
    interaction failed `too far` goes to a viewpoint nearer than where the agent stood, not back to the same one
    (the thing here is made up: no frame shows it, so facing it is taken as done)."""
    from danli_plan.agent.navigator import CLOSER_M
    from danli_plan.detection import look_alikes
    from danli_plan.navigation import box_distance
    from danli_plan.sim.detector import SimDetector
    from grounding.grounder import GroundingSettings
    from grounding.perception import GroundedPerception

    perception = GroundedPerception(SimDetector(), teach.ontology, GroundingSettings(look_alikes=look_alikes(teach.folder)))
    actor = Actor(kitchen_sim(frame_size=(96, 96)), perception, Limits(), Trace())
    actor.start()
    navigator = Navigator(teach.ontology)
    navigator.look_around(actor)
    monkeypatch.setattr(navigator, "face", lambda actor, instance, elsewhere=True: True)
    pose = actor.memory.pose
    low = Instance("Candle_9", "Candle", centroid=(pose.x, 0.1, pose.z + 0.675), size=(0.05, 0.1, 0.05))
    actor.memory.observe(low, actor.steps)
    camera = actor.observation.camera
    before = box_distance(pose.x, pose.z, low, camera)
    assert 1.0 < before <= 1.5
    navigator.step_closer(actor, low.id)
    after = actor.memory.pose
    assert navigator.near[low.id] == pytest.approx(before - CLOSER_M)
    assert box_distance(after.x, after.z, low, camera) <= before - CLOSER_M
