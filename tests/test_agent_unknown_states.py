"""Unknown states a goal depends on are taken against it: planned as not satisfying the goal, replanned when a
frame shows them the other way, and counted as satisfied before once a frame shows that without the agent's doing."""

from __future__ import annotations

from danli_plan.agent.memory import WorldMemory
from danli_plan.agent.unknown_states import assumed, contradicted, goal_states, planning_world, settled
from danli_plan.subgoal import Subgoal
from danli_plan.world import Instance

CLEAN_PLATE = Subgoal("Plate", "isClean")


def _memory(*instances: Instance) -> WorldMemory:
    memory = WorldMemory()
    memory.instances.update({i.id: i for i in instances})
    return memory


def _plate(ident: str, **states: bool) -> Instance:
    return Instance(ident, "Plate", states=states, centroid=(1.0, 0.9, 1.0))


def _states(world, ident: str) -> dict[str, bool]:
    return dict(next(i for i in world.instances if i.id == ident).states)


def test_the_goal_asks_its_patients_and_destinations_for_states(teach) -> None:
    assert goal_states(teach, [CLEAN_PLATE]) == {"Plate": {"isDirty": False}}
    assert goal_states(teach, [Subgoal("TomatoSliced", "parentReceptacles", "Plate")])["Plate"] == {"isDirty": False}
    assert goal_states(teach, [Subgoal("Mug", "simbotIsFilledWithCoffee")])["Mug"] == {"isDirty": False}


def test_a_plate_whose_dirtiness_was_never_seen_is_planned_as_dirty(teach) -> None:
    memory = _memory(_plate("Plate_0"), Instance("Mug_0", "Mug", centroid=(2.0, 0.9, 1.0)))
    world = planning_world(teach, memory, [CLEAN_PLATE])
    assert _states(world, "Plate_0") == {"isDirty": True}
    assert _states(world, "Mug_0") == {}  # the goal asks nothing of a mug


def test_states_seen_with_confidence_or_set_by_the_agent_are_kept(teach) -> None:
    oracle = _plate("Plate_1", isDirty=False)  # a perception that reports every state gives no confidence
    rinsed = _plate("Plate_2")
    memory = _memory(oracle, rinsed, _plate("Plate_3"))
    memory.observe(Instance("Plate_0", "Plate", states={"isDirty": False}, confidence={"isDirty": 0.95}, centroid=(1.0, 0.9, 1.0)), 1)
    memory.expect("Plate_2", "isDirty", False)
    world = planning_world(teach, memory, [CLEAN_PLATE])
    assert [_states(world, p)["isDirty"] for p in ("Plate_0", "Plate_1", "Plate_2", "Plate_3")] == [False, False, False, True]
    assert assumed(teach, memory, [CLEAN_PLATE]) == frozenset({("Plate_3", "isDirty", True)})


def test_a_state_seen_once_by_a_noisy_estimator_is_taken_against_the_goal_until_frames_agree(teach) -> None:
    memory = _memory()
    memory.observe(Instance("Plate_0", "Plate", states={"isDirty": False}, confidence={"isDirty": 0.8}, centroid=(1.0, 0.9, 1.0)), 1)
    states = assumed(teach, memory, [CLEAN_PLATE])
    assert states == frozenset({("Plate_0", "isDirty", True)}), "one frame's 'clean' does not make the plate clean"
    assert _states(planning_world(teach, memory, [CLEAN_PLATE]), "Plate_0") == {"isDirty": True}
    assert contradicted(memory, states) == frozenset(), "nor does it contradict the rinse planned for it"
    memory.observe(Instance("Plate_0", "Plate", states={"isDirty": False}, confidence={"isDirty": 0.91}, centroid=(1.0, 0.9, 1.0)), 2)
    assert contradicted(memory, states) == frozenset(), "two frames that agree, one wrong pair in 25: not enough for a goal"
    assert assumed(teach, memory, [CLEAN_PLATE], assured=False) == frozenset(), "though enough for other states"
    memory.observe(Instance("Plate_0", "Plate", states={"isDirty": False}, confidence={"isDirty": 0.96}, centroid=(1.0, 0.9, 1.0)), 3)
    assert contradicted(memory, states) == frozenset({"Plate_0"}) and assumed(teach, memory, [CLEAN_PLATE]) == frozenset()


def test_a_frame_that_shows_an_assumed_state_the_other_way_contradicts_it_and_settles_it(teach) -> None:
    memory = _memory(_plate("Plate_0"), _plate("Plate_1"))
    states = assumed(teach, memory, [CLEAN_PLATE])
    assert contradicted(memory, states) == frozenset() and settled(memory, states) == frozenset()
    memory.observe(Instance("Plate_0", "Plate", states={"isDirty": False}, confidence={"isDirty": 0.95}), 1)
    memory.observe(Instance("Plate_1", "Plate", states={"isDirty": True}, confidence={"isDirty": 0.95}), 1)
    assert contradicted(memory, states) == frozenset({"Plate_0"})
    assert settled(memory, states) == frozenset({"Plate_0", "Plate_1"})


def test_what_the_agents_own_action_changed_is_not_settled_by_perception(teach) -> None:
    memory = _memory(_plate("Plate_0"))
    states = assumed(teach, memory, [CLEAN_PLATE])
    memory.expect("Plate_0", "isDirty", False)  # rinsed by the agent, as the plan meant
    assert settled(memory, states) == frozenset() and contradicted(memory, states) == frozenset()


def test_an_instance_is_settled_only_when_perception_reported_every_assumed_state(teach) -> None:
    cooked = Subgoal("PotatoSliced", "parentReceptacles", "Plate")
    memory = _memory(_plate("Plate_0"), Instance("PotatoSliced_0", "PotatoSliced", centroid=(1.0, 0.9, 1.0)))
    assert assumed(teach, memory, [cooked]) == frozenset({("Plate_0", "isDirty", True)})
    states = assumed(teach, memory, [Subgoal("CookedPotatoSlice", "parentReceptacles", "Plate")])
    assert ("PotatoSliced_0", "isCooked", False) in states
    memory.observe(Instance("PotatoSliced_0", "PotatoSliced", states={"isDirty": False}), 1)
    memory.expect("PotatoSliced_0", "isCooked", True)  # the agent cooked it
    assert "PotatoSliced_0" not in settled(memory, states)


def test_states_that_not_every_instance_lists_are_left_to_the_closed_world(teach) -> None:
    memory = _memory(Instance("Mug_0", "Mug", centroid=(1.0, 0.9, 1.0)))
    assert assumed(teach, memory, [Subgoal("Mug", "isPickedUp")]) == frozenset()
    assert assumed(teach, memory, [Subgoal("Mug", "simbotIsFilledWithCoffee")]) == frozenset({("Mug_0", "isDirty", True)})


def test_a_planner_is_given_only_the_states_the_agent_knows(teach) -> None:
    """A pot one frame of an estimator right 80% of the time showed filled is planned as empty (filled at the sink,
    not poured from); two frames that agree make it known; states perception reports without a confidence are facts."""
    memory = WorldMemory()
    memory.observe(Instance("Pot_0", "Pot", states={"isFilledWithLiquid": True}, confidence={"isFilledWithLiquid": 0.8}), 1)
    memory.observe(Instance("Bowl_0", "Bowl", states={"isFilledWithLiquid": True}), 1)
    water = [Subgoal("HousePlant", "isFilledWithLiquid")]
    assert _states(planning_world(teach, memory, water), "Pot_0") == {"isFilledWithLiquid": True}
    assert "isFilledWithLiquid" not in _states(planning_world(teach, memory, water, known=True), "Pot_0")
    assert _states(planning_world(teach, memory, water, known=True), "Bowl_0") == {"isFilledWithLiquid": True}
    memory.observe(Instance("Pot_0", "Pot", states={"isFilledWithLiquid": True}, confidence={"isFilledWithLiquid": 0.94}), 2)
    assert _states(planning_world(teach, memory, water, known=True), "Pot_0") == {"isFilledWithLiquid": True}
