"""What a working receptacle keeps doing to what lies in it (the sink under a running faucet rinses and fills the
dish in it) is expected where the agent does not know it, so the dish a previous player rinsed is not rinsed again
while the dirty one is left."""

from __future__ import annotations

from danli_plan.agent.action_effects import known_effects, known_effects_of
from danli_plan.agent.memory import WorldMemory
from danli_plan.agent.standing_effects import expect_standing
from danli_plan.agent.unknown_states import assumed
from danli_plan.plan import PlanStep
from danli_plan.subgoal import Subgoal
from danli_plan.world import Instance

CLEAN_BOWL = Subgoal("Bowl", "isClean")


def _seen(ident: str, parent: str | None = None, confidence: float = 0.8, **states: bool) -> Instance:
    return Instance(ident, ident.split("_")[0], states=states, parents=(parent,) if parent else (),
                    centroid=(2.0, 0.9, 0.3), size=(0.2, 0.2, 0.2), confidence=dict.fromkeys(states, confidence))


def _sink(faucet_confidence: float, bowl_parent: str = "SinkBasin_0") -> WorldMemory:
    memory = WorldMemory()
    for instance in (_seen("CounterTop_0"), _seen("SinkBasin_0", "CounterTop_0"),
                     _seen("Faucet_0", confidence=faucet_confidence, isToggled=True),
                     _seen("Bowl_0", bowl_parent, isDirty=True, isFilledWithLiquid=False)):
        memory.observe(instance, 1)
    return memory


def test_a_bowl_in_a_sink_under_a_faucet_seen_on_is_expected_rinsed_and_filled(teach) -> None:
    memory = _sink(0.9)
    assert assumed(teach, memory, [CLEAN_BOWL]) == frozenset({("Bowl_0", "isDirty", True)})
    expected = expect_standing(memory, teach)
    assert expected[("Bowl_0", "isDirty")] is False and expected[("Bowl_0", "isFilledWithLiquid")] is True
    assert assumed(teach, memory, [CLEAN_BOWL]) == frozenset()
    memory.picked_up("Bowl_0")
    memory.placed("Bowl_0", "CounterTop_0")
    memory.observe(_seen("Bowl_0", "CounterTop_0", isDirty=True), 2)  # one noisy frame on the counter
    assert memory.instances["Bowl_0"].states["isDirty"] is False, "taken out, it stays rinsed"


def test_nothing_is_expected_on_a_faucet_seen_weakly_or_of_a_bowl_beside_the_sink(teach) -> None:
    assert expect_standing(_sink(0.7), teach) == {}, "the faucet is not known to run"
    assert expect_standing(_sink(0.9, bowl_parent="CounterTop_0"), teach) == {}


def test_a_perception_that_reports_every_state_leaves_nothing_to_expect(teach) -> None:
    memory = WorldMemory()
    for instance in (Instance("SinkBasin_0", "SinkBasin"), Instance("Faucet_0", "Faucet", states={"isToggled": True}),
                     Instance("Bowl_0", "Bowl", states={"isDirty": True, "isFilledWithLiquid": False}, parents=("SinkBasin_0",))):
        memory.observe(instance, 1)
    assert expect_standing(memory, teach) == {}


def test_the_effects_of_several_steps_are_each_read_in_the_world_as_it_is(teach) -> None:
    world = _sink(0.9).world_state()
    steps = [PlanStep("Place", ("Bowl_0", "SinkBasin_0")), PlanStep("ToggleOff", ("Faucet_0",)), PlanStep("Dance", ("Bowl_0",))]
    assert known_effects_of(teach, world, steps) == [known_effects(teach, world, step) for step in steps]
    assert known_effects_of(teach, world, steps)[2] is None
