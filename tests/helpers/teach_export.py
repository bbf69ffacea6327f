"""The exported-episode fixture of the TEACh export tests: a kitchen mid-task, an episode on it, and world
states compared as the round trip should keep them."""

from __future__ import annotations

from typing import Any

from danli_plan.domain import DomainSpec
from danli_plan.episode import ActionRecord, Episode
from danli_plan.floor_plan import rectangle
from danli_plan.subgoal import Subgoal
from danli_plan.tasks.families import Task
from danli_plan.world import WorldState
from danli_plan.world_io import world_to_dict
from tests.helpers.worlds import obj, world


def export_kitchen(teach: DomainSpec) -> WorldState:
    """A kitchen mid-task: a plate of toast begun, the knife in hand."""
    return world(
        teach,
        obj("CounterTop_0", (1.0, 1.0)),
        obj("Cabinet_0", (2.0, 1.0), isOpen=False),
        obj("Mug_0", (2.0, 1.0), ("Cabinet_0",), isDirty=True),
        obj("Plate_0", (1.2, 1.0), ("CounterTop_0",), isDirty=False),
        obj("Bread_0", (1.4, 1.0), ("CounterTop_0",), isSliced=True),
        obj("BreadSliced_from_Bread_0_1", (1.4, 1.1), ("Plate_0",), isCooked=True),
        obj("Knife_0", (1.5, 1.0)),
        holding="Knife_0", position=(1.0, 2.0),
    )


def plate_of_toast_episode(teach: DomainSpec, start: WorldState, initial: WorldState | None = None) -> Episode:
    """A Plate Of Toast episode on `start`, with a driver history (and its world before it, when given)."""
    return Episode(
        instance_id="seen_0001", game_id="seen_0_0001", split="seen", seed=0, task=Task("Plate Of Toast"),
        floor_plan=rectangle(0.0, 0.0, 3.0, 3.0), world=start,
        dialog_history=(("Commander", "make a plate of toast"),),
        driver_action_history=(ActionRecord("Pickup", "Knife_0", 0.5, 0.5), ActionRecord("Slice", "Bread_0", 0.5, 0.6)),
        completed_subgoals=(Subgoal("Bread", "isSliced"),), future_subgoals=(Subgoal("Plate", "isClean"),),
        extras={"initial_world": world_to_dict(initial)} if initial is not None else {},
    )


def assert_same_world(a: WorldState, b: WorldState) -> None:
    """Equal as world states: ids, classes, the states that hold, parents, places, sizes and the agent."""
    def view(w: WorldState) -> dict[str, tuple[Any, ...]]:
        return {i.id: (i.class_name, {k for k, v in i.states.items() if v}, i.parents, i.centroid, i.size) for i in w.instances}
    assert view(a) == view(b)
    assert (a.agent.position, a.agent.heading, a.agent.holding) == (b.agent.position, b.agent.heading, b.agent.holding)
