"""Coreference of placements: one receptacle for all only where the dialog says so (or a dish the parts gather
on), any instance otherwise, the dialog's "next to" for the first, and the clean dish a later placement needs."""

from __future__ import annotations

from danli_plan.agent.coreference import Coreference
from danli_plan.agent.memory import WorldMemory
from danli_plan.agent.shared_destinations import shared_destinations
from danli_plan.subgoal import Subgoal
from danli_plan.world import Instance


def _memory(*instances: Instance) -> WorldMemory:
    memory = WorldMemory()
    memory.instances.update({i.id: i for i in instances})
    return memory


def test_the_dialog_says_which_receptacle_class_one_instance_takes_and_what_it_is_near(teach) -> None:
    dialog = [("Commander", "can you gather the vases in one cabinet?"), ("Commander", "put 2 vases in the cabinet"),
              ("Commander", "the cabinet is next to the coffee machine")]
    assert shared_destinations(dialog, teach.ontology) == {"Cabinet": ("CoffeeMachine",)}
    assert shared_destinations([("Commander", "all the forks should go in the same drawer")], teach.ontology) == {"Drawer": ()}
    assert shared_destinations([("Commander", "place every book on any countertop"), ("Commander", "books go on the countertop")],
                               teach.ontology) == {}
    assert shared_destinations([("Commander", "put the mug by the sink on one shelf")], teach.ontology) == {"Shelf": ()}, \
        "a class named before the shared one is not what it is near"


def test_a_fixed_receptacle_is_kept_for_later_placements_only_where_the_dialog_says_one_takes_all(teach) -> None:
    memory = _memory(Instance("Fork_0", "Fork", parents=("Drawer_2",)), Instance("Drawer_2", "Drawer"), Instance("Fork_1", "Fork"))
    placement = Subgoal("Fork", "parentReceptacles", "Drawer")
    one = Coreference(teach, {"Drawer": ()})
    one.record(placement, frozenset({"Fork_0"}), memory)
    assert one.bind(placement, memory) == Subgoal("Fork", "parentReceptacles", "Drawer_2")
    anywhere = Coreference(teach)
    anywhere.record(placement, frozenset({"Fork_0"}), memory)
    assert anywhere.bind(placement, memory) == placement, "any drawer: a fork already in another one stays there"


def test_a_dish_the_parts_gather_on_is_kept_without_the_dialog_saying_so(teach) -> None:
    memory = _memory(Instance("LettuceSliced_0", "LettuceSliced", parents=("Plate_1",)), Instance("Plate_1", "Plate", states={"isDirty": False}),
                     Instance("Plate_2", "Plate", states={"isDirty": False}))
    coref = Coreference(teach)
    coref.record(Subgoal("LettuceSliced", "parentReceptacles", "Plate"), frozenset({"LettuceSliced_0"}), memory)
    assert coref.bind(Subgoal("TomatoSliced", "parentReceptacles", "Plate"), memory).destination == "Plate_1"


def test_the_first_placement_to_a_shared_class_goes_to_the_instance_near_what_the_dialog_names(teach) -> None:
    memory = _memory(Instance("Cabinet_0", "Cabinet", centroid=(0.3, 0.4, 0.3)), Instance("Cabinet_4", "Cabinet", centroid=(2.2, 0.4, 0.3)),
                     Instance("CoffeeMachine_0", "CoffeeMachine", centroid=(2.0, 1.0, 0.25)), Instance("Vase_0", "Vase"))
    placement = Subgoal("Vase", "parentReceptacles", "Cabinet")
    assert Coreference(teach, {"Cabinet": ("CoffeeMachine",)}).bind(placement, memory).destination == "Cabinet_4"
    assert Coreference(teach, {"Cabinet": ()}).bind(placement, memory) == placement, "nothing named near: the planner picks one"


def test_a_dish_carried_before_food_goes_on_it_must_be_clean(teach) -> None:
    carry = Subgoal("Plate", "parentReceptacles", "DiningTable")
    coref = Coreference(teach)
    assert coref.needed_state(carry, (Subgoal("LettuceSliced", "parentReceptacles", "Plate"),)) == Subgoal("Plate", "isClean")
    assert coref.needed_state(carry, (Subgoal("Mug", "parentReceptacles", "DiningTable"),)) is None
    assert coref.needed_state(carry, ()) is None
    serve = (Subgoal("LettuceSliced", "parentReceptacles", "Plate"),)
    assert coref.needed_state(Subgoal("Plate_1", "parentReceptacles", "DiningTable"), serve) is None, "an instance is what it is"


def test_a_dish_known_clean_is_the_one_carried(teach) -> None:
    memory = _memory(Instance("Plate_1", "Plate", states={"isDirty": True}, centroid=(0.5, 0.9, 0.5)),
                     Instance("Plate_0", "Plate", states={"isDirty": False}, centroid=(3.0, 0.8, 3.0)), Instance("Plate_2", "Plate"))
    coref = Coreference(teach)
    assert coref.ready(Subgoal("Plate", "isClean"), memory), "Plate_0 is seen clean (Plate_2's state is unknown)"
    assert coref.bind(Subgoal("Plate", "parentReceptacles", "DiningTable"), memory).patient == "Plate_0"
    dirty = _memory(Instance("Plate_1", "Plate", states={"isDirty": True}))
    assert not Coreference(teach).ready(Subgoal("Plate", "isClean"), dirty), "none known clean: the agent cleans one first"


def test_with_ids_of_the_perception_the_history_binds_the_perceived_instance_where_its_object_was(teach) -> None:
    """The history's `Plate_1` is the environment's; the perception calls another plate `Plate_1`, and the
    history's one `Plate_0` (it stands where the environment's Plate_1 stood at the start)."""
    start = {"Plate_1": Instance("Plate_1", "Plate", centroid=(2.0, 0.9, 1.0)), "Knife_0": Instance("Knife_0", "Knife", centroid=(5.0, 0.9, 0.0))}
    memory = _memory(Instance("Plate_1", "Plate", centroid=(0.5, 0.9, 4.0)), Instance("LettuceSliced_2", "LettuceSliced", parents=("Plate_0",)))
    coref = Coreference(teach)
    coref.seed((Subgoal("LettuceSliced", "parentReceptacles", "Plate"),), ("Knife_0", "Plate_1"), start)
    later = Subgoal("TomatoSliced", "parentReceptacles", "Plate")
    assert coref.bind(later, memory) == later, "the history's plate is not seen yet: it binds nothing"
    memory.instances["Plate_0"] = Instance("Plate_0", "Plate", centroid=(2.1, 0.92, 1.05))
    assert coref.bind(later, memory).destination == "Plate_0"


def test_when_the_instance_meant_is_lost_any_instance_with_the_earlier_subgoal_done_will_do(teach) -> None:
    memory = _memory(Instance("BreadSliced_2", "BreadSliced", states={"isCooked": True}), Instance("Plate_0", "Plate"))
    coref = Coreference(teach)
    coref.record(Subgoal("BreadSliced", "isCooked"), frozenset({"BreadSliced_2"}), memory)
    serve = Subgoal("BreadSliced", "parentReceptacles", "Plate")
    assert coref.bind(serve, memory).patient == "BreadSliced_2"
    assert coref.loose(serve) == Subgoal("Toast", "parentReceptacles", "Plate"), "the toast, not any slice of bread"
    assert coref.loose(Subgoal("Mug", "parentReceptacles", "DiningTable")) == Subgoal("Mug", "parentReceptacles", "DiningTable")
    assert coref.loose(Subgoal("BreadSliced_2", "parentReceptacles", "Plate_0")).patient == "BreadSliced_2"


def test_a_patient_already_on_its_destination_is_passed_over_whatever_the_destination_seems(teach) -> None:
    """The history toasted two slices and served one on the plate; a frame shows the plate dirty (a noisy
    estimator), so serving the toast there does not `hold`: the toast on the plate is done all the same, and the
    next placement binds the other toast."""
    memory = _memory(Instance("BreadSliced_1", "BreadSliced", states={"isCooked": True}, parents=("Toaster_0",)),
                     Instance("BreadSliced_2", "BreadSliced", states={"isCooked": True}, parents=("Plate_0",)),
                     Instance("Plate_0", "Plate", states={"isDirty": True}), Instance("Toaster_0", "Toaster"))
    coref = Coreference(teach)
    toasted = Subgoal("BreadSliced", "isCooked")
    coref.record(toasted, frozenset({"BreadSliced_1"}), memory)
    coref.record(toasted, frozenset({"BreadSliced_2"}), memory)
    assert coref.bind(Subgoal("BreadSliced", "parentReceptacles", "Plate"), memory).patient == "BreadSliced_1"
