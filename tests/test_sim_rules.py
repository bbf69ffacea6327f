"""Every interaction's success and failure rules and state effects, on the small hand-laid kitchen."""

from __future__ import annotations

import pytest

from danli_plan.environment import Action, Pose
from danli_plan.sim.simulator import Simulator
from tests.helpers.sim_worlds import kitchen_sim


def act(sim: Simulator, name: str, target: str | None = None) -> tuple[bool, str | None]:
    result = sim.step(Action(name, instance=target))
    return result.success, result.reason


def state(sim: Simulator, ident: str, name: str) -> bool:
    return sim.world().by_id[ident].state(name)


def fails(sim: Simulator, name: str, target: str | None, reason: str) -> None:
    """The action fails with `reason`, leaves the world as it was and is counted."""
    before, failed = sim.world(), sim.failed_actions
    assert act(sim, name, target) == (False, reason)
    assert sim.world() == before
    assert sim.failed_actions == failed + 1


def holding(sim: Simulator, ident: str, x: float | None = None) -> None:
    """Walk (teleport) near the instance and pick it up."""
    if x is not None:
        assert sim.teleport(Pose(x, sim.pose.z, 180, 30))
    assert act(sim, "Pickup", ident) == (True, None)


# -- Pickup ------------------------------------------------------------------------------------
def test_pickup_takes_the_object_out_of_its_receptacle_and_out_of_view() -> None:
    sim = kitchen_sim()
    assert act(sim, "Pickup", "Mug_0") == (True, None)
    mug = sim.world().by_id["Mug_0"]
    assert sim.holding == "Mug_0" and mug.parents == () and mug.state("isPickedUp")
    assert sim.world().agent.holding == "Mug_0"
    assert "Mug_0" not in [i.id for i in sim.observation().visible]


def test_pickup_failures() -> None:
    sim = kitchen_sim()
    fails(sim, "Pickup", "CounterTop_0", "not pickupable")
    fails(sim, "Pickup", "Spoon_0", "not visible")  # in the closed drawer
    fails(sim, "Pickup", "Apple_0", "not visible")  # behind the agent
    fails(sim, "Pickup", "Nothing_3", "no such instance")
    assert sim.teleport(Pose(1.625, 0.875, 0, 0))  # facing the table, 1.7 m away
    fails(sim, "Pickup", "Apple_0", "too far")
    assert sim.teleport(Pose(1.625, 0.875, 180, 30))
    holding(sim, "Mug_0")
    fails(sim, "Pickup", "Cup_0", "hand full")


def test_pickup_from_a_running_toaster_is_blocked() -> None:
    sim = kitchen_sim(3.375)
    assert act(sim, "Pickup", "Knife_0")[0] and act(sim, "Slice", "Bread_0")[0]
    assert act(sim, "Place", "CounterTop_0")[0]
    holding(sim, "BreadSliced_from_Bread_0_1")
    assert act(sim, "Place", "Toaster_0")[0] and act(sim, "ToggleOn", "Toaster_0")[0]
    fails(sim, "Pickup", "BreadSliced_from_Bread_0_1", "blocked")


# -- Place -------------------------------------------------------------------------------------
def test_place_puts_the_object_in_a_free_spot_of_the_receptacle() -> None:
    sim = kitchen_sim()
    holding(sim, "Mug_0")
    assert act(sim, "Place", "CoffeeMachine_0") == (True, None)
    world = sim.world()
    mug, machine = world.by_id["Mug_0"], world.by_id["CoffeeMachine_0"]
    assert mug.parents == ("CoffeeMachine_0",) and sim.holding is None and not mug.state("isPickedUp")
    for axis in (0, 2):
        assert abs(mug.centroid[axis] - machine.centroid[axis]) <= machine.size[axis] / 2
    assert "Mug_0" in [i.id for i in sim.observation().visible]


def test_what_is_put_into_a_fridge_rests_on_its_shelf_within_reach_of_the_agent() -> None:
    from tests.helpers.sim_worlds import item, kitchen_items

    items = [*kitchen_items(), item("Fridge_0", (0.4, 0.9, 0.45), (0.8, 1.8, 0.7), isOpen=True)]
    sim = kitchen_sim(items=[i for i in items if i["id"] != "Microwave_0"])
    holding(sim, "Potato_0", 1.875)
    assert sim.teleport(Pose(0.375, 1.375, 180, 30))
    assert act(sim, "Place", "Fridge_0") == (True, None)
    potato = sim.world().by_id["Potato_0"]
    assert potato.parents == ("Fridge_0",) and potato.centroid[1] > 0.85  # on the shelf half-way up, not the floor
    assert sim.distance("Potato_0") <= sim.reach


def test_place_failures() -> None:
    sim = kitchen_sim()
    fails(sim, "Place", "CounterTop_0", "hand empty")
    holding(sim, "Potato_0")
    fails(sim, "Place", "CoffeeMachine_0", "not compatible")
    fails(sim, "Place", "Egg_0", "not a receptacle")
    sim.teleport(Pose(0.375, 0.875, 180, 30))
    fails(sim, "Place", "Microwave_0", "closed")


def test_place_in_a_single_slot_receptacle_that_holds_something_fails() -> None:
    sim = kitchen_sim()
    holding(sim, "Mug_0")
    assert act(sim, "Place", "CoffeeMachine_0")[0]
    holding(sim, "Potato_0")
    assert act(sim, "Place", "SinkBasin_0")[0]
    holding(sim, "Egg_0")
    fails(sim, "Place", "SinkBasin_0", "receptacle full")


def test_a_receptacle_without_room_is_full_and_what_fits_does_not_overlap() -> None:
    from tests.helpers.sim_worlds import item, kitchen_items

    items = [i for i in kitchen_items() if i["id"] != "Microwave_0"]
    items.append(item("Microwave_0", (0.4, 1.0, 0.3), (0.3, 0.2, 0.16), "CounterTop_0", isOpen=True, isToggled=False))
    breads = [item(f"Bread_{n}", (x, 0.96, 0.52), (0.28, 0.12, 0.14), "CounterTop_0", isSliced=False)
              for n, x in ((1, 0.3), (2, 0.65))]
    sim = kitchen_sim(0.625, items=items + breads)
    placed = []
    for ident in ("Bread_1", "Bread_2"):
        holding(sim, ident)
        assert sim.teleport(Pose(0.625, 0.875, 180, 30))
        ok, reason = act(sim, "Place", "Microwave_0")
        if not ok:
            assert reason == "receptacle full"
            break
        placed.append(ident)
    else:
        pytest.fail("everything fit in the small microwave")
    assert placed
    world = sim.world()
    boxes = [(world.by_id[a].centroid, world.by_id[a].size) for a in placed]
    microwave = world.by_id["Microwave_0"]
    for k, (ca, sa) in enumerate(boxes):
        assert all(abs(ca[i] - microwave.centroid[i]) + sa[i] / 2 <= microwave.size[i] / 2 + 1e-6 for i in range(3))
        for cb, sb in boxes[k + 1:]:
            assert any(abs(ca[i] - cb[i]) >= (sa[i] + sb[i]) / 2 - 1e-6 for i in range(3))


def test_things_pile_up_on_a_plate() -> None:
    sim = kitchen_sim(3.375)
    holding(sim, "Knife_0")
    assert act(sim, "Slice", "Bread_0")[0] and act(sim, "Place", "CounterTop_0")[0]
    for n in range(1, 11):
        holding(sim, f"BreadSliced_from_Bread_0_{n}")
        assert sim.teleport(Pose(1.625, 0.875, 180, 30))
        assert act(sim, "Place", "Mug_0") == (False, "not compatible")
        assert sim.teleport(Pose(3.375, 0.875, 180, 30))
        assert act(sim, "Place", "CounterTop_0")[0]
    tops = [sim.world().by_id[f"BreadSliced_from_Bread_0_{n}"].centroid[1] for n in range(1, 11)]
    assert min(tops) > 0.9


# -- Open and Close ----------------------------------------------------------------------------
def test_open_reveals_contents_and_close_hides_them() -> None:
    sim = kitchen_sim(1.625, pitch=60)
    assert "Spoon_0" not in [i.id for i in sim.observation().visible]
    before = sim.world().by_id["Drawer_0"].centroid
    assert act(sim, "Open", "Drawer_0") == (True, None)
    assert state(sim, "Drawer_0", "isOpen")
    assert sim.world().by_id["Drawer_0"].centroid[2] > before[2]  # slid out towards the agent
    assert "Spoon_0" in [i.id for i in sim.observation().visible]
    assert act(sim, "Pickup", "Spoon_0") == (True, None)
    assert act(sim, "Close", "Drawer_0") == (True, None)
    assert sim.world().by_id["Drawer_0"].centroid == before


def test_closing_hides_and_blocks_contents() -> None:
    sim = kitchen_sim(1.625, pitch=60)
    assert act(sim, "Open", "Drawer_0")[0] and act(sim, "Close", "Drawer_0")[0]
    fails(sim, "Pickup", "Spoon_0", "not visible")


def test_open_close_failures() -> None:
    sim = kitchen_sim(0.375)
    fails(sim, "Open", "CounterTop_0", "not openable")
    fails(sim, "Close", "Microwave_0", "already closed")
    assert act(sim, "Open", "Microwave_0")[0]
    fails(sim, "Open", "Microwave_0", "already open")


# -- ToggleOn and ToggleOff --------------------------------------------------------------------
def test_knob_lights_its_burner_and_the_pot_on_it_boils_an_egg_in_water() -> None:
    sim = kitchen_sim(1.625)
    holding(sim, "Cup_0")
    assert sim.teleport(Pose(2.625, 0.875, 180, 30))
    assert act(sim, "Pour", "Pot_0") == (True, None)
    assert state(sim, "Pot_0", "simbotIsFilledWithWater") and not state(sim, "Cup_0", "isFilledWithLiquid")
    assert act(sim, "Place", "CounterTop_0")[0]
    sim.teleport(Pose(1.625, 0.875, 180, 30))
    holding(sim, "Egg_0")
    sim.teleport(Pose(2.625, 0.875, 180, 30))
    assert act(sim, "Place", "Pot_0")[0]
    assert not state(sim, "Egg_0", "simbotIsBoiled")
    assert act(sim, "ToggleOn", "StoveKnob_0") == (True, None)
    assert state(sim, "StoveKnob_0", "isToggled") and state(sim, "StoveBurner_0", "isToggled")
    assert state(sim, "Egg_0", "simbotIsBoiled")
    assert act(sim, "ToggleOff", "StoveKnob_0")[0]
    assert not state(sim, "StoveBurner_0", "isToggled")


def test_food_put_into_a_pan_on_a_lit_burner_cooks() -> None:
    sim = kitchen_sim(2.625)
    assert act(sim, "ToggleOn", "StoveKnob_0")[0]
    sim.teleport(Pose(1.625, 0.875, 180, 30))
    holding(sim, "Potato_0")
    sim.teleport(Pose(2.625, 0.875, 180, 30))
    assert act(sim, "Place", "Pot_0")[0]
    assert state(sim, "Potato_0", "isCooked") and not state(sim, "Potato_0", "simbotIsBoiled")


def test_toggle_failures() -> None:
    sim = kitchen_sim(2.625)
    fails(sim, "ToggleOn", "StoveBurner_0", "not toggleable")  # its knob turns it on
    fails(sim, "ToggleOn", "Pot_0", "not toggleable")
    fails(sim, "ToggleOff", "StoveKnob_0", "already off")
    assert act(sim, "ToggleOn", "StoveKnob_0")[0]
    fails(sim, "ToggleOn", "StoveKnob_0", "already on")


def test_microwave_cooks_when_closed_and_on_and_opening_turns_it_off() -> None:
    sim = kitchen_sim(1.625)
    holding(sim, "Potato_0")
    sim.teleport(Pose(0.375, 0.875, 180, 30))
    assert act(sim, "Open", "Microwave_0")[0]
    fails(sim, "ToggleOn", "Microwave_0", "door open")
    assert act(sim, "Place", "Microwave_0")[0]
    assert act(sim, "Close", "Microwave_0")[0]
    assert not state(sim, "Potato_0", "isCooked")
    assert act(sim, "ToggleOn", "Microwave_0")[0]
    assert state(sim, "Potato_0", "isCooked")
    assert act(sim, "Open", "Microwave_0")[0]
    assert not state(sim, "Microwave_0", "isToggled")


def test_faucet_rinses_and_fills_what_is_in_its_sink() -> None:
    sim = kitchen_sim(1.625)
    holding(sim, "Mug_0")
    assert act(sim, "Place", "SinkBasin_0")[0]
    assert state(sim, "Mug_0", "isDirty")
    assert act(sim, "ToggleOn", "Faucet_0")[0]
    assert not state(sim, "Mug_0", "isDirty") and state(sim, "Mug_0", "simbotIsFilledWithWater")


def test_coffee_machine_fills_the_mug_in_it_with_coffee() -> None:
    sim = kitchen_sim(1.625)
    holding(sim, "Mug_0")
    assert act(sim, "Place", "CoffeeMachine_0")[0]
    assert act(sim, "ToggleOn", "CoffeeMachine_0")[0]
    mug = sim.world().by_id["Mug_0"]
    assert mug.state("simbotIsFilledWithCoffee") and mug.state("isFilledWithLiquid") and not mug.state("simbotIsFilledWithWater")
    fails(sim, "Pickup", "Mug_0", "blocked")  # a running coffee machine holds its mug
    assert act(sim, "ToggleOff", "CoffeeMachine_0")[0] and act(sim, "Pickup", "Mug_0")[0]


# -- Slice -------------------------------------------------------------------------------------
def test_slice_replaces_the_whole_by_slices_named_as_the_compiler_names_them() -> None:
    sim = kitchen_sim(3.375)
    holding(sim, "Knife_0")
    assert act(sim, "Slice", "Bread_0") == (True, None)
    world = sim.world()
    slices = [i for i in world.instances if i.class_name == "BreadSliced"]
    assert [s.id for s in slices][:2] == ["BreadSliced_from_Bread_0_1", "BreadSliced_from_Bread_0_2"]
    assert all(s.parents == ("CounterTop_0",) for s in slices)
    assert world.by_id["Bread_0"].state("isSliced")
    visible = [i.id for i in sim.observation().visible]
    assert "Bread_0" not in visible and "BreadSliced_from_Bread_0_1" in visible
    fails(sim, "Slice", "Bread_0", "no such instance")


def test_slice_failures() -> None:
    sim = kitchen_sim(3.375)
    fails(sim, "Slice", "Bread_0", "no knife")
    holding(sim, "Knife_0")
    fails(sim, "Slice", "Toaster_0", "not sliceable")


def test_toaster_toasts_bread_slices() -> None:
    sim = kitchen_sim(3.375)
    holding(sim, "Knife_0")
    assert act(sim, "Slice", "Bread_0")[0] and act(sim, "Place", "CounterTop_0")[0]
    holding(sim, "BreadSliced_from_Bread_0_3")
    assert act(sim, "Place", "Toaster_0")[0] and act(sim, "ToggleOn", "Toaster_0")[0]
    assert state(sim, "BreadSliced_from_Bread_0_3", "isCooked")
    assert not state(sim, "BreadSliced_from_Bread_0_2", "isCooked")


# -- Pour --------------------------------------------------------------------------------------
def test_pour_into_a_sink_empties_and_into_a_plant_waters_it() -> None:
    sim = kitchen_sim(1.625)
    holding(sim, "Cup_0")
    assert act(sim, "Pour", "SinkBasin_0") == (True, None)
    assert not state(sim, "Cup_0", "isFilledWithLiquid")
    fails(sim, "Pour", "SinkBasin_0", "nothing to pour")
    assert act(sim, "Place", "SinkBasin_0")[0] and act(sim, "ToggleOn", "Faucet_0")[0]
    assert act(sim, "ToggleOff", "Faucet_0")[0] and act(sim, "Pickup", "Cup_0")[0]
    assert sim.teleport(Pose(0.625, 2.125, 270, 30))
    assert act(sim, "Pour", "HousePlant_0") == (True, None)
    assert state(sim, "HousePlant_0", "isFilledWithLiquid")


def test_pour_failures() -> None:
    sim = kitchen_sim(1.625)
    fails(sim, "Pour", "SinkBasin_0", "hand empty")
    holding(sim, "Cup_0")
    fails(sim, "Pour", "CounterTop_0", "cannot pour there")


# -- bad input ---------------------------------------------------------------------------------
@pytest.mark.parametrize("action, reason", [
    (Action("Jump"), "unknown action"),
    (Action("Pickup"), "no target"),
    (Action("Pickup", point=(1.2, 0.5)), "point outside the view"),
    (Action("Pickup", point=(-0.1, 0.5)), "point outside the view"),
    (Action("Pickup", point=("a", 0.5)), "point outside the view"),  # type: ignore[arg-type]
    (Action("Pickup", point=(0.5,)), "point outside the view"),  # type: ignore[arg-type]
    (Action("Pickup", instance="Mug_99"), "no such instance"),
    (Action("Pickup", instance=7), "no such instance"),  # type: ignore[arg-type]
    ("Forward", "unknown action"),
    (Action("Look Up"), None),
])
def test_bad_actions_fail_with_a_reason_and_never_raise(action: object, reason: str | None) -> None:
    sim = kitchen_sim(pitch=-30 if reason is None else 30)
    before = sim.world()
    result = sim.step(action)  # type: ignore[arg-type]
    if reason is None:
        assert not result.success and result.reason == "pitch limit"
    else:
        assert (result.success, result.reason) == (False, reason)
    assert sim.world() == before and sim.failed_actions == 1 and sim.steps == 1


def test_pointing_at_an_instance_acts_on_it() -> None:
    from danli_plan.view_point import point_on

    for frames in (None, (120, 160)):
        sim = kitchen_sim(frame_size=frames)
        point = point_on(sim.observation(), "Mug_0")
        assert point is not None
        assert sim.step(Action("Pickup", point=point)).success
        assert sim.holding == "Mug_0"


def test_pointing_at_the_floor_finds_nothing() -> None:
    sim = kitchen_sim(pitch=60, heading=0)
    result = sim.step(Action("Pickup", point=(0.99, 0.5)))
    assert (result.success, result.reason) == (False, "nothing there")


def test_any_sequence_of_actions_never_raises_and_keeps_the_world_consistent() -> None:
    from hypothesis import given, settings
    from hypothesis import strategies as st

    from danli_plan.environment import TEACH_ACTIONS

    sim = kitchen_sim()
    ids = [i.id for i in sim.world().instances] + ["Nothing_0"]
    actions = st.builds(Action, st.sampled_from((*TEACH_ACTIONS, "Jump")),
                        st.none() | st.tuples(st.floats(-0.5, 1.5) | st.just(float("nan")), st.floats(-0.5, 1.5)),
                        st.none() | st.sampled_from(ids))

    @settings(max_examples=40, deadline=None, derandomize=True)
    @given(st.lists(actions, max_size=25))
    def run(sequence: list[Action]) -> None:
        sim.reset()
        for action in sequence:
            result = sim.step(action)
            assert result.success or result.reason
        world = sim.world()
        held = [i.id for i in world.instances if i.state("isPickedUp")]
        assert held == ([sim.holding] if sim.holding else [])
        assert sim.grid.pose_free(sim.pose)

    run()
