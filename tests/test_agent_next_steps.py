"""The `next-steps` subgoal source: what a history achieved, read from its action records, and the run up to the
driver's next turn, shaped as TEACh's annotation records it."""

from __future__ import annotations

from typing import Any

import pytest

from danli_plan.agent.dialog_rules import DialogRules
from danli_plan.agent.history_progress import history_progress
from danli_plan.agent.next_steps import NextStepReader, latest_instruction, next_steps, remaining, with_recorded_cleaning, with_slicing
from danli_plan.agent.subgoals import OracleSubgoals, make_subgoal_source
from danli_plan.domain import DomainSpec
from danli_plan.errors import InstanceTextError
from danli_plan.subgoal import Subgoal
from danli_plan.subgoal_source import SubgoalPrediction
from danli_plan.teach.scene_objects import SceneObject
from tests.helpers.teach_edh import KNIFE, MUG, PLATE, TOMATO, kitchen

BREAD_SLICE = "Bread|-00.80|+00.95|+00.50|BreadSliced_1"
COUNTER, SINK, FAUCET = "CounterTop|+00.00|+00.95|+00.00", "Sink|-01.00|+00.90|-01.00|SinkBasin", "Faucet|-01.00|+01.10|-01.20"
TOASTER, MACHINE = "Toaster|+01.50|+00.90|-01.00", "CoffeeMachine|+01.00|+00.90|-01.00"


def act(name: str, oid: str | None = None) -> dict[str, Any]:
    return {"action_name": name, "oid": oid}


def test_the_history_s_slicing_cooking_cleaning_coffee_and_placements_are_read_from_its_records(teach: DomainSpec) -> None:
    actions = [act("Text"), act("Forward"), act("Pickup", KNIFE), act("Slice", TOMATO), act("Place", COUNTER),
               act("Pickup", PLATE), act("Place", SINK), act("ToggleOn", FAUCET), act("ToggleOff", FAUCET),
               act("Pickup", MUG), act("Place", MACHINE), act("ToggleOn", MACHINE),
               act("Pickup", BREAD_SLICE), act("Place", TOASTER), act("Pickup", BREAD_SLICE)]
    progress = history_progress(actions, teach)
    assert progress.held == "BreadSliced"
    assert progress.achieved == (Subgoal("Tomato", "isSliced"), Subgoal("Knife", "parentReceptacles", "CounterTop"),
                                 Subgoal("Plate", "parentReceptacles", "SinkBasin"), Subgoal("Plate", "isClean"),
                                 Subgoal("Mug", "parentReceptacles", "CoffeeMachine"), Subgoal("Mug", "simbotIsFilledWithCoffee"),
                                 Subgoal("BreadSliced", "isCooked"), Subgoal("BreadSliced", "isPickedUp"))
    # A dish put in the basin while no faucet runs is not cleaned.
    dry = history_progress([act("Pickup", MUG), act("Place", SINK), act("ToggleOff", FAUCET)], teach)
    assert dry.achieved == (Subgoal("Mug", "parentReceptacles", "SinkBasin"),) and dry.held is None


def test_a_plan_less_what_the_history_did_names_groups_and_counts_each_achievement_once(teach: DomainSpec) -> None:
    plan = [Subgoal("Fruit", "parentReceptacles", "Tables"), Subgoal("Fruit", "parentReceptacles", "Tables")]
    done = [Subgoal("Apple", "parentReceptacles", "DiningTable"), Subgoal("Apple", "isPickedUp")]
    assert remaining(plan, done, teach) == [plan[1]]
    assert with_slicing([Subgoal("TomatoSliced", "parentReceptacles", "Plate")], teach)[0] == Subgoal("Tomato", "isSliced")


def test_the_next_run_takes_the_knife_puts_down_what_is_held_and_fills_a_dish_taken_out_first(teach: DomainSpec) -> None:
    slicing = [Subgoal("Tomato", "isSliced"), Subgoal("TomatoSliced", "parentReceptacles", "Plate")]
    holding_tomato = history_progress([act("Pickup", TOMATO)], teach)
    assert next_steps(slicing, holding_tomato, teach)[:3] == (
        Subgoal("Tomato", "parentReceptacles", "CounterTop"), Subgoal("Tomato", "isSliced"), Subgoal("Knife", "isPickedUp"))
    # After slicing, the knife held is put down first and the plate, never moved, is taken out before it is filled.
    assert next_steps(slicing, holding_tomato, teach)[3:] == (
        Subgoal("Knife", "parentReceptacles", "CounterTop"), Subgoal("Plate", "parentReceptacles", "CounterTop"),
        Subgoal("TomatoSliced", "parentReceptacles", "Plate"))
    coffee = next_steps([Subgoal("Mug", "simbotIsFilledWithCoffee")], history_progress([], teach), teach)
    assert coffee == (Subgoal("Mug", "simbotIsFilledWithCoffee"), Subgoal("Mug", "parentReceptacles", "CoffeeMachine"))


def test_the_latest_instruction_is_what_the_commander_said_since_the_driver_last_acted(teach: DomainSpec) -> None:
    instance = {"dialog_history": [["Driver", "hi"], ["Commander", "make toast"], ["Driver", "done"],
                                   ["Commander", "now slice a tomato"], ["Commander", "the knife is in the sink"]],
                "driver_action_history": [act("Text"), act("Pickup", KNIFE), act("Text")]}
    assert latest_instruction(instance) == ["now slice a tomato", "the knife is in the sink"]
    quiet = {**instance, "driver_action_history": [act("Text"), act("Text"), act("Pickup", KNIFE)]}
    assert latest_instruction(quiet) == ["now slice a tomato", "the knife is in the sink"]
    mismatched = {**instance, "driver_action_history": [act("Pickup", KNIFE)]}
    assert latest_instruction(mismatched) == ["now slice a tomato", "the knife is in the sink"]
    assert with_slicing(DialogRules().read(latest_instruction(instance)), teach)[0] == Subgoal("Tomato", "isSliced")


def test_a_teach_shaped_instance_gets_its_completed_subgoals_and_the_step_the_history_stopped_in(teach: DomainSpec) -> None:
    instance = kitchen()
    prediction = make_subgoal_source("next-steps").predict(instance)
    assert prediction.completed == (Subgoal("Bread", "isSliced"), Subgoal("Knife", "isPickedUp"))
    assert prediction.future[:2] == (Subgoal("Tomato", "isSliced"), Subgoal("Knife", "parentReceptacles", "CounterTop"))
    assert {Subgoal("Mug", "simbotIsFilledWithCoffee"), Subgoal("Mug", "parentReceptacles", "CoffeeMachine"),
            Subgoal("TomatoSliced", "parentReceptacles", "Plate")} <= set(prediction.future)


def test_a_whole_task_episode_goes_to_the_whole_task_source(teach: DomainSpec) -> None:
    episode = {**kitchen(), "format": "danli-episode", "danli_subgoals": {"completed": [], "future": [["Mug", "isClean", None]]}}
    reader = NextStepReader(whole_task=OracleSubgoals(), domain=teach)
    assert reader.predict(episode).future == (Subgoal("Mug", "isClean"),)
    assert reader.predict({**episode, "danli_horizon": "segment"}).future[0] == Subgoal("Tomato", "isSliced")


def test_a_step_said_after_then_in_the_task_sentence_is_kept() -> None:
    assert DialogRules().read(["make coffee, then put a tomato slice on the plate"]) == [Subgoal("Mug", "simbotIsFilledWithCoffee"),
                                          Subgoal("TomatoSliced", "parentReceptacles", "Plate")]


def test_a_dialog_or_history_in_an_unexpected_shape_is_an_error_naming_the_field() -> None:
    reader = NextStepReader()
    with pytest.raises(InstanceTextError, match=r"k1: dialog_history\[1\]: expected \[speaker, utterance\], found 'hi'"):
        reader.predict({"instance_id": "k1", "dialog_history": [["Driver", "hi"], "hi"]})
    with pytest.raises(InstanceTextError, match=r"k2: driver_action_history\[0\]: expected an action record"):
        reader.predict({"instance_id": "k2", "dialog_history": [["Commander", "make coffee"]], "driver_action_history": ["Pickup"]})
    with pytest.raises(InstanceTextError, match=r"k3: driver_action_history: expected a list of action records, found dict"):
        reader.predict({"instance_id": "k3", "dialog_history": [["Commander", "make coffee"]], "driver_action_history": {}})


def test_dishes_are_cleaned_one_at_a_time_and_cooked_slices_are_served_before_the_other_foods(teach: DomainSpec) -> None:
    idle = history_progress([], teach)
    plates = next_steps([Subgoal("Plate", "isClean")] * 2, idle, teach)
    assert plates == (Subgoal("Plate", "isClean"), Subgoal("Plate", "parentReceptacles", "CounterTop")) * 2
    salad = DialogRules().read(["make a salad with 1 slice of lettuce and 2 slices of cooked potato"])
    assert salad.count(Subgoal("PotatoSliced", "isCooked")) == 2
    assert next_steps(salad, idle, teach) == (
        Subgoal("PotatoSliced", "isCooked"), Subgoal("PotatoSliced", "isCooked"), Subgoal("Plate", "parentReceptacles", "CounterTop"),
        Subgoal("PotatoSliced", "parentReceptacles", "Plate"), Subgoal("PotatoSliced", "parentReceptacles", "Plate"),
        Subgoal("LettuceSliced", "parentReceptacles", "Plate"))
    assert DialogRules().read(["make 2 slices of toast"])[:2] == [Subgoal("BreadSliced", "isCooked")] * 2


def test_what_the_history_holds_and_used_shapes_the_next_run(teach: DomainSpec) -> None:
    instance = {"dialog_history": [["Commander", "make a sandwich"], ["Commander", "rinse the plate"],
                                   ["Commander", "with a slice of tomato"]],
                "driver_action_history": [act("Pickup", KNIFE), act("Slice", BREAD_SLICE.rsplit("|", 1)[0]), act("Slice", TOMATO),
                                          act("Place", COUNTER), act("Pickup", BREAD_SLICE), act("Place", PLATE),
                                          act("Pickup", "Tomato|+00.40|+00.95|+00.20")]}
    future = NextStepReader(domain=teach).predict(instance).future
    # The plate already holds a slice, so it is not cleaned; the second whole tomato held is cut next.
    assert Subgoal("Plate", "isClean") not in future
    assert future[:3] == (Subgoal("Tomato", "parentReceptacles", "CounterTop"), Subgoal("Tomato", "isSliced"),
                          Subgoal("Knife", "isPickedUp"))


def test_when_the_plan_is_done_the_last_kind_of_step_comes_again(teach: DomainSpec) -> None:
    instance = {"dialog_history": [["Commander", "rinse the mug"], ["Commander", "one more"]],
                "driver_action_history": [act("Pickup", MUG), act("Place", SINK), act("ToggleOn", FAUCET),
                                          act("Pickup", MUG), act("Place", COUNTER)]}
    future = NextStepReader(domain=teach).predict(instance).future
    assert future == (Subgoal("Mug", "isClean"), Subgoal("Mug", "isFilledWithLiquid"), Subgoal("Mug", "parentReceptacles", "CounterTop"))


class _FixedPlan:
    """A plan source that always predicts the same whole-task plan and, to the segment's horizon, the same next
    steps (none unless given)."""

    def __init__(self, *plan: Subgoal, next_steps: tuple[Subgoal, ...] = ()) -> None:
        self.plan, self.next_steps = plan, next_steps

    def predict(self, instance: Any) -> SubgoalPrediction:
        return SubgoalPrediction((), self.next_steps if instance.get("danli_horizon") == "segment" else self.plan)


def test_a_second_plan_adds_only_the_steps_the_first_lacks_after_the_prediction(teach: DomainSpec) -> None:
    instance = {"dialog_history": [["Commander", "make coffee"]], "driver_action_history": [act("Pickup", MUG)]}
    alone = NextStepReader(domain=teach).predict(instance).future
    second = _FixedPlan(Subgoal("Mug", "simbotIsFilledWithCoffee"), Subgoal("Mug", "isPickedUp"),
                        Subgoal("Apple", "parentReceptacles", "Fridge"))
    combined = NextStepReader(domain=teach, second_plan=second).predict(instance).future
    assert combined == (*alone, Subgoal("Apple", "parentReceptacles", "Fridge"))


def test_a_second_plan_s_next_steps_follow_the_rules_runs_before_its_whole_task_steps(teach: DomainSpec) -> None:
    instance = {"dialog_history": [["Commander", "make coffee"]], "driver_action_history": [act("Pickup", MUG)]}
    alone = NextStepReader(domain=teach).predict(instance).future
    coffee, held = Subgoal("Mug", "simbotIsFilledWithCoffee"), Subgoal("Mug", "isPickedUp")
    second = _FixedPlan(coffee, Subgoal("Apple", "parentReceptacles", "Fridge"),
                        next_steps=(coffee, held, Subgoal("Apple", "parentReceptacles", "Fridge")))
    combined = NextStepReader(domain=teach, second_plan=second).predict(instance).future
    assert coffee in alone
    assert combined == (*alone, held, Subgoal("Apple", "parentReceptacles", "Fridge"))


class _BatchedPlan(_FixedPlan):
    """The same plan, also read in batches: records how many instances each call asked about."""

    def __init__(self, *plan: Subgoal, next_steps: tuple[Subgoal, ...] = ()) -> None:
        super().__init__(*plan, next_steps=next_steps)
        self.calls: list[int] = []

    def predict_many(self, instances: Any, *, horizon: Any = None) -> list[SubgoalPrediction]:
        self.calls.append(len(instances))
        return [self.predict(instance) for instance in instances]


def test_a_batching_second_plan_is_asked_once_for_both_horizons_and_predicts_the_same(teach: DomainSpec) -> None:
    instance = {"dialog_history": [["Commander", "make coffee"]], "driver_action_history": [act("Pickup", MUG)]}
    plan = (Subgoal("Mug", "simbotIsFilledWithCoffee"), Subgoal("Apple", "parentReceptacles", "Fridge"))
    steps = (Subgoal("Mug", "isPickedUp"), Subgoal("Bowl", "isClean"))
    batched = _BatchedPlan(*plan, next_steps=steps)
    prediction = NextStepReader(domain=teach, second_plan=batched).predict(instance)
    assert batched.calls == [2]
    assert prediction == NextStepReader(domain=teach, second_plan=_FixedPlan(*plan, next_steps=steps)).predict(instance)
    assert Subgoal("Bowl", "isClean") in prediction.future


def test_the_members_a_second_plan_names_stand_for_the_groups_the_rules_read(teach: DomainSpec) -> None:
    instance = {"dialog_history": [["Commander", "clean all the drinkware"]], "driver_action_history": []}
    alone = NextStepReader(domain=teach).predict(instance).future
    assert alone[0] == Subgoal("Drinkware", "isClean")
    second = _FixedPlan(Subgoal("Plate", "isClean"), Subgoal("Cup", "isClean"))
    combined = NextStepReader(domain=teach, second_plan=second).predict(instance).future
    assert combined[:3] == (Subgoal("Cup", "isClean"), Subgoal("Cup", "isFilledWithLiquid"), Subgoal("Cup", "parentReceptacles", "CounterTop"))
    assert "Drinkware" not in {s.patient for s in combined}


def test_boiling_fills_the_pot_and_puts_the_food_in_it(teach: DomainSpec) -> None:
    instance = {"dialog_history": [["Commander", "boil the potato"]], "driver_action_history": []}
    assert NextStepReader(domain=teach).predict(instance).future == (
        Subgoal("Potato", "simbotIsBoiled"), Subgoal("Pot", "isFilledWithLiquid"), Subgoal("Potato", "parentReceptacles", "Pot"))


def test_a_dish_said_to_be_on_a_surface_is_served_where_it_stands(teach: DomainSpec) -> None:
    serving = [Subgoal("TomatoSliced", "parentReceptacles", "Plate")]
    progress = history_progress([act("Pickup", KNIFE), act("Slice", TOMATO), act("Place", COUNTER)], teach)
    assert next_steps(serving, progress, teach, {"Plate": "Cabinet"}) == (
        Subgoal("Plate", "parentReceptacles", "CounterTop"), *serving)
    assert next_steps(serving, progress, teach, {"Plate": "DiningTable"}) == tuple(serving)
    assert next_steps(serving, progress, teach, {"Plate": "Tables"}) == tuple(serving)


def test_a_dish_the_history_rinsed_and_left_in_the_sink_is_taken_out_before_it_is_served(teach: DomainSpec) -> None:
    serving = [Subgoal("TomatoSliced", "parentReceptacles", "Plate")]
    cut = [act("Pickup", KNIFE), act("Slice", TOMATO), act("Place", COUNTER)]
    rinsed = [act("Pickup", PLATE), act("Place", SINK), act("ToggleOn", FAUCET), act("ToggleOff", FAUCET)]
    assert next_steps(serving, history_progress([*cut, *rinsed], teach), teach) == (
        Subgoal("Plate", "parentReceptacles", "CounterTop"), *serving)
    # Put down on the counter after the rinse: served where it stands.
    again = [*rinsed, act("Pickup", PLATE), act("Place", COUNTER)]
    assert next_steps(serving, history_progress([*cut, *again], teach), teach) == tuple(serving)
    # On the counter before the rinse, or said to be on a table: the one just rinsed is still taken out of the sink.
    before = [act("Pickup", PLATE), act("Place", COUNTER), *rinsed]
    assert next_steps(serving, history_progress([*cut, *before], teach), teach) == (
        Subgoal("Plate", "parentReceptacles", "CounterTop"), *serving)
    assert next_steps(serving, history_progress([*cut, *rinsed], teach), teach, {"Plate": "DiningTable"}) == (
        Subgoal("Plate", "parentReceptacles", "CounterTop"), *serving)


def _segment(dialog: list[str], actions: list[dict[str, Any]], scene: dict[str, dict[str, Any]] | None = None) -> dict[str, Any]:
    """A TEACh-shaped instance: the commander's turns, the driver's history, the recorded state when it begins."""
    instance: dict[str, Any] = {"dialog_history": [["Commander", text] for text in dialog], "driver_action_history": actions}
    return instance if scene is None else {**instance, "init_state_diff": {"objects": scene}}


IN_SINK = {"parentReceptacles": [SINK, SINK.rsplit("|", 1)[0]], "isDirty": True}
IN_CABINET = {"parentReceptacles": ["Cabinet|+01.80|+00.40|-01.00"]}


def test_a_plant_is_watered_with_a_container_the_scene_shows_holding_water_in_plain_view_first(teach: DomainSpec) -> None:
    reader = NextStepReader(domain=teach)
    filled = {"Cup|+01.80|+00.40|-01.00": {**IN_CABINET, "isFilledWithLiquid": True},
              "Bowl|+00.10|+00.95|+00.00": {"parentReceptacles": [COUNTER], "isFilledWithLiquid": True}}
    assert reader.predict(_segment(["water the plant"], [], filled)).future == (
        Subgoal("Bowl", "isEmptied"), Subgoal("HousePlant", "isFilledWithLiquid"), Subgoal("Bowl", "isPickedUp"))
    # No container holds water: a dirty one in the sink is cleaned as it is filled there.
    assert reader.predict(_segment(["water the plant"], [], {"Mug|-01.00|+00.95|-01.00": IN_SINK})).future == (
        Subgoal("Mug", "isClean"), Subgoal("HousePlant", "isFilledWithLiquid"), Subgoal("Mug", "isPickedUp"))


def test_with_no_container_recorded_a_plant_is_watered_with_the_one_the_commander_names_else_one_the_scene_holds(teach: DomainSpec) -> None:
    reader = NextStepReader(domain=teach)
    unrecorded = {"Bottle|+00.10|+00.95|+00.00": {}, "Mug|+00.20|+00.95|+00.00": {}}
    assert reader.predict(_segment(["water the plant", "use the bottle"], [], unrecorded)).future == (
        Subgoal("Bottle", "isEmptied"), Subgoal("HousePlant", "isFilledWithLiquid"), Subgoal("Bottle", "isPickedUp"))
    assert reader.predict(_segment(["fill a bowl with water and pour it on the plant"], [])).future[0] == Subgoal("Bowl", "isEmptied")
    # Nothing named: the first of the domain's watering containers that the scene holds, else the domain's first.
    assert reader.predict(_segment(["water the plant"], [], unrecorded)).future == (
        Subgoal("Mug", "isEmptied"), Subgoal("HousePlant", "isFilledWithLiquid"), Subgoal("Mug", "isPickedUp"))
    assert reader.predict(_segment(["water the plant"], [])).future == (
        Subgoal("WateringCan", "isEmptied"), Subgoal("HousePlant", "isFilledWithLiquid"), Subgoal("WateringCan", "isPickedUp"))


def test_the_rules_name_the_classes_of_the_commander_s_words_in_order(teach: DomainSpec) -> None:
    assert DialogRules(teach).named(["grab the mug by the toaster", "then a bowl"]) == ["Mug", "Bowl"]


def test_the_sink_s_water_cleans_the_dirty_things_standing_in_it_which_are_taken_out_first(teach: DomainSpec) -> None:
    reader = NextStepReader(domain=teach)
    cup = {"Cup|-01.00|+00.95|-01.00": IN_SINK}
    assert reader.predict(_segment(["boil a potato"], [], cup)).future == (
        Subgoal("Cup", "isClean"), Subgoal("Potato", "simbotIsBoiled"), Subgoal("Pot", "isFilledWithLiquid"),
        Subgoal("Cup", "parentReceptacles", "CounterTop"), Subgoal("Potato", "parentReceptacles", "Pot"))
    # A rinse fills what holds liquid too; the plate the commander named is cleaned and put down as before.
    assert reader.predict(_segment(["rinse the plate"], [], {"Mug|-01.00|+00.95|-01.00": IN_SINK})).future == (
        Subgoal("Mug", "isClean"), Subgoal("Plate", "isClean"), Subgoal("Mug", "isFilledWithLiquid"),
        Subgoal("Mug", "parentReceptacles", "CounterTop"), Subgoal("Plate", "parentReceptacles", "CounterTop"))
    # What the plan names itself is no bystander, and nothing is read from a scene that does not record the sink.
    assert reader.predict(_segment(["rinse the cup"], [], cup)).future == (
        Subgoal("Cup", "isClean"), Subgoal("Cup", "isFilledWithLiquid"), Subgoal("Cup", "parentReceptacles", "CounterTop"))
    assert reader.predict(_segment(["boil a potato"], [])).future[0] == Subgoal("Potato", "simbotIsBoiled")


def test_a_dish_the_scene_shows_on_a_surface_is_served_where_it_stands(teach: DomainSpec) -> None:
    reader = NextStepReader(domain=teach)
    sliced = [act("Pickup", KNIFE), act("Slice", TOMATO), act("Place", COUNTER)]
    serve, taken_out = Subgoal("TomatoSliced", "parentReceptacles", "Plate"), Subgoal("Plate", "parentReceptacles", "CounterTop")
    on_counter = {"Plate|+00.20|+00.95|+00.00": {"parentReceptacles": [COUNTER]}}
    assert reader.predict(_segment(["put a slice of tomato on the plate"], sliced, on_counter)).future == (serve,)
    for scene in (None, {"Plate|+01.80|+00.40|-01.00": IN_CABINET}):
        assert reader.predict(_segment(["put a slice of tomato on the plate"], sliced, scene)).future == (taken_out, serve)


def test_toast_is_left_in_the_toaster_the_one_switchable_tool_only_bread_slices_have(teach: DomainSpec) -> None:
    sliced = [act("Pickup", KNIFE), act("Slice", BREAD_SLICE.rsplit("|", 1)[0])]
    future = NextStepReader(domain=teach).predict(_segment(["make a slice of toast"], sliced)).future
    assert future[:3] == (Subgoal("BreadSliced", "isCooked"), Subgoal("Knife", "parentReceptacles", "CounterTop"),
                          Subgoal("BreadSliced", "parentReceptacles", "Toaster"))


def test_a_task_sentence_that_names_the_slices_reads_as_the_slicing_family() -> None:
    assert DialogRules().read(["i'd like 2 cooked potato slices in a bowl"]) == [
        Subgoal("PotatoSliced", "isCooked"), Subgoal("PotatoSliced", "isCooked"),
        Subgoal("PotatoSliced", "parentReceptacles", "Bowl"), Subgoal("PotatoSliced", "parentReceptacles", "Bowl")]


def test_the_latest_instruction_s_step_takes_the_plan_s_steps_of_its_kind_with_it(teach: DomainSpec) -> None:
    sliced = [act("Pickup", KNIFE), act("Slice", "Potato|+00.30|+00.95|+00.20")]
    instance = {**_segment([], sliced), "dialog_history": [["Commander", "make two cooked slices of potato on a plate"],
                                                         ["Driver", "cut"], ["Commander", "we need a cooked potato slice"]]}
    future = NextStepReader(domain=teach).predict(instance).future
    assert future[:3] == (Subgoal("PotatoSliced", "isCooked"), Subgoal("PotatoSliced", "isCooked"),
                          Subgoal("Knife", "parentReceptacles", "CounterTop"))


def test_a_held_knife_is_put_down_first_when_the_run_only_moves_things(teach: DomainSpec) -> None:
    holding_knife = history_progress([act("Pickup", KNIFE), act("Slice", TOMATO)], teach)
    serving = [Subgoal("TomatoSliced", "parentReceptacles", "Plate")]
    assert next_steps(serving, holding_knife, teach) == (
        Subgoal("Knife", "parentReceptacles", "CounterTop"), Subgoal("Plate", "parentReceptacles", "CounterTop"),
        Subgoal("TomatoSliced", "parentReceptacles", "Plate"))
    # A run that cooks keeps the annotation's order: the cooking first, the knife put down with the placements.
    cooking = next_steps([Subgoal("TomatoSliced", "isCooked")], holding_knife, teach)
    assert cooking[0] == Subgoal("TomatoSliced", "isCooked") and Subgoal("Knife", "parentReceptacles", "CounterTop") in cooking[1:]


def test_a_dish_the_history_already_served_onto_is_served_where_it_stands(teach: DomainSpec) -> None:
    serving = [Subgoal("TomatoSliced", "parentReceptacles", "Plate")]
    one_served = [act("Pickup", KNIFE), act("Slice", TOMATO), act("Place", COUNTER),
                  act("Pickup", f"{TOMATO}|TomatoSliced_1"), act("Place", PLATE)]
    assert next_steps(serving, history_progress(one_served, teach), teach) == tuple(serving)
    # Never used, never placed: taken out first, as before.
    assert next_steps(serving, history_progress(one_served[:3], teach), teach)[0] == Subgoal("Plate", "parentReceptacles", "CounterTop")


POTATO = "Potato|+00.30|+00.95|+00.20"


def test_a_cooking_run_the_latest_instruction_asks_for_leaves_the_food_in_the_cookware(teach: DomainSpec) -> None:
    reader = NextStepReader(domain=teach)
    sliced = [act("Pickup", KNIFE), act("Slice", POTATO)]
    cooked, knife_down = Subgoal("PotatoSliced", "isCooked"), Subgoal("Knife", "parentReceptacles", "CounterTop")
    assert reader.predict(_segment(["cook a slice of potato"], sliced)).future[:3] == (
        cooked, knife_down, Subgoal("PotatoSliced", "parentReceptacles", "Pan"))
    # The cookware the commander names; one placement for each slice cooked.
    future = reader.predict(_segment(["cook two slices of potato", "use the pot"], sliced)).future
    assert future[:4] == (cooked, cooked, knife_down, Subgoal("PotatoSliced", "parentReceptacles", "Pot"))
    assert future[4] == Subgoal("PotatoSliced", "parentReceptacles", "Pot")
    # Cooking that the latest instruction does not ask for (it says where something is) goes on to the serving.
    told_before = {**_segment([], sliced), "dialog_history": [["Commander", "cook a slice of potato"], ["Driver", "where is the pan"],
                                                              ["Commander", "in the cabinet"]]}
    assert Subgoal("PotatoSliced", "parentReceptacles", "Pan") not in reader.predict(told_before).future


def test_the_slicing_family_cooks_what_a_later_turn_asks_for_cooked_or_toasted() -> None:
    rules = DialogRules()
    assert rules.read(["slice a potato", "we need a cooked potato slice"]) == [
        Subgoal("PotatoSliced", "isCooked"), Subgoal("PotatoSliced", "parentReceptacles", "Plate")]
    assert rules.read(["the bread needs to be sliced", "toast a slice of bread"]) == [
        Subgoal("BreadSliced", "isCooked"), Subgoal("BreadSliced", "parentReceptacles", "Plate")]
    # A later turn that cooks another food cooks nothing of this one.
    assert rules.read(["slice a tomato", "cook a slice of potato"]) == [Subgoal("TomatoSliced", "parentReceptacles", "Plate")]


def test_an_object_the_recorded_scene_shows_clean_counts_as_cleaned_once(teach: DomainSpec) -> None:
    reader = NextStepReader(domain=teach)
    sliced = [act("Pickup", KNIFE), act("Slice", TOMATO), act("Place", COUNTER)]
    dialog = ["make a plate of tomato slices", "rinse the plate first"]
    clean = {"Plate|+00.20|+00.95|+00.00": {"parentReceptacles": [COUNTER], "isDirty": False}}
    assert reader.predict(_segment(dialog, sliced, clean)).future == (Subgoal("TomatoSliced", "parentReceptacles", "Plate"),)
    assert reader.predict(_segment(dialog, sliced)).future[0] == Subgoal("Plate", "isClean")
    # Completed, as TEACh's annotation counts them, only where the history touches the object.
    assert Subgoal("Plate", "isClean") not in reader.predict(_segment(dialog, sliced, clean)).completed
    moved = [*sliced, act("Pickup", "Plate|+00.20|+00.95|+00.00"), act("Place", COUNTER)]
    assert Subgoal("Plate", "isClean") in reader.predict(_segment(dialog, moved, clean)).completed
    # The history's own rinse of the plate is the one the scene records clean: counted once.
    rinsed = history_progress([act("Pickup", PLATE), act("Place", SINK), act("ToggleOn", FAUCET)], teach)
    scene = (SceneObject("Plate", ("SinkBasin",), dirty=False), SceneObject("Mug", (), dirty=True))
    assert with_recorded_cleaning(rinsed, scene) == rinsed
    assert with_recorded_cleaning(rinsed, (*scene, SceneObject("Plate", (), dirty=False))).achieved[0] == Subgoal("Plate", "isClean")


def test_a_rinse_of_the_mug_said_after_the_coffee_task_cleans_it_first() -> None:
    rules = DialogRules()
    coffee = Subgoal("Mug", "simbotIsFilledWithCoffee")
    assert rules.read(["we need a cup of coffee", "rinse the mug", "in the sink"]) == [Subgoal("Mug", "isClean"), coffee]
    # A rinse of another dish, or none, leaves the coffee alone.
    assert rules.read(["we need a cup of coffee", "then rinse the plate"]) == [coffee]
    assert rules.read(["we need a cup of coffee", "the mug is on the shelf"]) == [coffee]


def test_of_two_slices_toasted_in_the_one_slot_toaster_one_is_left_there_and_one_put_down(teach: DomainSpec) -> None:
    sliced = [act("Pickup", KNIFE), act("Slice", BREAD_SLICE.rsplit("|", 1)[0])]
    toasted, put_down = Subgoal("BreadSliced", "parentReceptacles", "Toaster"), Subgoal("BreadSliced", "parentReceptacles", "CounterTop")
    two = NextStepReader(domain=teach).predict(_segment(["toast two slices of bread"], sliced)).future
    assert two[:5] == (Subgoal("BreadSliced", "isCooked"), Subgoal("BreadSliced", "isCooked"),
                       Subgoal("Knife", "parentReceptacles", "CounterTop"), toasted, put_down)
    one = NextStepReader(domain=teach).predict(_segment(["make a slice of toast"], sliced)).future
    assert toasted in one and put_down not in one
