"""The agent's world memory and its perception adapters."""

from __future__ import annotations

import pytest

from danli_plan.agent.memory import WorldMemory
from danli_plan.agent.perception import (
    PERCEPTIONS,
    NoisyPerception,
    OraclePerception,
    make_perception,
)
from danli_plan.environment import Observation, Pose
from danli_plan.errors import DanliError
from danli_plan.world import Instance


def _mug(**states: bool) -> Instance:
    return Instance("Mug_0", "Mug", states=states, parents=("CounterTop_0",), centroid=(1.0, 0.9, 1.0), size=(0.1, 0.1, 0.1))


def _observation(*visible: Instance, holding: str | None = None) -> Observation:
    return Observation(Pose(0.5, 0.5, 90, 0), holding, visible)


def test_oracle_perception_fills_the_table_and_the_pose() -> None:
    memory = WorldMemory()
    counter = Instance("CounterTop_0", "CounterTop", centroid=(1.0, 0.45, 1.0), size=(1.0, 0.9, 0.6))
    OraclePerception().update(memory, _observation(_mug(isDirty=True), counter), step=3)
    assert set(memory.instances) == {"Mug_0", "CounterTop_0"} and memory.pose.heading == 90
    assert memory.children("CounterTop_0") == ["Mug_0"] and memory.seen_steps["Mug_0"] == 3
    world = memory.world_state()
    assert world.by_id["Mug_0"].state("isDirty") and world.agent.position == (0.5, 0.9, 0.5)


def test_states_set_by_the_agents_actions_are_certain_until_it_acts_on_the_instance_again() -> None:
    memory = WorldMemory()
    faucet = Instance("Faucet_0", "Faucet", states={"isToggled": False}, centroid=(0.0, 1.0, 0.0))
    OraclePerception().update(memory, _observation(faucet), 0)
    memory.set_state("Faucet_0", "isToggled", True)
    OraclePerception().update(memory, _observation(faucet), 1)
    assert memory.instances["Faucet_0"].states["isToggled"] is True
    memory.touch("Faucet_0")
    OraclePerception().update(memory, _observation(faucet), 2)
    assert memory.instances["Faucet_0"].states["isToggled"] is False


def test_held_instance_travels_with_the_agent_and_excluded_ones_are_hidden() -> None:
    memory = WorldMemory()
    OraclePerception().update(memory, _observation(_mug()), 0)
    memory.picked_up("Mug_0")
    world = memory.world_state()
    assert world.agent.holding == "Mug_0" and world.by_id["Mug_0"].parents == () and world.by_id["Mug_0"].state("isPickedUp")
    memory.excluded.add("Mug_0")
    assert "Mug_0" not in memory.world_state().by_id and memory.world_state().agent.holding is None


def test_forgetting_an_instance_drops_it_as_a_parent_too() -> None:
    memory = WorldMemory()
    OraclePerception().update(memory, _observation(_mug(), Instance("CounterTop_0", "CounterTop")), 0)
    memory.forget("CounterTop_0")
    assert "CounterTop_0" not in memory.instances and memory.instances["Mug_0"].parents == ()


def test_noisy_perception_is_seeded_and_misses_and_flips_at_its_rates() -> None:
    mugs = tuple(Instance(f"Mug_{n}", "Mug", states={"isDirty": True}) for n in range(400))

    def run(seed: int) -> WorldMemory:
        memory = WorldMemory()
        NoisyPerception(OraclePerception(), miss_rate=0.25, state_error_rate=0.5, seed=seed).update(memory, _observation(*mugs), 0)
        return memory
    first, again, other = run(1), run(1), run(2)
    assert first.instances == again.instances and first.instances != other.instances
    assert 240 < len(first.instances) < 360
    flipped = sum(not i.states["isDirty"] for i in first.instances.values())
    assert 0.35 * len(first.instances) < flipped < 0.65 * len(first.instances)


def test_perception_registry_names_the_known_ones(tmp_path, monkeypatch: pytest.MonkeyPatch) -> None:
    assert PERCEPTIONS.names() == ("oracle", "noisy", "grounded")
    assert isinstance(make_perception("noisy", 3), NoisyPerception)
    monkeypatch.setenv("DANLI_TEST_PERCEPTION_LOG", str(tmp_path / "seeds.txt"))
    assert type(make_perception("tests.plugin_perception:LoggingPerception", 3)).__name__ == "LoggingPerception"
    assert (tmp_path / "seeds.txt").read_text() == "3\n"
    expected = r"perception `danli_plan.agent.memory:WorldMemory`: expected a class with `update\(memory, observation, step\)`"
    with pytest.raises(DanliError, match=expected):
        make_perception("danli_plan.agent.memory:WorldMemory", 3)
    with pytest.raises(DanliError, match=r"unknown perception `orcale`.*did you mean `oracle`"):
        make_perception("orcale")


def test_a_state_is_known_once_perceived_with_confidence_and_while_perceived_the_same() -> None:
    memory = WorldMemory()
    memory.observe(Instance("Mug_0", "Mug", states={"isDirty": False}, confidence={"isDirty": 0.8}), 1)
    assert not memory.knows("Mug_0", "isDirty"), "one frame of a noisy estimator"
    memory.observe(Instance("Mug_0", "Mug", states={"isDirty": False}, confidence={"isDirty": 0.9}), 2)
    memory.observe(Instance("Mug_0", "Mug", states={"isDirty": False}, confidence={"isDirty": 0.6}), 3)
    assert memory.knows("Mug_0", "isDirty"), "less sure near the agent's action, the same value: still known"
    memory.observe(Instance("Mug_0", "Mug", states={"isDirty": True}, confidence={"isDirty": 0.6}), 4)
    assert not memory.knows("Mug_0", "isDirty"), "a weak report of the other value makes it unknown again"
    memory.observe(_mug(isDirty=True), 5)
    assert memory.knows("Mug_0", "isDirty") and not memory.knows("Mug_0", "isFilledWithLiquid"), "no confidence: sure of what it reports"


def test_a_perceived_state_overrides_an_expected_one_only_with_confidence() -> None:
    memory = WorldMemory()
    memory.observe(_mug(isDirty=True), 0)
    memory.expect("Mug_0", "isDirty", False)
    memory.observe(Instance("Mug_0", "Mug", states={"isDirty": True}, confidence={"isDirty": 0.8}), 1)
    assert memory.instances["Mug_0"].states["isDirty"] is False
    memory.observe(Instance("Mug_0", "Mug", states={"isDirty": True}, confidence={"isDirty": 0.9}), 2)
    assert memory.instances["Mug_0"].states["isDirty"] is True


def test_a_failed_interaction_puts_perceived_states_in_doubt_until_perception_says_otherwise() -> None:
    memory = WorldMemory()
    memory.observe(Instance("Bowl_0", "Bowl", states={"isFilledWithLiquid": True, "isDirty": False},
                            confidence={"isFilledWithLiquid": 0.9, "isDirty": 0.9}), 1)
    memory.set_state("Bowl_0", "isDirty", False)
    memory.doubt("Bowl_0")
    assert not memory.knows("Bowl_0", "isFilledWithLiquid") and memory.knows("Bowl_0", "isDirty"), "what the agent set stays"
    assert next(i for i in memory.world_state().instances if i.id == "Bowl_0").states == {"isDirty": False}, "the planner takes it empty"
    memory.observe(Instance("Bowl_0", "Bowl", states={"isFilledWithLiquid": True}, confidence={"isFilledWithLiquid": 0.9}), 2)
    assert not memory.knows("Bowl_0", "isFilledWithLiquid"), "the same report again does not lift the doubt"
    memory.observe(Instance("Bowl_0", "Bowl", states={"isFilledWithLiquid": False}, confidence={"isFilledWithLiquid": 0.9}), 3)
    assert memory.knows("Bowl_0", "isFilledWithLiquid")
    memory.observe(_mug(isDirty=True), 4)
    memory.doubt("Mug_0")
    assert memory.knows("Mug_0", "isDirty"), "a perception without confidences (the simulator's) reports facts"


def test_the_known_world_leaves_out_what_perception_reported_without_confidence_enough() -> None:
    memory = WorldMemory()
    memory.observe(Instance("Faucet_0", "Faucet", states={"isToggled": True}, confidence={"isToggled": 0.7}), 1)
    memory.observe(_mug(isDirty=True), 1)
    known = {i.id: i.states for i in memory.world_state(known_only=True).instances}
    assert known["Faucet_0"] == {} and known["Mug_0"]["isDirty"] is True
    assert {i.id: i.states for i in memory.world_state().instances}["Faucet_0"] == {"isToggled": True}


def test_a_state_a_goal_depends_on_is_known_only_at_the_assured_confidence() -> None:
    memory = WorldMemory()
    memory.observe(Instance("Plate_0", "Plate", states={"isDirty": False}, confidence={"isDirty": 0.91}), 1)
    assert memory.knows("Plate_0", "isDirty") and not memory.knows("Plate_0", "isDirty", goal=True), "two frames that agree"
    memory.observe(Instance("Plate_0", "Plate", states={"isDirty": False}, confidence={"isDirty": 0.95}), 2)
    memory.observe(Instance("Plate_0", "Plate", states={"isDirty": False}, confidence={"isDirty": 0.7}), 3)
    assert memory.knows("Plate_0", "isDirty", goal=True), "known while reported the same, as at BELIEVED"
    memory.doubt("Plate_0")
    assert not memory.knows("Plate_0", "isDirty", goal=True)
    memory.expect("Plate_0", "isDirty", False)
    assert memory.knows("Plate_0", "isDirty", goal=True), "what the agent's action did needs no frame"
