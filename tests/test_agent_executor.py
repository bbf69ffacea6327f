"""The executor on scenes built to trigger each recovery strategy: an occupied sink, a mug inside a closed
cabinet, an object that moved, furniture the agent did not see, a target out of reach, a failing planner."""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any

import pytest

from danli_plan.agent.environments import FRAME_SIZE
from danli_plan.agent.executor import AgentConfig, EpisodeRun, Executor
from danli_plan.agent.memory import WorldMemory
from danli_plan.agent.navigator import Navigator
from danli_plan.agent.pap import ProcedurePlanner
from danli_plan.agent.perception import OraclePerception, Perception
from danli_plan.agent.plan_source import DanliPlanner
from danli_plan.environment import Observation
from danli_plan.sim.simulator import Simulator
from danli_plan.subgoal import Subgoal
from danli_plan.world import Instance
from tests.helpers.frame_stubs import NoFrames
from tests.helpers.sim_worlds import COUNTER_Z, item, kitchen_items, kitchen_scene


@dataclass
class Unseen:
    """Perception that never reports some instances (a detector that misses them)."""

    inner: Perception
    hidden: frozenset[str]

    def update(self, memory: WorldMemory, observation: Observation, step: int) -> list[str]:
        return self.inner.update(memory, replace(observation, visible=tuple(i for i in observation.visible if i.id not in self.hidden)), step)


def _items(**changes: Any) -> list[dict[str, Any]]:
    """The tiny kitchen with some instances replaced (a dict) or removed (None)."""
    result = []
    for entry in kitchen_items():
        change = changes.get(entry["id"], entry)
        if change is not None:
            result.append(change)
    return result + [v for k, v in changes.items() if v is not None and k not in {e["id"] for e in kitchen_items()}]


def _run(teach, subgoals: list[Subgoal], items: list[dict[str, Any]] | None = None, planner: Any = None, perception: Any = None,
         reach: float = 1.5, memory: dict[str, Instance] | None = None, config: AgentConfig = AgentConfig()) -> tuple[EpisodeRun, Simulator]:
    scene = kitchen_scene(items)
    sim = Simulator(scene, frame_size=FRAME_SIZE, reach=reach)
    executor = Executor(sim, teach, planner or DanliPlanner(teach), perception or OraclePerception(),
                        Navigator(teach.ontology), config)
    executor.actor.memory.instances.update(memory or {})
    return executor.run(tuple(subgoals)), sim


def _decisions(run: EpisodeRun) -> list[tuple[str, str]]:
    return [(e["error"], e["strategy"]) for e in run.trace.events if e["event"] == "decision"]


def test_plans_execute_and_the_true_world_reaches_the_goal(teach) -> None:
    run, sim = _run(teach, [Subgoal("Mug", "isClean"), Subgoal("Mug", "simbotIsFilledWithCoffee")])
    assert [o.achieved for o in run.outcomes] == [True, True]
    mug = sim.world().by_id["Mug_0"]
    assert not mug.state("isDirty") and mug.state("simbotIsFilledWithCoffee")
    assert run.trace.events[-1] == {"event": "action", "step": run.steps, "action": "Stop", "target": None, "point": None,
                                    "success": True, "reason": None}


def test_occupied_sink_is_cleared_then_the_place_retried(teach) -> None:
    items = _items(Bowl_0=item("Bowl_0", (2.0, 0.95, 0.3), (0.2, 0.08, 0.2), "SinkBasin_0", isDirty=False))
    run, sim = _run(teach, [Subgoal("Mug", "isClean")], items, planner=ProcedurePlanner(teach))
    assert ("receptacle_occupied", "clear_receptacle") in _decisions(run)
    assert run.outcomes[0].achieved and not sim.world().by_id["Mug_0"].state("isDirty")
    assert "SinkBasin_0" not in sim.world().by_id["Bowl_0"].parents


def test_mug_in_a_closed_cabinet_is_found_by_opening_the_largest_openables(teach) -> None:
    items = _items(Mug_0=item("Mug_0", (3.2, 0.2, 0.3), (0.1, 0.1, 0.1), "Cabinet_0", isDirty=False), Plate_0=None)
    run, sim = _run(teach, [Subgoal("Mug", "isPickedUp")], items)
    searched = [e for e in run.trace.events if e["event"] == "found"]
    assert searched and searched[0]["instance"] == "Mug_0"
    assert sim.world().agent.holding == "Mug_0" and run.outcomes[0].achieved


def test_what_the_search_finds_already_in_place_is_not_the_agents_doing(teach) -> None:
    """For a relation subgoal; for a state subgoal an instance found already clean counts (a 'clean all' task)."""
    items = _items(Cup_0=item("Cup_0", (0.4, 0.96, 0.3), (0.08, 0.11, 0.08), "Microwave_0", isDirty=False, isFilledWithLiquid=False),
                   Cup_1=item("Cup_1", (3.1, 0.12, 0.3), (0.08, 0.11, 0.08), "Cabinet_0", isDirty=False, isFilledWithLiquid=False))
    run, sim = _run(teach, [Subgoal("Cup", "parentReceptacles", "Cabinet")], items)
    found = [e["instance"] for e in run.trace.events if e["event"] == "found"]
    assert found == ["Cup_1", "Cup_0"]  # the cabinet is opened first: its cup is there already
    assert run.outcomes[0].achieved and run.outcomes[0].instances == frozenset({"Cup_0"})
    assert sim.world().by_id["Cup_0"].parents == ("Cabinet_0",)


def test_every_instance_a_search_sees_already_in_place_is_not_the_agents_doing(teach) -> None:
    """Opening the cabinet shows two cups already in it: the search reports one, and the other does not achieve the
    subgoal either; the cup in the microwave is the one the agent puts there."""
    items = _items(Cup_0=item("Cup_0", (0.4, 0.96, 0.3), (0.08, 0.11, 0.08), "Microwave_0", isDirty=False, isFilledWithLiquid=False),
                   Cup_1=item("Cup_1", (3.05, 0.12, 0.3), (0.08, 0.11, 0.08), "Cabinet_0", isDirty=False, isFilledWithLiquid=False),
                   Cup_2=item("Cup_2", (3.35, 0.12, 0.3), (0.08, 0.11, 0.08), "Cabinet_0", isDirty=False, isFilledWithLiquid=False))
    run, sim = _run(teach, [Subgoal("Cup", "parentReceptacles", "Cabinet")], items)
    found = [e["instance"] for e in run.trace.events if e["event"] == "found"]
    assert found[-1] == "Cup_0" and len(found) == 2
    assert run.outcomes[0].achieved and run.outcomes[0].instances == frozenset({"Cup_0"})
    assert sim.world().by_id["Cup_0"].parents == ("Cabinet_0",)


def test_an_object_that_moved_is_dropped_and_searched_for(teach) -> None:
    items = _items(Mug_0=item("Mug_0", (3.2, 0.2, 0.3), (0.1, 0.1, 0.1), "Cabinet_0", isDirty=False), Plate_0=None)
    stale = {"Mug_0": Instance("Mug_0", "Mug", parents=("DiningTable_0",), centroid=(3.4, 0.8, 2.6), size=(0.1, 0.1, 0.1))}
    run, sim = _run(teach, [Subgoal("Mug", "isPickedUp")], items, memory=stale)
    assert ("target_missing", "replan") in _decisions(run)
    assert sim.world().agent.holding == "Mug_0" and run.outcomes[0].achieved


def test_unseen_furniture_makes_the_path_be_recomputed(teach) -> None:
    table = item("DiningTable_0", (1.6, 0.375, 1.9), (1.2, 0.75, 0.6))
    items = _items(DiningTable_0=table, Apple_0=item("Apple_0", (1.6, 0.8, 1.9), (0.09, 0.09, 0.09), "DiningTable_0"))
    perception = Unseen(OraclePerception(), frozenset({"DiningTable_0"}))
    run, sim = _run(teach, [Subgoal("HousePlant", "isFilledWithLiquid")], items, perception=perception)
    assert ("collision", "recompute_path") in _decisions(run)
    assert run.outcomes[0].achieved and sim.world().by_id["HousePlant_0"].state("isFilledWithLiquid")


def test_failing_interactions_step_closer_then_replan_then_exclude_then_give_up(teach) -> None:
    run, _ = _run(teach, [Subgoal("Apple", "isPickedUp"), Subgoal("Mug", "isClean")], reach=0.4)
    strategies = [s for kind, s in _decisions(run) if kind == "no_effect"]
    assert strategies[:3] == ["step_closer", "replan", "exclude_and_replan"] or strategies[:2] == ["step_closer", "step_closer"]
    assert {"step_closer", "replan", "exclude_and_replan"} <= set(strategies)
    assert not run.outcomes[0].achieved and run.outcomes[0].category in ("interaction failure", "object not found", "other")
    assert len(run.outcomes) == 2, "the agent goes on with the next subgoal"


def test_a_planner_that_times_out_is_an_exception_the_agent_handles(teach) -> None:
    run, _ = _run(teach, [Subgoal("Mug", "isClean")], planner=DanliPlanner(teach, timeout_s=1e-4))
    assert ("planner_error", "replan") in _decisions(run) and ("planner_error", "give_up") in _decisions(run)
    assert run.outcomes[0].category == "no plan" and run.ended_by == "stop"


def test_a_crashing_planner_is_an_exception_too(teach) -> None:
    run, _ = _run(teach, [Subgoal("Mug", "isClean")], planner=DanliPlanner(teach, planner="tests.helpers.planners:CrashingPlanner"))
    assert run.outcomes[0].category == "no plan" and run.exceptions["planner_error"] == 2


def test_limits_end_the_subgoal_and_the_episode(teach) -> None:
    from danli_plan.agent.actor import Limits

    config = AgentConfig(limits=Limits(subgoal_steps=6, episode_steps=9))
    run, _ = _run(teach, [Subgoal("Bread", "isSliced"), Subgoal("Mug", "isClean")], config=config)
    assert "limit reached" in run.outcomes[0].reason and run.ended_by.startswith("episode limit")
    assert run.steps <= 9


@pytest.mark.parametrize("config", [AgentConfig(replan=False), AgentConfig(last_subgoal_only=True)])
def test_ablations_run(teach, config: AgentConfig) -> None:
    run, _ = _run(teach, [Subgoal("Mug", "isClean"), Subgoal("Mug", "simbotIsFilledWithCoffee")], config=config)
    assert len(run.outcomes) == (1 if config.last_subgoal_only else 2)


def test_what_a_closed_microwave_cooked_is_believed_from_the_actions_known_effects(teach) -> None:
    items = _items(StoveBurner_0=None, StoveKnob_0=None, Pot_0=None)
    run, sim = _run(teach, [Subgoal("Potato", "isCooked")], items)
    plans = [e["steps"] for e in run.trace.events if e["event"] == "plan"]
    assert plans[-1][-2:] == ["(Close Microwave_0)", "(ToggleOn Microwave_0)"]
    assert not [e for e in run.trace.events if e["event"] == "look_inside"]
    assert not [e for e in run.trace.events if e["event"] == "exception"]
    assert run.outcomes[0].achieved and sim.world().by_id["Potato_0"].state("isCooked")


def test_a_look_around_sees_every_direction_once(teach) -> None:
    executor = Executor(Simulator(kitchen_scene(), frame_size=FRAME_SIZE), teach, DanliPlanner(teach), OraclePerception(),
                        Navigator(teach.ontology))
    executor.actor.start()
    headings = [executor.actor.memory.pose.heading]
    executor.trace.listeners.append(lambda event: headings.append(executor.actor.memory.pose.heading))
    executor.motion.look_around(executor.actor)
    assert executor.actor.steps == 3 and sorted(set(headings)) == [0, 90, 180, 270]


@dataclass
class StatesNearOnly:
    """Perception that reports the states of what is farther than `reach` from the agent as unknown (a
    detector that estimates no states for what covers a few pixels)."""

    inner: Perception
    reach: float

    def update(self, memory: WorldMemory, observation: Observation, step: int) -> list[str]:
        pose = observation.pose

        def far(i: Instance) -> bool:
            return i.centroid is not None and math.dist((pose.x, pose.z), (i.centroid[0], i.centroid[2])) > self.reach
        visible = tuple(replace(i, states={}) if far(i) else i for i in observation.visible)
        return self.inner.update(memory, replace(observation, visible=visible), step)


def test_an_instance_believed_to_satisfy_a_state_subgoal_only_while_its_state_was_unknown_counts_once_the_agent_achieves_it(teach) -> None:
    """A mug seen from afar without states is planned as clean; once seen dirty it is no longer among those
    that were clean before, so cleaning it achieves `Mug isClean` (not: the plan ran but the subgoal does not hold)."""
    items = _items(Mug_0=item("Mug_0", (3.4, 0.8, 2.6), (0.1, 0.1, 0.1), "DiningTable_0", isDirty=True))
    run, sim = _run(teach, [Subgoal("Mug", "isClean")], items, perception=StatesNearOnly(OraclePerception(), 2.0))
    assert run.outcomes[0].achieved and run.outcomes[0].instances == frozenset({"Mug_0"})
    assert not sim.world().by_id["Mug_0"].state("isDirty")
    assert "unverified" not in [e["error"] for e in run.trace.events if e["event"] == "exception"]


def test_a_plate_whose_dirtiness_the_agent_never_saw_is_rinsed_not_counted_clean(teach) -> None:
    """The plate in the sink is seen from afar without states: planned as dirty, it is rinsed (before: counted
    clean, so the plan looked for another plate and left this one dirty)."""
    items = _items(Plate_1=item("Plate_1", (2.0, 0.97, COUNTER_Z), (0.25, 0.03, 0.25), "SinkBasin_0", isDirty=True))
    run, sim = _run(teach, [Subgoal("Plate", "isClean")], items, perception=StatesNearOnly(OraclePerception(), 0.2))
    assert run.outcomes[0].achieved and run.outcomes[0].instances == frozenset({"Plate_1"})
    assert not sim.world().by_id["Plate_1"].state("isDirty")


def test_a_plate_planned_as_dirty_that_the_agent_sees_clean_on_its_way_is_not_rinsed(teach) -> None:
    """The plan rinses the plate whose dirtiness no frame showed; a frame from nearer shows it clean, so the
    agent plans again, without the rinse, and puts nothing into the sink."""
    items = _items(Plate_0=item("Plate_0", (3.2, 0.91, COUNTER_Z), (0.25, 0.03, 0.25), "CounterTop_0", isDirty=False))
    run, _ = _run(teach, [Subgoal("AppleSliced", "parentReceptacles", "Plate")], items,
                    perception=StatesNearOnly(OraclePerception(), 1.6))
    plans = [e["steps"] for e in run.trace.events if e["event"] == "plan"]
    assert "(ToggleOn Faucet_0)" in plans[0]
    assert [e["instances"] for e in run.trace.events if e["event"] == "assumption"] == [["Plate_0"]]
    assert "(ToggleOn Faucet_0)" not in plans[1] and "(Place Apple_0 Plate_0)" in plans[1]
    assert "(Place Plate_0 SinkBasin_0)" not in [e["step"] for e in run.trace.events if e["event"] == "execute"]


@dataclass
class OneFrameSure:
    """Perception whose state estimates are as sure as one frame of a noisy estimator (confidence 0.8), and
    wrong about one instance's dirtiness."""

    inner: Perception
    wrong: str

    def update(self, memory: WorldMemory, observation: Observation, step: int) -> list[str]:
        def estimate(i: Instance) -> Instance:
            states = {**i.states, "isDirty": not i.states["isDirty"]} if i.id == self.wrong else dict(i.states)
            return replace(i, states=states, confidence=dict.fromkeys(states, 0.8))
        return self.inner.update(memory, replace(observation, visible=tuple(estimate(i) for i in observation.visible)), step)


def test_a_dirty_plate_one_frame_says_is_clean_is_rinsed(teach) -> None:
    """What one frame of a noisy state estimator says does not make the plate clean: it is rinsed (before: it
    counted as clean already, and the agent looked for another plate)."""
    items = _items(Plate_1=item("Plate_1", (2.0, 0.97, COUNTER_Z), (0.25, 0.03, 0.25), "SinkBasin_0", isDirty=True))
    run, sim = _run(teach, [Subgoal("Plate", "isClean")], items, perception=OneFrameSure(OraclePerception(), "Plate_1"))
    assert run.outcomes[0].achieved and run.outcomes[0].instances == frozenset({"Plate_1"})
    assert not sim.world().by_id["Plate_1"].state("isDirty")


OWN_IDS = {"Mug_0": "Mug_9", "Cup_0": "Mug_0"}


class OwnIds(NoFrames, OraclePerception):
    """A perception with ids of its own (as one from frames, OWN_IDS): the environment's `Mug_0` is its
    `Mug_9`, and it calls the cup, taken for a mug, `Mug_0` (the worst name it could pick)."""

    def update(self, memory: WorldMemory, observation: Observation, step: int) -> list[str]:
        renamed = tuple(replace(i, id=OWN_IDS.get(i.id, i.id), class_name="Mug" if i.id == "Cup_0" else i.class_name)
                        for i in observation.visible)
        return super().update(memory, replace(observation, visible=renamed), step)


def test_with_ids_of_its_own_the_history_binds_the_perceived_instance_where_its_object_stood(teach) -> None:
    scene = kitchen_scene()
    executor = Executor(Simulator(scene, frame_size=FRAME_SIZE), teach, DanliPlanner(teach), OwnIds(), Navigator(teach.ontology))
    executor.run((), (Subgoal("Mug", "isClean"),), ("Mug_0",), scene.world)
    bound = executor.coreference.bind(Subgoal("Mug", "parentReceptacles", "DiningTable"), executor.actor.memory)
    assert bound.patient == "Mug_9", "the perceived mug where the history's mug stood, not the one it calls Mug_0"


class NoPlans:
    """A plan source that never finds a plan (as when what the goal needs is not in the table yet)."""

    name = "none"

    def plan(self, memory: WorldMemory, subgoal: Subgoal) -> Any:
        from danli_plan.agent.plan_source import PlanAttempt

        return PlanAttempt("no_plan", message="unsolvable")


def test_with_frames_no_plan_explores_elsewhere_three_times_before_the_replan_counts(teach) -> None:
    """What a plan lacks may be out of view: the agent explores toward three different far instances, planning
    after each, and gives up on the next no plan; a subgoal naming an instance the table lost is not explored for."""
    from danli_plan.agent.executor import EXPLORATIONS
    from danli_plan.agent.perception import FrameSettings, make_perception

    def run(subgoal: Subgoal) -> EpisodeRun:
        perception = make_perception("grounded", 0, FrameSettings(noise="none"), teach)
        executor = Executor(Simulator(kitchen_scene(), frame_size=FRAME_SIZE), teach, NoPlans(), perception, Navigator(teach.ontology))
        return executor.run((subgoal,))

    explored = run(Subgoal("Mug", "isClean"))
    assert explored.outcomes[0].plans == EXPLORATIONS + 1 and explored.outcomes[0].category == "no plan"
    def after_planning(run: EpisodeRun) -> list[str]:
        first = next(k for k, e in enumerate(run.trace.events) if e["event"] == "plan")
        return [e["action"] for e in run.trace.events[first:] if e["event"] == "action"]

    assert after_planning(explored).count("Turn Left") >= 3 * EXPLORATIONS, "each exploration looks around somewhere"
    lost = run(Subgoal("Mug_7", "isClean"))
    assert lost.outcomes[0].plans == 2 and after_planning(lost) == ["Stop"], "no exploration: Stop only"


def test_a_fixture_believed_in_a_receptacle_takes_no_slot_of_it(teach) -> None:
    """A perception from frames may put the sink's basin in the sink: a Place into the sink is not blocked by it
    (clearing the sink of a fixture cannot be planned), while a bowl in it still takes the slot."""
    executor = Executor(Simulator(kitchen_scene(), frame_size=FRAME_SIZE), teach, DanliPlanner(teach), OraclePerception(),
                        Navigator(teach.ontology))
    memory = executor.actor.memory
    memory.instances.update({
        "Sink_9": Instance("Sink_9", "Sink", centroid=(2.0, 0.7, 0.3), size=(0.6, 0.4, 0.6)),
        "SinkBasin_9": Instance("SinkBasin_9", "SinkBasin", parents=("Sink_9",), centroid=(2.0, 0.8, 0.3), size=(0.4, 0.2, 0.4)),
        "Mug_9": Instance("Mug_9", "Mug", parents=("Sink_9",), centroid=(2.0, 0.85, 0.3), size=(0.1, 0.1, 0.1)),
    })
    assert executor._occupants("Sink_9", "Plate_0") == ["Mug_9"]
    del memory.instances["Mug_9"]
    assert executor._occupants("Sink_9", "Plate_0") == []


@dataclass
class WeakStates:
    """Perception whose state estimates have the confidences of DANLI-like frames: toggled states 0.9, the rest
    0.8 (one frame each), and wrong about one instance's dirtiness."""

    inner: Perception
    wrong: str

    def update(self, memory: WorldMemory, observation: Observation, step: int) -> list[str]:
        def estimate(i: Instance) -> Instance:
            states = {**i.states, "isDirty": not i.states["isDirty"]} if i.id == self.wrong else dict(i.states)
            return replace(i, states=states, confidence={s: 0.9 if s == "isToggled" else 0.8 for s in states})
        return self.inner.update(memory, replace(observation, visible=tuple(estimate(i) for i in observation.visible)), step)


def test_the_dish_a_running_faucet_rinsed_is_not_taken_for_the_dirty_one(teach) -> None:
    """A clean bowl lies in the sink under the running faucet (a previous player rinsed it, and a frame calls it
    dirty) and a dirty one on the table: the agent rinses the one from the table (before: the one in the sink,
    nearest at hand, and the subgoal counted achieved with the dirty bowl left)."""
    items = _items(Faucet_0=item("Faucet_0", (2.0, 1.1, 0.05), (0.05, 0.2, 0.05), isToggled=True),
                   Bowl_0=item("Bowl_0", (2.0, 0.99, COUNTER_Z), (0.2, 0.07, 0.2), "SinkBasin_0", isDirty=False),
                   Bowl_1=item("Bowl_1", (3.4, 0.8, 2.5), (0.2, 0.07, 0.2), "DiningTable_0", isDirty=True))
    run, sim = _run(teach, [Subgoal("Bowl", "isClean")], items, perception=WeakStates(OraclePerception(), "Bowl_0"))
    assert run.outcomes[0].achieved and run.outcomes[0].instances == frozenset({"Bowl_1"})
    assert not sim.world().by_id["Bowl_1"].state("isDirty")


def test_a_goal_state_believed_but_not_assured_holds_only_at_the_lower_level(teach) -> None:
    """A bowl perceived clean at confidence 0.9 (BELIEVED, below ASSURED): the subgoal is not counted achieved on
    it at the goal's level, and is at the lower level the executor falls back to rather than give up an
    unverified plan."""
    executor = Executor(Simulator(kitchen_scene(), frame_size=FRAME_SIZE), teach, DanliPlanner(teach), OraclePerception(),
                        Navigator(teach.ontology))
    memory = executor.actor.memory
    memory.observe(Instance("Bowl_9", "Bowl", states={"isDirty": False}, confidence={"isDirty": 0.9},
                            centroid=(3.4, 0.8, 2.5), size=(0.2, 0.07, 0.2)), 0)
    subgoal = Subgoal("Bowl", "isClean")
    assert "Bowl_9" not in executor._holds(subgoal, frozenset())
    assert "Bowl_9" in executor._holds(subgoal, frozenset(), assured=False)


@dataclass
class Nearsighted:
    """Perception that reports what stands further than `reach` from the agent without its parents (a shelf seen as a
    sliver from afar)."""

    inner: Perception
    reach: float

    def update(self, memory: WorldMemory, observation: Observation, step: int) -> list[str]:
        here = (observation.pose.x, observation.pose.z)
        visible = tuple(i if i.centroid is None or math.dist(here, (i.centroid[0], i.centroid[2])) <= self.reach else replace(i, parents=())
                        for i in observation.visible)
        return self.inner.update(memory, replace(observation, visible=visible), step)


def test_what_is_seen_on_its_destination_from_near_is_not_moved_there_again(teach) -> None:
    """An apple on the counter, seen from afar without its place: the walk to it shows it there, so the agent plans
    again and brings the apple from the table instead of picking this one up."""
    items = _items(Apple_1=item("Apple_1", (3.6, 0.95, COUNTER_Z), (0.09, 0.09, 0.09), "CounterTop_0", isSliced=False))
    run, sim = _run(teach, [Subgoal("Apple", "parentReceptacles", "CounterTop")], items,
                    perception=Nearsighted(OraclePerception(), 1.6))
    assert [e["instances"] for e in run.trace.events if e["event"] == "in_place"] == [["Apple_1"]]
    assert not [e for e in run.trace.events if e["event"] == "action" and e["action"] == "Pickup" and e["target"] == "Apple_1"]
    assert run.outcomes[0].achieved and run.outcomes[0].instances == frozenset({"Apple_0"})
    assert sim.world().by_id["Apple_0"].parents == ("CounterTop_0",)


def test_what_a_subgoals_actions_achieved_beyond_its_own_achieves_the_same_subgoal_next(teach) -> None:
    """Two potato slices lie in the closed microwave: switching it on cooks both, so the second `PotatoSliced isCooked`
    is achieved by the other slice without a plan (before: it planned to cut and cook a third)."""
    items = _items(Potato_0=None,
                   PotatoSliced_0=item("PotatoSliced_0", (0.35, 0.95, 0.35), (0.06, 0.02, 0.06), "Microwave_0", isCooked=False),
                   PotatoSliced_1=item("PotatoSliced_1", (0.45, 0.95, 0.35), (0.06, 0.02, 0.06), "Microwave_0", isCooked=False))
    run, sim = _run(teach, [Subgoal("PotatoSliced", "isCooked")] * 2, items)
    first, second = run.outcomes
    assert first.achieved and first.instances == frozenset({"PotatoSliced_0", "PotatoSliced_1"})
    assert second.achieved and second.plans == 0 and second.instances == frozenset({"PotatoSliced_1"})
    assert [e["instances"] for e in run.trace.events if e["event"] == "spare"] == [["PotatoSliced_1"]]
    assert all(sim.world().by_id[s].state("isCooked") for s in ("PotatoSliced_0", "PotatoSliced_1"))


def test_a_search_for_the_knife_the_plan_picked_ends_at_a_butter_knife(teach) -> None:
    """No knife but a butter knife in the drawer: the plan searches for a knife (the first class of the tools slicing
    needs one of), the search takes the butter knife it finds, and the agent slices with it (before: the search ran
    on and gave up)."""
    items = _items(Knife_0=None, Spoon_0=None,
                   ButterKnife_0=item("ButterKnife_0", (1.5, 0.66, 0.3), (0.02, 0.01, 0.27), "Drawer_0"))
    run, sim = _run(teach, [Subgoal("Apple", "isSliced")], items)
    assert run.outcomes[0].achieved
    assert [(e["searched"], e["instance"]) for e in run.trace.events if e["event"] == "found"] == [("Knife_dummy", "ButterKnife_0")]
    assert "Apple_0" not in sim.world().by_id or sim.world().by_id["Apple_0"].state("isSliced")


@dataclass
class Hidden:
    """A motion layer from which one instance never shows (too small to detect from any viewpoint in reach)."""

    inner: Navigator
    hidden: str

    def look_around(self, actor: Any) -> None:
        self.inner.look_around(actor)

    def goto(self, actor: Any, instance: Instance, until: Any = None) -> str | None:
        return self.inner.goto(actor, instance, until)

    def face(self, actor: Any, instance: Instance, elsewhere: bool = True) -> bool:
        return instance.id != self.hidden and self.inner.face(actor, instance, elsewhere)

    def step_closer(self, actor: Any, target: str, elsewhere: bool = True) -> None:
        self.inner.step_closer(actor, target, elsewhere)

    def click(self, actor: Any, action: str, target: str) -> Any:
        return self.inner.click(actor, action, target)


def test_a_target_no_viewpoint_showed_in_an_earlier_subgoal_is_given_up_at_once(teach) -> None:
    """The first subgoal drops the mug and replans once before it gives up; the next subgoal needing it gives up at its
    first `not visible` instead of dropping it, finding it again and failing again."""
    sim = Simulator(kitchen_scene(), frame_size=FRAME_SIZE)
    executor = Executor(sim, teach, DanliPlanner(teach), OraclePerception(), Hidden(Navigator(teach.ontology), "Mug_0"))
    run = executor.run((Subgoal("Mug", "isClean"), Subgoal("Mug", "simbotIsFilledWithCoffee")))
    missing = [e for e in run.trace.events if e["event"] == "decision" and e["error"] == "target_missing"]
    assert [e["strategy"] for e in missing] == ["replan", "give_up", "give_up"]
    assert "earlier subgoal" in missing[-1]["reason"]
    assert [o.achieved for o in run.outcomes] == [False, False]
    assert run.outcomes[1].category == "object not found"
