"""Lines of sight on the agent's own table: fixtures hide what is behind them, containers do not hide their
contents, a sink set into the countertop is seen through the countertop's hole; Goto prefers viewpoints with a
line of sight."""

from __future__ import annotations

from danli_plan.agent.actor import Actor, Limits, Trace
from danli_plan.agent.navigator import Navigator
from danli_plan.agent.perception import OraclePerception
from danli_plan.agent.sight import Sightlines
from danli_plan.camera import Camera
from danli_plan.domain import DomainSpec
from danli_plan.environment import Pose
from danli_plan.world import Instance
from tests.helpers.sim_worlds import item, kitchen_sim

COUNTER = Instance("CounterTop_0", "CounterTop", centroid=(2.0, 0.9, 0.3), size=(4.0, 0.05, 0.6))
DRAWER = Instance("Drawer_0", "Drawer", states={"isOpen": True}, centroid=(1.0, 0.75, 0.35), size=(0.4, 0.15, 0.5))
KNIFE = Instance("Knife_0", "Knife", parents=("Drawer_0",), centroid=(1.0, 0.72, 0.3), size=(0.03, 0.02, 0.3))


def table(*instances: Instance) -> dict[str, Instance]:
    return {i.id: i for i in instances}


def test_the_countertop_hides_a_knife_in_the_drawer_under_it_from_close_above_but_not_from_farther(teach: DomainSpec) -> None:
    sight = Sightlines(table(COUNTER, DRAWER, KNIFE), teach.ontology, Camera(), KNIFE)
    assert not sight.clear(Pose(1.0, 0.875, 180, 60))
    assert sight.clear(Pose(1.0, 2.5, 180, 30))


def test_a_container_does_not_hide_its_contents_and_a_closed_one_hides_what_is_behind_it(teach: DomainSpec) -> None:
    mug = Instance("Mug_0", "Mug", centroid=(1.0, 0.95, 0.2), size=(0.1, 0.1, 0.1))
    cabinet = Instance("Cabinet_0", "Cabinet", states={"isOpen": False}, centroid=(1.0, 0.95, 0.6), size=(0.5, 0.5, 0.3))
    pose = Pose(1.0, 1.5, 180, 0)
    assert not Sightlines(table(mug, cabinet), teach.ontology, Camera(), mug).clear(pose)
    opened = Instance("Cabinet_0", "Cabinet", states={"isOpen": True}, centroid=cabinet.centroid, size=cabinet.size)
    assert Sightlines(table(mug, opened), teach.ontology, Camera(), mug).clear(pose)
    inside = Instance("Mug_0", "Mug", parents=("Cabinet_0",), centroid=(1.0, 0.95, 0.6), size=(0.1, 0.1, 0.1))
    assert Sightlines(table(inside, cabinet), teach.ontology, Camera(), inside).clear(pose)


def test_a_plate_in_the_sink_set_into_the_countertop_is_seen_through_its_hole(teach: DomainSpec) -> None:
    sink = Instance("Sink_0", "Sink", centroid=(2.0, 0.7, 0.3), size=(0.6, 0.45, 0.6))
    basin = Instance("SinkBasin_0", "SinkBasin", parents=("Sink_0",), centroid=(2.0, 0.785, 0.3), size=(0.44, 0.17, 0.5))
    plate = Instance("Plate_0", "Plate", parents=("SinkBasin_0",), centroid=(2.0, 0.735, 0.3), size=(0.25, 0.03, 0.25))
    sight = Sightlines(table(COUNTER, sink, basin, plate), teach.ontology, Camera(), plate)
    assert sight.clear(Pose(2.0, 0.875, 180, 60))
    knife = Instance("Knife_0", "Knife", parents=("Drawer_0",), centroid=(2.9, 0.72, 0.3), size=(0.03, 0.02, 0.3))
    assert not Sightlines(table(COUNTER, sink, basin, DRAWER, knife), teach.ontology, Camera(), knife).clear(Pose(2.9, 0.875, 180, 60))


def test_goto_reaches_a_viewpoint_from_which_the_simulator_shows_the_knife_at_the_back_of_the_open_drawer(teach: DomainSpec) -> None:
    items = [item("CounterTop_0", (2.0, 0.875, 0.3), (4.0, 0.05, 0.6)),
             item("Drawer_0", (1.0, 0.7, 0.648), (0.4, 0.15, 0.58), isOpen=True),  # pulled out from under the counter
             item("Knife_0", (1.0, 0.66, 0.398), (0.03, 0.02, 0.1), "Drawer_0")]
    sim = kitchen_sim(items=items)
    actor = Actor(sim, OraclePerception(), Limits(), Trace())
    actor.start()
    knife = sim.world().by_id["Knife_0"]
    actor.memory.observe(knife, 0)  # seen before, from farther back
    assert not any(sim.visible_from(Pose(1.0, 0.875, h, p), "Knife_0") for h in (90, 180, 270) for p in (0, 30, 60))
    navigator = Navigator(teach.ontology)
    assert navigator.goto(actor, knife) is None
    assert sim.visible_from(sim.pose, "Knife_0")


def test_for_frames_an_open_container_hides_what_is_behind_it_but_not_its_contents(teach: DomainSpec) -> None:
    """Frames show an open microwave's far walls: a potato behind it is hidden from a camera on the other side."""
    potato = Instance("Potato_0", "Potato", centroid=(1.0, 0.95, 0.2), size=(0.1, 0.07, 0.07))
    microwave = Instance("Microwave_0", "Microwave", states={"isOpen": True}, centroid=(1.0, 1.05, 0.6), size=(0.5, 0.3, 0.4))
    pose = Pose(1.0, 1.5, 180, 0)
    assert Sightlines(table(potato, microwave), teach.ontology, Camera(), potato).clear(pose)
    assert not Sightlines(table(potato, microwave), teach.ontology, Camera(), potato, open_blocks=True).clear(pose)
    inside = Instance("Potato_0", "Potato", parents=("Microwave_0",), centroid=(1.0, 1.0, 0.6), size=(0.1, 0.07, 0.07))
    assert Sightlines(table(inside, microwave), teach.ontology, Camera(), inside, open_blocks=True).clear(pose)


def test_a_line_of_sight_asked_again_is_answered_as_at_first_and_a_new_table_answers_anew(teach: DomainSpec) -> None:
    poses = [Pose(1.0, 0.875, 180, 60), Pose(1.0, 2.5, 180, 30), Pose(1.0, 0.875, 180, 60)]
    sight = Sightlines(table(COUNTER, DRAWER, KNIFE), teach.ontology, Camera(), KNIFE)
    assert [sight.clear(p) for p in poses] == [sight._sees(p) for p in poses] == [False, True, False]
    raised = Instance("CounterTop_0", "CounterTop", centroid=(2.0, 2.0, 0.3), size=(4.0, 0.05, 0.6))
    assert Sightlines(table(raised, DRAWER, KNIFE), teach.ontology, Camera(), KNIFE).clear(poses[0])
