"""The search for an object the plan has not seen: a closer look at instances of the class whose states are
unseen, receptacles the class may be placed in opened first (a near one before a far one of the same size,
those the dialog named for the class before the rest), a known instance whose states changed found."""

from __future__ import annotations

import random
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from types import SimpleNamespace
from typing import Any

from danli_plan.agent.landmarks import Landmarks, whereabouts
from danli_plan.agent.location_prior import LocationPrior
from danli_plan.agent.memory import WorldMemory
from danli_plan.agent.search import explore, search
from danli_plan.environment import Action
from danli_plan.world import Instance
from tests.helpers.frame_stubs import NoFrames


@dataclass
class Scripted:
    """An actor and its motion in one: every skill costs a step and is recorded; `on` reacts to a skill
    (`goto X`, `face X`, `Open X`) by changing what the agent's memory holds."""

    memory: WorldMemory = field(default_factory=WorldMemory)
    perception: Any = None
    steps: int = 0
    done: list[str] = field(default_factory=list)
    on: dict[str, Callable[[WorldMemory], None]] = field(default_factory=dict)

    def _did(self, what: str) -> None:
        self.steps += 1
        self.done.append(what)
        if what in self.on:
            self.on[what](self.memory)

    fails: set[str] = field(default_factory=set)
    """Actions (`Open X`) that fail the first time."""

    def act(self, action: Action, about: str | None = None) -> Any:
        what = f"{action.name} {about}"
        self._did(what)
        if what in self.fails:
            self.fails.discard(what)
            return SimpleNamespace(success=False)
        return SimpleNamespace(success=True)

    def step_closer(self, actor: Any, target: str, elsewhere: bool = True) -> None:
        self._did(f"closer {target}" if elsewhere else f"closer {target} here")

    unreachable: set[str] = field(default_factory=set)
    """Ids Goto fails to reach the first time."""

    def goto(self, actor: Any, instance: Instance, until: Callable[[], bool] | None = None) -> str | None:
        self._did(f"goto {instance.id}")
        if until is not None and until():
            return None  # stopped on the way
        if instance.id in self.unreachable:
            self.unreachable.discard(instance.id)
            return "no_path"
        return None

    def face(self, actor: Any, instance: Instance, elsewhere: bool = True) -> bool:
        self._did(f"face {instance.id}")
        return True

    def click(self, actor: Any, name: str, target: str) -> Action:
        return Action(name)

    def look_around(self, actor: Any) -> None:
        self._did("look around")


def closed(ident: str, size: tuple[float, float, float], x: float) -> Instance:
    return Instance(ident, ident.split("_")[0], states={"isOpen": False}, centroid=(x, 0.5, 0.0), size=size)


def run(scripted: Scripted, cls: str, known: dict[str, dict[str, bool]], teach: Any, landmarks: Landmarks | None = None) -> str | None:
    return search(scripted, scripted, frozenset({cls}), known, landmarks or {}, random.Random(0), teach)  # type: ignore[arg-type]


def opened(scripted: Scripted) -> list[str]:
    return [d.removeprefix("Open ") for d in scripted.done if d.startswith("Open")]


def test_only_receptacles_the_class_may_be_placed_in_are_opened(teach) -> None:
    scripted = Scripted()
    scripted.memory.observe(closed("Cabinet_0", (1.0, 1.0, 1.0), 1.0), 0)  # larger, but no place for a potato
    scripted.memory.observe(closed("Fridge_0", (0.5, 0.5, 0.5), 3.0), 0)
    potato = Instance("Potato_0", "Potato", states={"isCooked": False, "isSliced": False}, centroid=(3.0, 0.5, 0.0), size=(0.1,) * 3)
    scripted.on["Open Fridge_0"] = lambda memory: memory.observe(potato, 1)
    known = {i: dict(v.states) for i, v in scripted.memory.instances.items()}
    assert run(scripted, "Potato", known, teach) == "Potato_0"
    assert [d for d in scripted.done if d.startswith("Open")] == ["Open Fridge_0"]


def test_a_known_instance_whose_states_were_unseen_is_looked_at_closer_and_found(teach) -> None:
    scripted = Scripted()
    scripted.memory.observe(closed("Cabinet_0", (1.0, 1.0, 1.0), 1.0), 0)
    far = Instance("Mug_0", "Mug", states={}, centroid=(4.0, 0.9, 0.0), size=(0.1,) * 3)  # too small for states
    scripted.memory.observe(far, 0)
    scripted.on["face Mug_0"] = lambda memory: memory.observe(
        Instance("Mug_0", "Mug", states={"isDirty": True, "isFilledWithLiquid": False}, centroid=far.centroid, size=far.size), 2)
    known = {i: dict(v.states) for i, v in scripted.memory.instances.items()}
    assert run(scripted, "Mug", known, teach) == "Mug_0"
    assert scripted.done == ["goto Mug_0", "face Mug_0"]


def test_a_state_seen_false_that_the_plan_assumed_false_is_no_news(teach) -> None:
    scripted = Scripted()
    far = Instance("Mug_0", "Mug", states={}, centroid=(4.0, 0.9, 0.0), size=(0.1,) * 3)
    scripted.memory.observe(far, 0)
    scripted.memory.observe(closed("Cabinet_0", (1.0, 1.0, 1.0), 1.0), 0)
    scripted.on["face Mug_0"] = lambda memory: memory.observe(
        Instance("Mug_0", "Mug", states={"isDirty": False, "isFilledWithLiquid": False}, centroid=far.centroid, size=far.size), 2)
    known = {i: dict(v.states) for i, v in scripted.memory.instances.items()}
    assert run(scripted, "Mug", known, teach) is None
    assert scripted.done[:5] == ["goto Mug_0", "face Mug_0", "goto Cabinet_0", "face Cabinet_0", "Open Cabinet_0"]


def test_known_instances_whose_states_stay_the_same_are_not_found(teach) -> None:
    scripted = Scripted()
    mug = Instance("Mug_0", "Mug", states={"isDirty": False, "isFilledWithLiquid": False}, centroid=(4.0, 0.9, 0.0), size=(0.1,) * 3)
    scripted.memory.observe(mug, 0)
    scripted.memory.observe(closed("Cabinet_0", (1.0, 1.0, 1.0), 1.0), 0)
    known = {i: dict(v.states) for i, v in scripted.memory.instances.items()}
    assert run(scripted, "Mug", known, teach) is None
    assert scripted.done[:3] == ["goto Cabinet_0", "face Cabinet_0", "Open Cabinet_0"]


def test_what_is_seen_on_the_way_to_a_container_ends_the_walk_and_the_search(teach) -> None:
    scripted = Scripted()
    scripted.memory.observe(closed("Cabinet_0", (1.0, 1.0, 1.0), 1.0), 0)
    mug = Instance("Mug_0", "Mug", states={"isDirty": True, "isFilledWithLiquid": False}, centroid=(0.5, 0.9, 0.0), size=(0.1,) * 3)
    scripted.on["goto Cabinet_0"] = lambda memory: memory.observe(mug, 1)
    assert run(scripted, "Mug", {"Cabinet_0": {"isOpen": False}}, teach) == "Mug_0"
    assert scripted.done == ["goto Cabinet_0"]


def test_a_near_container_is_opened_before_a_far_one_of_the_same_size(teach) -> None:
    scripted = Scripted()
    for ident, x in (("Cabinet_0", 6.0), ("Cabinet_1", 1.0), ("Cabinet_2", 3.0)):
        scripted.memory.observe(closed(ident, (0.5, 0.5, 0.5), x), 0)
    known = {i: dict(v.states) for i, v in scripted.memory.instances.items()}
    assert run(scripted, "Mug", known, teach) is None
    assert opened(scripted) == ["Cabinet_1", "Cabinet_2", "Cabinet_0"]


def test_the_receptacles_the_dialog_named_for_the_class_come_first_nearest_the_place_named_after_them(teach) -> None:
    scripted = Scripted()
    for ident, x in (("Cabinet_0", 1.0), ("Cabinet_1", 5.0), ("Drawer_0", 0.5)):
        scripted.memory.observe(closed(ident, (0.5, 0.5, 0.5), x), 0)
    scripted.memory.observe(closed("Fridge_0", (0.8, 1.8, 0.8), 6.0), 0)
    mug = Instance("Mug_0", "Mug", states={"isDirty": False, "isFilledWithLiquid": False}, centroid=(5.0, 0.5, 0.0), size=(0.1,) * 3)
    scripted.on["Open Cabinet_1"] = lambda memory: memory.observe(mug, 1)
    known = {i: dict(v.states) for i, v in scripted.memory.instances.items()}
    landmarks = whereabouts({"Mug": ("Cabinet", "Fridge"), "Knife": ("Drawer",)})
    assert run(scripted, "Mug", known, teach, landmarks) == "Mug_0"
    assert opened(scripted) == ["Cabinet_1"]


def test_the_prior_sends_the_search_for_a_plate_to_the_cabinet_before_the_larger_fridge(teach) -> None:
    def kitchen() -> Scripted:
        scripted = Scripted()
        scripted.memory.observe(closed("Fridge_0", (0.8, 1.8, 0.8), 2.0), 0)
        scripted.memory.observe(closed("Cabinet_0", (0.5, 0.6, 0.5), 3.0), 0)
        return scripted
    scripted = kitchen()
    known = {i: dict(v.states) for i, v in scripted.memory.instances.items()}
    assert run(scripted, "Plate", known, teach) is None
    assert opened(scripted) == ["Fridge_0", "Cabinet_0"]  # without a prior: volume per action
    scripted = kitchen()
    assert run(scripted, "Plate", known, teach, whereabouts({}, LocationPrior({"Plate": {"Cabinet": 9, "Fridge": 1}}))) is None
    assert opened(scripted) == ["Cabinet_0", "Fridge_0"]


def test_the_prior_of_a_class_is_shared_among_its_containers_by_volume(teach) -> None:
    prior = LocationPrior({"Book": {"Drawer": 6, "Cabinet": 4}}, smoothing=0)
    scripted = Scripted()
    for ident in ("Drawer_0", "Drawer_1", "Drawer_2", "Cabinet_0"):
        scripted.memory.observe(closed(ident, (0.5, 0.2, 0.5), 2.0), 0)
    known = {i: dict(v.states) for i, v in scripted.memory.instances.items()}
    assert run(scripted, "Book", known, teach, whereabouts({}, prior)) is None
    assert opened(scripted)[0] == "Cabinet_0"  # 0.4 in the one cabinet, 0.2 in each drawer


def test_the_slices_of_the_whole_searched_for_are_found_too(teach) -> None:
    scripted = Scripted()
    scripted.memory.observe(closed("Fridge_0", (0.8, 1.8, 0.8), 2.0), 0)
    piece = Instance("PotatoSliced_0", "PotatoSliced", states={"isCooked": False}, centroid=(2.0, 0.5, 0.0), size=(0.05,) * 3)
    scripted.on["Open Fridge_0"] = lambda memory: memory.observe(piece, 1)
    known = {i: dict(v.states) for i, v in scripted.memory.instances.items()}
    assert run(scripted, "Potato", known, teach) == "PotatoSliced_0"  # the potato to slice was sliced already


def test_a_search_for_furniture_opens_nothing_and_explores(teach) -> None:
    scripted = Scripted()
    scripted.memory.observe(closed("Cabinet_0", (0.5, 0.6, 0.5), 1.0), 0)
    scripted.memory.observe(Instance("CounterTop_0", "CounterTop", centroid=(4.0, 0.9, 0.0), size=(2.0, 0.05, 0.6)), 0)
    known = {i: dict(v.states) for i, v in scripted.memory.instances.items()}
    assert run(scripted, "DiningTable", known, teach) is None
    assert opened(scripted) == [] and "goto CounterTop_0" in scripted.done


def test_a_container_that_does_not_open_from_where_the_agent_stands_is_opened_from_a_step_closer(teach) -> None:
    scripted = Scripted(fails={"Open Fridge_0"})
    scripted.memory.observe(closed("Fridge_0", (0.5, 0.5, 0.5), 3.0), 0)
    potato = Instance("Potato_0", "Potato", states={"isCooked": False, "isSliced": False}, centroid=(3.0, 0.5, 0.0), size=(0.1,) * 3)
    scripted.on["Open Fridge_0"] = lambda memory: memory.observe(potato, 1) if "closer Fridge_0" in scripted.done else None
    known = {i: dict(v.states) for i, v in scripted.memory.instances.items()}
    assert run(scripted, "Potato", known, teach) == "Potato_0"
    assert scripted.done[-3:] == ["Open Fridge_0", "closer Fridge_0", "Open Fridge_0"]


def test_exploring_walks_to_a_far_known_instance_and_looks_around_there(teach) -> None:
    scripted = Scripted()
    assert explore(scripted, scripted, random.Random(0)) is None and scripted.done == ["look around"]  # type: ignore[arg-type]
    scripted.memory.observe(closed("Fridge_0", (0.5, 0.5, 0.5), 3.0), 0)
    assert explore(scripted, scripted, random.Random(0), {"Fridge_0"}) is None  # type: ignore[arg-type]
    assert explore(scripted, scripted, random.Random(0)) == "Fridge_0"  # type: ignore[arg-type]
    assert scripted.done[-2:] == ["goto Fridge_0", "look around"]


def test_a_container_the_agent_could_not_reach_is_tried_again_after_exploring(teach) -> None:
    scripted = Scripted(unreachable={"Fridge_0"})
    scripted.memory.observe(closed("Fridge_0", (0.5, 0.5, 0.5), 3.0), 0)
    scripted.memory.observe(Instance("Chair_0", "Chair", centroid=(6.0, 0.5, 0.0), size=(0.5,) * 3), 0)
    potato = Instance("Potato_0", "Potato", states={"isCooked": False, "isSliced": False}, centroid=(3.0, 0.5, 0.0), size=(0.1,) * 3)
    scripted.on["Open Fridge_0"] = lambda memory: memory.observe(potato, 1)
    known = {i: dict(v.states) for i, v in scripted.memory.instances.items()}
    assert run(scripted, "Potato", known, teach) == "Potato_0"
    assert scripted.done[0] == "goto Fridge_0" and "look around" in scripted.done[1:scripted.done.index("Open Fridge_0")]


def test_a_container_whose_state_no_frame_estimated_is_opened_like_a_closed_one(teach) -> None:
    scripted = Scripted()
    scripted.memory.observe(Instance("Drawer_0", "Drawer", states={}, centroid=(1.0, 0.7, 0.0), size=(0.1, 0.1, 0.4)), 0)  # edge-on
    known = {i: dict(v.states) for i, v in scripted.memory.instances.items()}
    assert run(scripted, "Fork", known, teach) is None
    assert opened(scripted) == ["Drawer_0"]


def test_a_named_container_the_walk_shows_closed_is_opened(teach) -> None:
    scripted = Scripted()
    far = Instance("Cabinet_0", "Cabinet", states={}, centroid=(4.0, 0.4, 0.0), size=(0.5, 0.6, 0.5))
    scripted.memory.observe(far, 0)
    scripted.on["goto Cabinet_0"] = lambda memory: memory.observe(closed("Cabinet_0", (0.5, 0.6, 0.5), 4.0), 1)
    mug = Instance("Mug_0", "Mug", states={"isDirty": False, "isFilledWithLiquid": False}, centroid=(4.0, 0.2, 0.0), size=(0.1,) * 3)
    scripted.on["Open Cabinet_0"] = lambda memory: memory.observe(mug, 2)
    known = {i: dict(v.states) for i, v in scripted.memory.instances.items()}
    assert run(scripted, "Mug", known, teach, whereabouts({"Mug": ("Cabinet",)})) == "Mug_0"
    assert scripted.done[:3] == ["goto Cabinet_0", "face Cabinet_0", "Open Cabinet_0"]


@dataclass
class Frames(NoFrames):
    """A perception from frames as far as the search asks (only whether there is one)."""

    def update(self, memory: WorldMemory, observation: Any, step: int) -> list[str]:
        return []


def test_with_frames_a_low_container_opened_from_afar_is_looked_into_from_a_step_closer(teach) -> None:
    def searched(perception: Any, x: float, y: float = 0.5) -> list[str]:
        scripted = Scripted(perception=perception)
        cabinet = closed("Cabinet_0", (0.5, 0.6, 0.5), x)
        scripted.memory.observe(replace(cabinet, centroid=(x, y, 0.0)), 0)  # the agent stands at the origin
        known = {i: dict(v.states) for i, v in scripted.memory.instances.items()}
        assert run(scripted, "Plate", known, teach) is None
        return scripted.done
    closer = "closer Cabinet_0 here"  # faced from the nearer viewpoint only: the container was faced and opened already
    assert searched(Frames(), 2.0)[:4] == ["goto Cabinet_0", "face Cabinet_0", "Open Cabinet_0", closer]
    assert closer not in searched(Frames(), 1.0)  # within a metre of its box already
    assert closer not in searched(None, 2.0)  # the simulator's list shows what is inside from anywhere
    assert closer not in searched(Frames(), 2.0, 1.85)  # on the wall: its inside shows better from afar



def test_an_open_container_nobody_looked_into_is_walked_up_to_and_looked_into_without_opening(teach) -> None:
    scripted = Scripted()
    drawer = Instance("Drawer_0", "Drawer", states={"isOpen": True}, centroid=(3.0, 0.7, 0.0), size=(0.4, 0.15, 0.4))
    scripted.memory.observe(drawer, 0)  # open from the start: its inside not seen from near
    pencil = Instance("Pencil_0", "Pencil", centroid=(3.0, 0.7, 0.0), size=(0.18, 0.01, 0.01))
    scripted.on["face Drawer_0"] = lambda memory: memory.observe(pencil, 1)
    known = {i: dict(v.states) for i, v in scripted.memory.instances.items()}
    assert run(scripted, "Pencil", known, teach) == "Pencil_0"
    assert scripted.done == ["goto Drawer_0", "face Drawer_0"] and scripted.memory.looked_into == {"Drawer_0"}


def test_an_open_container_the_agent_opened_or_a_search_looked_into_is_not_gone_to_again(teach) -> None:
    def gone_to(memory: WorldMemory) -> list[str]:
        scripted = Scripted(memory=memory)
        known = {i: dict(v.states) for i, v in memory.instances.items()}
        assert run(scripted, "Pencil", known, teach) is None
        return [d for d in scripted.done if d.startswith("face Drawer")]  # explored toward, not looked into
    drawer = Instance("Drawer_0", "Drawer", states={"isOpen": True}, centroid=(3.0, 0.7, 0.0), size=(0.4, 0.15, 0.4))
    opened_by_agent, looked_into = WorldMemory(), WorldMemory()
    for memory in (opened_by_agent, looked_into):
        memory.observe(drawer, 0)
    opened_by_agent.set_state("Drawer_0", "isOpen", True)
    looked_into.looked_into.add("Drawer_0")
    assert gone_to(opened_by_agent) == [] and gone_to(looked_into) == []


def test_a_container_faced_from_near_whose_open_fails_is_not_gone_to_again_once_seen_open(teach) -> None:
    scripted = Scripted()
    drawer = closed("Drawer_0", (0.4, 0.15, 0.4), 2.0)
    scripted.memory.observe(drawer, 0)

    def already_open(memory: WorldMemory) -> None:  # the Open fails: the frames show the drawer open already
        scripted.fails.add("Open Drawer_0")
        memory.observe(replace(drawer, states={"isOpen": True}), scripted.steps)
    scripted.fails.add("Open Drawer_0")
    scripted.on["closer Drawer_0"] = already_open
    known = {i: dict(v.states) for i, v in scripted.memory.instances.items()}
    assert run(scripted, "Pencil", known, teach) is None
    assert scripted.done.count("face Drawer_0") == 1 and scripted.memory.looked_into == {"Drawer_0"}


def test_a_container_fragment_of_a_few_centimetres_is_no_place_to_look_into(teach) -> None:
    scripted = Scripted()
    scripted.memory.observe(closed("Drawer_0", (0.02, 0.04, 0.14), 1.0), 0)  # a drawer's edge seen from afar
    scripted.memory.observe(closed("Drawer_1", (0.09, 0.15, 0.31), 3.0), 0)  # a drawer seen edge-on
    known = {i: dict(v.states) for i, v in scripted.memory.instances.items()}
    assert run(scripted, "Pencil", known, teach) is None
    assert opened(scripted) == ["Drawer_1"]


def test_an_open_that_fails_on_a_container_its_frame_shows_open_is_not_tried_again_from_closer(teach) -> None:
    drawer = closed("Drawer_0", (0.4, 0.15, 0.4), 2.0)
    scripted = Scripted(fails={"Open Drawer_0"})
    scripted.memory.observe(drawer, 0)  # seen closed from afar: open already
    scripted.on["Open Drawer_0"] = lambda memory: memory.observe(replace(drawer, states={"isOpen": True}), 1)
    known = {i: dict(v.states) for i, v in scripted.memory.instances.items()}
    assert run(scripted, "Pencil", known, teach) is None
    assert opened(scripted) == ["Drawer_0"] and "closer Drawer_0" not in scripted.done
