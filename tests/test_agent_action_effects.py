"""The known effects of the agent's own actions, read from the domain's PDDL (conditional effects included),
and the memory believing them through what a perception from frames cannot see."""

from __future__ import annotations

from dataclasses import replace

from danli_plan.agent.action_effects import COMPILATIONS, KnownEffects, changeable, held_argument, known_effects
from danli_plan.agent.executor import _apply_effects
from danli_plan.agent.memory import WorldMemory
from danli_plan.compiler import compile_facts, compile_problem
from danli_plan.domain import DomainSpec
from danli_plan.plan import PlanStep
from danli_plan.world import Agent, Instance, WorldState

CONFIDENT = 0.9


def _thing(ident: str, parent: str | None = None, x: float = 1.0, **states: bool) -> Instance:
    return Instance(ident, ident.split("_")[0], states=states, parents=(parent,) if parent else (),
                    centroid=(x, 0.9, 1.0), size=(0.2, 0.2, 0.2))


def _world(*instances: Instance, holding: str | None = None) -> WorldState:
    return WorldState(tuple(instances), Agent((0.0, 0.9, 0.0), 0.0, holding))


def test_switching_on_a_closed_microwave_cooks_what_is_inside_and_what_is_in_a_bowl_inside(teach: DomainSpec) -> None:
    world = _world(_thing("CounterTop_0"), _thing("Microwave_0", "CounterTop_0", isOpen=False, isToggled=False),
                   _thing("PotatoSliced_0", "Microwave_0"), _thing("Bowl_0", "Microwave_0", isDirty=False),
                   _thing("Potato_0", "Bowl_0"), _thing("AppleSliced_0", "CounterTop_0"))
    effects = known_effects(teach, world, PlanStep("ToggleOn", ("Microwave_0",)))
    assert effects is not None and effects.direct == {("Microwave_0", "isToggled"): True}
    assert effects.conditional == {("PotatoSliced_0", "isCooked"): True, ("Potato_0", "isCooked"): True}


def test_a_running_faucet_rinses_and_fills_the_mug_in_its_sink(teach: DomainSpec) -> None:
    world = _world(_thing("Sink_0", x=1.0), _thing("Faucet_0", x=1.1, isToggled=False),
                   _thing("Mug_0", "Sink_0", isDirty=True, isFilledWithLiquid=False))
    effects = known_effects(teach, world, PlanStep("ToggleOn", ("Faucet_0",)))
    assert effects is not None and effects.direct == {("Faucet_0", "isToggled"): True}
    assert effects.conditional == {("Mug_0", "isDirty"): False, ("Mug_0", "simbotIsFilledWithWater"): True,
                                   ("Mug_0", "isFilledWithLiquid"): True, ("Mug_0", "simbotIsFilledWithCoffee"): False}


def test_a_step_the_domain_does_not_know_or_on_an_unknown_instance_has_no_known_effects(teach: DomainSpec) -> None:
    world = _world(_thing("Microwave_0", isOpen=True))
    assert known_effects(teach, world, PlanStep("Dance", ("Microwave_0",))) is None
    assert known_effects(teach, world, PlanStep("Close", ("Microwave_1",))) is None
    assert known_effects(teach, world, PlanStep("Close", ("Microwave_0",))) == KnownEffects({("Microwave_0", "isOpen"): False})


def test_what_an_action_made_certain_stays_certain_through_actions_that_do_not_change_it(teach: DomainSpec) -> None:
    memory = WorldMemory()
    for instance in (_thing("CounterTop_0"), _thing("Microwave_0", "CounterTop_0", isOpen=False, isToggled=False),
                     _thing("PotatoSliced_0", "Microwave_0")):
        memory.observe(instance, 0)
    toggle = PlanStep("ToggleOn", ("Microwave_0",))
    _apply_effects(memory, toggle, "ToggleOn", "Microwave_0", known_effects(teach, memory.world_state(), toggle))
    memory.observe(_thing("PotatoSliced_0", "Microwave_0"), 1)  # a frame that says nothing of its states
    assert memory.instances["PotatoSliced_0"].states["isCooked"] is True
    pickup = PlanStep("Pickup", ("PotatoSliced_0",))
    _apply_effects(memory, pickup, "Pickup", "PotatoSliced_0", known_effects(teach, memory.world_state(), pickup))
    memory.observe(_thing("PotatoSliced_0"), 2)
    assert memory.holding == "PotatoSliced_0" and memory.instances["PotatoSliced_0"].states["isCooked"] is True
    open_ = PlanStep("Open", ("Microwave_0",))
    _apply_effects(memory, open_, "Open", "Microwave_0", known_effects(teach, memory.world_state(), open_))
    assert memory.instances["Microwave_0"].states == {"isOpen": True, "isToggled": False}


def test_a_confident_perception_overrides_what_was_expected_but_not_what_is_certain(teach: DomainSpec) -> None:
    memory = WorldMemory()
    for instance in (_thing("Microwave_0", isOpen=False, isToggled=False), _thing("PotatoSliced_0", "Microwave_0")):
        memory.observe(instance, 0)
    toggle = PlanStep("ToggleOn", ("Microwave_0",))
    _apply_effects(memory, toggle, "ToggleOn", "Microwave_0", known_effects(teach, memory.world_state(), toggle))
    unsure = replace(_thing("PotatoSliced_0", "Microwave_0", isCooked=False), confidence={"isCooked": 0.6})
    memory.observe(unsure, 1)
    assert memory.instances["PotatoSliced_0"].states["isCooked"] is True
    memory.observe(replace(unsure, confidence={"isCooked": CONFIDENT}), 2)
    assert memory.instances["PotatoSliced_0"].states["isCooked"] is False
    memory.observe(replace(_thing("Microwave_0", isOpen=False, isToggled=False), confidence={"isToggled": CONFIDENT}), 3)
    assert memory.instances["Microwave_0"].states["isToggled"] is True


def _kitchen(holding: str | None = None) -> WorldState:
    return _world(_thing("CounterTop_0"), _thing("Plate_0", "CounterTop_0", isDirty=False), _thing("PotatoSliced_0"),
                  _thing("Bowl_0", "CounterTop_0", isDirty=True), _thing("Sink_0"), _thing("Faucet_0", isToggled=False),
                  _thing("Mug_0", "Sink_0", isDirty=True, isFilledWithLiquid=False), _thing("StoveBurner_0"),
                  _thing("StoveKnob_0", isToggled=False), _thing("Pan_0", "StoveBurner_0"), _thing("EggCracked_0", "Pan_0"),
                  holding=holding)


def test_putting_a_slice_on_a_plate_may_change_none_of_the_plates_states(teach: DomainSpec) -> None:
    found = changeable(teach, _kitchen("PotatoSliced_0"), PlanStep("Place", ("PotatoSliced_0", "Plate_0")))
    assert found is not None and not any(ident == "Plate_0" for ident, _ in found)
    assert ("PotatoSliced_0", "isCooked") in found, "a plate is no pan, but nothing in the belief says it is not hot"


def test_switching_a_faucet_on_may_change_what_lies_in_its_sink_only(teach: DomainSpec) -> None:
    found = changeable(teach, _kitchen(), PlanStep("ToggleOn", ("Faucet_0",)))
    assert found is not None and {("Mug_0", "isDirty"), ("Mug_0", "isFilledWithLiquid"), ("Faucet_0", "isToggled")} <= found
    assert not any(ident in ("Bowl_0", "Plate_0") for ident, _ in found)


def test_a_knob_may_cook_what_is_in_the_pan_on_its_burner(teach: DomainSpec) -> None:
    found = changeable(teach, _kitchen(), PlanStep("ToggleOn", ("StoveKnob_0",)))
    assert found is not None and {("StoveBurner_0", "isToggled"), ("EggCracked_0", "isCooked")} <= found
    assert changeable(teach, _kitchen(), PlanStep("Pickup", ("Bowl_0",))) == set()
    assert changeable(teach, _kitchen(), PlanStep("Dance", ("Bowl_0",))) is None


def test_the_held_argument_is_the_one_the_precondition_says_is_held(teach: DomainSpec) -> None:
    assert (held_argument(teach, "Place"), held_argument(teach, "Slice"), held_argument(teach, "Pickup")) == (0, 1, None)


def test_the_facts_compiled_to_read_effects_are_those_of_a_problem_without_subgoals(teach: DomainSpec) -> None:
    world = replace(_kitchen(), instances=(*_kitchen().instances, Instance("Knife_0", "Knife", observed=False)))
    facts, names = compile_facts(teach, world)
    full = compile_problem(teach, world, [], prune=False)
    assert (facts.objects, facts.init, names) == (full.problem.objects, full.problem.init, full.names)


def test_a_kept_reading_gives_what_a_fresh_compilation_gives_and_follows_the_world(teach: DomainSpec) -> None:
    toggle = PlanStep("ToggleOn", ("Faucet_0",))
    in_sink = _kitchen()
    out_of_sink = replace(in_sink, instances=tuple(replace(i, parents=("CounterTop_0",)) if i.id == "Mug_0" else i
                                                   for i in in_sink.instances))
    readings = [changeable(teach, world, toggle) for world in (in_sink, out_of_sink, in_sink)]
    fresh = []
    for world in (in_sink, out_of_sink, in_sink):
        COMPILATIONS.clear()
        fresh.append(changeable(teach, world, toggle))
    assert readings == fresh
    assert readings[0] is not None and ("Mug_0", "isDirty") in readings[0]
    assert readings[1] is not None and ("Mug_0", "isDirty") not in readings[1], "the mug left the sink: a kept reading must not say it"


def test_a_kept_reading_follows_a_state_that_changed(teach: DomainSpec) -> None:
    def stove(lit: bool) -> WorldState:
        return _world(_thing("StoveBurner_0", isToggled=lit), _thing("Pan_0", "StoveBurner_0"), _thing("PotatoSliced_0"),
                      holding="PotatoSliced_0")

    place = PlanStep("Place", ("PotatoSliced_0", "Pan_0"))
    readings = [known_effects(teach, stove(lit), place) for lit in (True, False)]
    COMPILATIONS.clear()
    assert readings[1] == known_effects(teach, stove(False), place) == KnownEffects()
    assert readings[0] == KnownEffects(conditional={("PotatoSliced_0", "isCooked"): True})
