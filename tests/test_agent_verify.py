"""Verify before acting (danli_plan.agent.verify): thin class votes, fresh frames from where the agent stands, and
the executor's looks before it commits to an instance, with a perception from frames only."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

from danli_plan.agent.actor import Actor, Limits, Trace
from danli_plan.agent.environments import FRAME_SIZE
from danli_plan.agent.executor import EpisodeRun, Executor
from danli_plan.agent.memory import WorldMemory
from danli_plan.agent.navigator import Navigator
from danli_plan.agent.perception import OraclePerception
from danli_plan.agent.plan_source import DanliPlanner
from danli_plan.agent.verify import Doubts, class_is_thin, look_again, reclassed, resolved
from danli_plan.detection import Detection, largest_extents, look_alike_classes, look_alikes
from danli_plan.environment import Action, Observation
from danli_plan.sim.detector import SimDetector
from danli_plan.sim.detector_noise import DetectorNoise
from danli_plan.sim.simulator import Simulator
from danli_plan.subgoal import Subgoal
from danli_plan.world import Instance
from grounding.grounder import GroundingSettings
from grounding.perception import GroundedPerception
from tests.helpers.sim_worlds import item, kitchen_items, kitchen_scene, kitchen_sim


def test_a_class_is_thin_until_it_leads_each_look_alike_by_two_frames() -> None:
    alike = look_alike_classes((("Bowl", "Pot"), ("Cup", "Mug")))
    assert alike == {"Bowl": frozenset({"Pot"}), "Pot": frozenset({"Bowl"}), "Cup": frozenset({"Mug"}), "Mug": frozenset({"Cup"})}
    assert class_is_thin({"Pot": 1}, "Pot", alike["Pot"]), "a first sighting"
    assert class_is_thin({"Pot": 2, "Bowl": 1}, "Pot", alike["Pot"])
    assert not class_is_thin({"Pot": 2}, "Pot", alike["Pot"])
    assert not class_is_thin({"Pot": 4, "Bowl": 2}, "Pot", alike["Pot"])
    assert not class_is_thin({"Apple": 1}, "Apple", frozenset()), "a class without look-alikes is never in doubt"


def test_fresh_frames_are_looks_down_and_back_up_until_done_and_the_camera_ends_where_it_started() -> None:
    actor = Actor(kitchen_sim(), OraclePerception(), Limits(), Trace())
    actor.start()
    start = actor.memory.pose.pitch
    assert look_again(actor, lambda looks: looks >= 3) == 4
    assert [e["action"] for e in actor.trace.events if e["event"] == "action"] == ["Look Down", "Look Up"] * 2
    assert actor.memory.pose.pitch == start
    assert actor.observation is not None
    while actor.memory.pose.pitch < actor.observation.camera.pitch_limits[1]:
        actor.act(Action("Look Down"))
    lowest = len(actor.trace.events)
    assert look_again(actor, lambda looks: False, frames=1) == 2, "an odd look is followed by the look back"
    assert [e["action"] for e in actor.trace.events[lowest:] if e["event"] == "action"] == ["Look Up", "Look Down"], "at the lower limit"


class Votes:
    """Class evidence as a perception from frames gives it."""

    def __init__(self, votes: dict[str, dict[str, int]]) -> None:
        self.votes = votes

    def update(self, memory: WorldMemory, observation: Observation, step: int) -> list[str]:
        return []

    def class_votes(self, ident: str) -> dict[str, int]:
        return self.votes.get(ident, {})

    def look_alike_classes(self) -> dict[str, frozenset[str]]:
        return {}


def test_doubts_are_resolved_when_the_state_is_known_or_the_frames_from_here_report_no_state() -> None:
    memory = WorldMemory()
    memory.observe(Instance("Plate_0", "Plate", states={"isDirty": False}, confidence={"isDirty": 0.8}), 1)
    perception = Votes({"Plate_0": {"Plate": 5}})
    alike = look_alike_classes((("Plate", "Pan"),))
    doubt = Doubts("Plate_0", "Plate", frozenset({"isDirty"}), False, {"isDirty": 0.8})
    assert not resolved(perception, memory, doubt, alike, looks=1)
    assert resolved(perception, memory, doubt, alike, looks=2), "two frames from here said nothing of the state"
    memory.observe(Instance("Plate_0", "Plate", states={"isDirty": False}, confidence={"isDirty": 0.96}), 2)
    assert resolved(perception, memory, doubt, alike, looks=1), "known as a goal's states are"
    thin = Doubts("Plate_0", "Plate", frozenset(), True)
    assert resolved(Votes({"Plate_0": {"Plate": 3, "Pan": 1}}), memory, thin, alike)
    assert not resolved(Votes({"Plate_0": {"Plate": 2, "Pan": 1}}), memory, thin, alike)
    del memory.instances["Plate_0"]
    assert resolved(perception, memory, thin, alike), "re-classed under a new id: the plan is made again"


class Reclassing(Votes):
    """A pan seen once as a pan and once as a plate; from the third frame on the grounding re-classes it a plate."""

    def __init__(self) -> None:
        super().__init__({"Pan_0": {"Pan": 1, "Plate": 1}, "Apple_0": {"Apple": 1}})
        self.frames = 0

    def update(self, memory: WorldMemory, observation: Observation, step: int) -> list[str]:
        self.frames += 1
        if self.frames >= 3 and "Pan_0" in memory.instances:
            memory.forget("Pan_0")
            memory.observe(Instance("Plate_1", "Plate"), step)
        return []

    def look_alike_classes(self) -> dict[str, frozenset[str]]:
        return look_alike_classes((("Pan", "Plate"),))


def test_a_subgoal_achieved_on_an_instance_whose_class_is_thin_waits_for_fresh_frames_of_it() -> None:
    perception = Reclassing()
    actor = Actor(kitchen_sim(), perception, Limits(), Trace())
    actor.start()
    actor.memory.observe(Instance("Pan_0", "Pan"), 1)
    actor.memory.observe(Instance("Apple_0", "Apple"), 1)
    verified: set[str] = set()
    assert reclassed(actor, frozenset({"Pan_0", "Apple_0"}), perception.look_alike_classes(), verified)
    assert verified == {"Pan_0"}, "an apple has no look-alike: its class is never thin"
    assert [e["target"] for e in actor.trace.events if e["event"] == "verify"] == ["Pan_0"]
    looks = len(actor.trace.events)
    assert not reclassed(actor, frozenset({"Apple_0"}), perception.look_alike_classes(), verified)
    assert len(actor.trace.events) == looks, "nothing thin: no fresh frames"


def _frames(detector: SimDetector, teach: Any) -> GroundedPerception:
    settings = GroundingSettings(look_alikes=look_alikes(teach.folder), largest_extent=largest_extents(teach.folder))
    return GroundedPerception(detector, teach.ontology, settings)


def _run(teach: Any, items: list[dict[str, Any]], subgoal: Subgoal, detector: SimDetector) -> tuple[EpisodeRun, Simulator]:
    sim = Simulator(kitchen_scene(items), frame_size=FRAME_SIZE)
    executor = Executor(sim, teach, DanliPlanner(teach), _frames(detector, teach), Navigator(teach.ontology))
    return executor.run((subgoal,)), sim


def _events(run: EpisodeRun, kind: str) -> list[dict[str, Any]]:
    return [e for e in run.trace.events if e["event"] == kind]


class StatesLookingDown(SimDetector):
    """States only in frames looking down 60 degrees (from the agent's usual pitch a plate's mask is too small for
    the state estimator), from an estimator right 95% of the time (one frame makes a goal's state known)."""

    def state_accuracy(self, state: str) -> float:
        return 0.95

    def detect(self, observation: Observation) -> list[Detection]:
        found = super().detect(observation)
        return found if observation.pose.pitch >= 60 else [replace(d, states={}) for d in found]


def test_a_plate_the_plan_would_rinse_is_looked_at_before_it_is_picked_up_and_left_where_it_is(teach) -> None:
    """The clean plate the apple slices go on shows no state from where the agent walks up to it, so the plan rinses
    it; before picking it up the agent looks again, sees it clean, and plans again without the rinse."""
    items = [item("Plate_0", (2.9, 0.91, 0.45), (0.25, 0.03, 0.25), "CounterTop_0", isDirty=False) if i["id"] == "Plate_0"
             else i for i in kitchen_items()]
    run, sim = _run(teach, items, Subgoal("AppleSliced", "parentReceptacles", "Plate"), StatesLookingDown(DetectorNoise()))
    plans = [e["steps"] for e in _events(run, "plan")]
    assert "(Place Plate_0 SinkBasin_0)" in plans[0]
    assert [(e["target"], e["states"]) for e in _events(run, "verify")] == [("Plate_0", ["isDirty"])]
    assert [e["target"] for e in _events(run, "verified")] == ["Plate_0"]
    assert "(Place Plate_0 SinkBasin_0)" not in [e["step"] for e in _events(run, "execute")]
    assert run.outcomes[0].achieved and sim.world().by_id["Plate_0"].parents == ("CounterTop_0",)


class FirstSightingAsPot(SimDetector):
    """No noise, but the bowl's first detection reports a pot (a confused first sighting)."""

    def __init__(self) -> None:
        super().__init__(DetectorNoise())
        self.confused = False

    def detect(self, observation: Observation) -> list[Detection]:
        found = super().detect(observation)
        if self.confused or "Bowl_0" not in self.truth:
            return found
        self.confused = True
        return [replace(d, class_name="Pot") if t == "Bowl_0" else d for d, t in zip(found, self.truth, strict=True)]


def test_a_bowl_seen_once_as_a_pot_is_looked_at_before_the_search_for_a_bowl(teach) -> None:
    items = [*kitchen_items(), item("Bowl_0", (0.9, 0.93, 0.45), (0.15, 0.07, 0.15), "CounterTop_0", isDirty=True)]
    run, sim = _run(teach, items, Subgoal("Bowl", "isPickedUp"), FirstSightingAsPot())
    assert _events(run, "plan")[0]["steps"][0] == "(Search start Bowl_dummy)", "the table has no bowl: a pot instead"
    looked = [e["target"] for e in _events(run, "verify")]
    assert len(looked) == 1 and looked[0].startswith("Pot_")
    assert [e["instance"] for e in _events(run, "found")] == ["Bowl_0"]
    assert run.outcomes[0].achieved and sim.world().agent.holding == "Bowl_0"
    assert not [e for e in _events(run, "action") if e["action"] == "Open"], "found without searching a container"


def test_the_oracle_never_verifies(teach) -> None:
    items = [item("Plate_0", (2.9, 0.91, 0.45), (0.25, 0.03, 0.25), "CounterTop_0", isDirty=False) if i["id"] == "Plate_0"
             else i for i in kitchen_items()]
    sim = Simulator(kitchen_scene(items), frame_size=FRAME_SIZE)
    executor = Executor(sim, teach, DanliPlanner(teach), OraclePerception(), Navigator(teach.ontology))
    assert executor.alike is None
    run = executor.run((Subgoal("AppleSliced", "parentReceptacles", "Plate"),))
    assert run.outcomes[0].achieved and not _events(run, "verify")
    assert "Look Up" not in [e["action"] for e in _events(run, "action")]


def test_a_lone_bowl_the_plan_would_rinse_is_looked_at_first(teach) -> None:
    """The only bowl the table holds shows no state from where the agent walks up to it; it can be picked up, so
    another may lie elsewhere: the agent looks before it takes it to the sink, sees it clean and leaves it."""
    items = [*kitchen_items(), item("Bowl_0", (2.9, 0.93, 0.45), (0.15, 0.07, 0.15), "CounterTop_0", isDirty=False)]
    run, sim = _run(teach, items, Subgoal("Bowl", "isClean"), StatesLookingDown(DetectorNoise()))
    assert "(Place Bowl_0 SinkBasin_0)" in _events(run, "plan")[0]["steps"]
    assert [(e["target"], e["states"]) for e in _events(run, "verify")][:1] == [("Bowl_0", ["isDirty"])]
    assert "(Place Bowl_0 SinkBasin_0)" not in [e["step"] for e in _events(run, "execute")]
    assert not run.outcomes[0].achieved and sim.world().by_id["Bowl_0"].parents == ("CounterTop_0",)
