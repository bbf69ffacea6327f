"""The compiler's passes: pruning, candidates, dummies, potential slices, facts and goals."""

from __future__ import annotations

from danli_plan.compiler import compile_problem
from danli_plan.pddl import writer
from danli_plan.pddl.syntax import Atom
from danli_plan.planning import plan_subgoals
from danli_plan.subgoal import parse_subgoal
from tests.helpers.worlds import KITCHEN_CORNER, obj, world


def compile_(teach, w, *goals, prune=True):
    return compile_problem(teach, w, [s for g in goals for s in parse_subgoal(g)], prune=prune)


def test_pruning_keeps_patient_tools_and_parents(teach) -> None:
    compiled = compile_(teach, world(teach, *KITCHEN_CORNER), "Mug simbotIsFilledWithCoffee")
    kept = compiled.explanation.kept
    assert set(kept) == {"Mug_0", "Cabinet_0", "SinkBasin_0", "Faucet_0", "CoffeeMachine_0", "CounterTop_0"}
    assert kept["Cabinet_0"] == "holds Mug_0"
    assert compiled.explanation.pruned == {"Apple_0": "no subgoal needs its class"}
    assert "apple_0" not in compiled.problem.objects


def test_no_prune_keeps_everything(teach) -> None:
    compiled = compile_(teach, world(teach, *KITCHEN_CORNER), "Mug isClean", prune=False)
    assert compiled.kept_instances == len(KITCHEN_CORNER)


def test_dummy_for_unseen_tool_is_searchable(teach) -> None:
    w = world(teach, obj("CounterTop_0"), obj("Mug_0", parents=("CounterTop_0",)), obj("SinkBasin_0"), obj("Faucet_0"))
    compiled = compile_(teach, w, "Mug simbotIsFilledWithCoffee")
    assert "CoffeeMachine_dummy" in compiled.explanation.dummies
    init = compiled.problem.init
    assert Atom("isdummy", ("coffeemachine_dummy",)) in init
    assert Atom("isobserved", ("coffeemachine_dummy",)) not in init
    assert compiled.problem.numeric[Atom("distance", ("start", "coffeemachine_dummy"))] == teach.unknown_distance


def test_satisfied_instances_are_not_candidates(teach) -> None:
    w = world(teach, obj("CounterTop_0"), obj("Mug_0", parents=("CounterTop_0",)), obj("SinkBasin_0"), obj("Faucet_0"))
    compiled = compile_(teach, w, "Mug isClean")
    assert compiled.explanation.excluded == {"Mug_0": "already satisfies `Mug isClean`"}
    assert "Mug_dummy" in compiled.explanation.dummies
    assert Atom("isdirty", ("mug_dummy",)) in compiled.problem.init, "a dummy patient still needs the work"
    assert "mug_0" not in writer.formula(compiled.problem.goal)


def test_potential_slices_before_slicing(teach) -> None:
    w = world(teach, obj("CounterTop_0"), obj("Bread_0", parents=("CounterTop_0",)), obj("Knife_0", parents=("CounterTop_0",)),
              obj("Toaster_0", parents=("CounterTop_0",)))
    compiled = compile_(teach, w, "Bread isSliced", "2 BreadSliced isCooked")
    slices = [i for i in compiled.explanation.dummies if i.startswith("BreadSliced_from_Bread_0")]
    assert len(slices) == 2
    assert Atom("sliceof", ("breadsliced_from_bread_0_1", "bread_0")) in compiled.problem.init
    assert Atom("isdummy", ("breadsliced_from_bread_0_1",)) not in compiled.problem.init


def test_two_of_a_kind_need_two_instances(teach) -> None:
    w = world(teach, obj("CounterTop_0"), obj("BreadSliced_0", parents=("CounterTop_0",)), obj("BreadSliced_1", parents=("CounterTop_0",)),
              obj("Toaster_0", parents=("CounterTop_0",)))
    goal = writer.formula(compile_(teach, w, "2 BreadSliced isCooked").problem.goal)
    assert goal == "(or (and (iscooked breadsliced_0) (iscooked breadsliced_1)))"


def test_derived_facts_and_links(teach) -> None:
    w = world(teach, obj("StoveBurner_0", (1, 1)), obj("StoveBurner_1", (2, 1)), obj("StoveKnob_0", (1.1, 1.2)), obj("StoveKnob_1", (2.1, 1.2)),
              obj("Pot_0", (1, 1), ("StoveBurner_0",)), obj("Potato_0", (3, 3)), obj("SinkBasin_0", (4, 4)),
              obj("Faucet_0", (4, 4.2), isToggled=True),
              obj("Cabinet_0", (5, 5), isOpen=False), obj("Bowl_0", (5, 5), ("Cabinet_0",)))
    init = compile_(teach, w, "Potato simbotIsBoiled", prune=False).problem.init
    assert Atom("controls", ("stoveknob_0", "stoveburner_0")) in init
    assert Atom("controls", ("stoveknob_1", "stoveburner_1")) in init
    assert Atom("istoggleable", ("stoveburner_0",)) not in init, "a burner with a knob is switched by the knob"
    assert Atom("slotfree", ("stoveburner_0",)) not in init and Atom("slotfree", ("stoveburner_1",)) in init
    assert Atom("waterrunning", ("sinkbasin_0",)) in init
    assert Atom("isblocked", ("bowl_0",)) in init
    assert Atom("handempty", ()) in init


def test_a_faucet_feeds_the_nearest_sink_and_the_nearest_basin(teach) -> None:
    # a perceived sink box whose centre lies nearer the faucet than its basin's, the basin not found in it
    w = world(teach, obj("Sink_0", (4, 4.1)), obj("SinkBasin_0", (4, 3.8)), obj("SinkBasin_1", (9, 9)), obj("Sink_1", (8, 9)),
              obj("Faucet_0", (4, 4.2), isToggled=True))
    init = compile_(teach, w, "Mug isClean", prune=False).problem.init
    assert Atom("feeds", ("faucet_0", "sink_0")) in init and Atom("feeds", ("faucet_0", "sinkbasin_0")) in init
    assert Atom("feeds", ("faucet_0", "sinkbasin_1")) not in init and Atom("feeds", ("faucet_0", "sink_1")) not in init


def test_held_object_and_free_surface(teach) -> None:
    w = world(teach, obj("CounterTop_0", (3, 3)), obj("Apple_0"), obj("Plate_0", (1, 1), ("CounterTop_0",)), holding="Apple_0")
    compiled = compile_(teach, w, "Plate isClean")
    assert compiled.explanation.kept["Apple_0"] == "held by the agent"
    assert Atom("ispickedup", ("apple_0",)) in compiled.problem.init
    assert Atom("handempty", ()) not in compiled.problem.init


def test_special_patient_expands_to_parts(teach) -> None:
    w = world(teach, obj("CounterTop_0"), obj("Plate_0", parents=("CounterTop_0",)), obj("BreadSliced_0", parents=("CounterTop_0",)),
              obj("Toaster_0", parents=("CounterTop_0",)), obj("SinkBasin_0"), obj("Faucet_0"))
    goal = writer.formula(compile_(teach, w, "PlateOfToast isClean").problem.goal)
    assert "(iscooked breadsliced_0)" in goal and "(parentreceptacles breadsliced_0 plate_0)" in goal
    assert "(not (isdirty plate_0))" in goal


def test_served_food_goes_on_a_clean_dish_and_the_sink_stays_in_the_problem_to_rinse_one(teach) -> None:
    w = world(teach, obj("CounterTop_0"), obj("Plate_0", (1.0, 1.0), ("CounterTop_0",), isDirty=True),
              obj("Plate_1", (3.0, 1.0), ("CounterTop_0",), isDirty=False), obj("BreadSliced_0", parents=("CounterTop_0",)),
              obj("SinkBasin_0", (0.5, 1.2)), obj("Faucet_0", (0.5, 1.4), isToggled=False))
    compiled = compile_(teach, w, "BreadSliced parentReceptacles Plate")
    goal = writer.formula(compiled.problem.goal)
    assert "(not (isdirty plate_1))" in goal and "(not (isdirty plate_0))" in goal
    assert {"SinkBasin_0", "Faucet_0"} <= set(compiled.explanation.kept)
    mug = writer.formula(compile_(teach, w, "Mug parentReceptacles Plate").problem.goal)
    assert "isdirty" not in mug  # only food is served on a clean dish


def test_toast_with_only_a_dirty_plate_is_served_after_rinsing_it(teach) -> None:
    w = world(teach, obj("CounterTop_0"), obj("Plate_0", (1.0, 1.0), ("CounterTop_0",), isDirty=True),
              obj("BreadSliced_0", parents=("CounterTop_0",), isCooked=True),
              obj("SinkBasin_0", (0.5, 1.2)), obj("Faucet_0", (0.5, 1.4), isToggled=False))
    result, _ = plan_subgoals(teach, w, parse_subgoal("BreadSliced parentReceptacles Plate"), planner="fast-downward-first")
    assert result.solved  # validated against the goal, which asks for the plate clean
    assert any(str(step).startswith("(ToggleOn Faucet_0") for step in result.plan)


def test_instance_patient_for_recovery(teach) -> None:
    w = world(teach, obj("CounterTop_0"), obj("SinkBasin_0"), obj("Plate_0", parents=("SinkBasin_0",)))
    goal = writer.formula(compile_(teach, w, "SinkBasin_0 isClear").problem.goal)
    assert "(not (parentreceptacles plate_0 sinkbasin_0))" in goal


def test_potential_slices_serve_every_subgoal_that_needs_them(teach) -> None:
    w = world(teach, obj("CounterTop_0"), obj("Bread_0", parents=("CounterTop_0",)), obj("Knife_0", parents=("CounterTop_0",)),
              obj("Toaster_0", parents=("CounterTop_0",)), obj("Plate_0", parents=("CounterTop_0",)))
    goal = writer.formula(compile_(teach, w, "BreadSliced isCooked", "BreadSliced parentReceptacles Plate").problem.goal)
    assert "(iscooked breadsliced_from_bread_0_1)" in goal
    assert "(parentreceptacles breadsliced_from_bread_0_1 plate_0)" in goal


def test_derived_rules_apply_until_nothing_changes() -> None:
    from danli_plan.compiler.facts import derive_all
    from danli_plan.domain import LiteralTemplate, Rule

    rules = (Rule(LiteralTemplate.parse("isBlocked ?x", ""), (LiteralTemplate.parse("parentReceptacles ?x ?c", ""),
                                                             LiteralTemplate.parse("isBlocked ?c", ""))),)
    atoms = {Atom("parentreceptacles", ("screw_0", "box_0")), Atom("parentreceptacles", ("box_0", "drawer_0")), Atom("isblocked", ("drawer_0",))}
    derived = derive_all(rules, set(atoms), ["screw_0", "box_0", "drawer_0"])
    assert Atom("isblocked", ("screw_0",)) in derived and Atom("isblocked", ("box_0",)) in derived
