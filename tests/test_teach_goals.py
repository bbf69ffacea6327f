"""TEACh's goal conditions of the EDH fixture, counted by hand.

state_changes of the fixture give 11 components (2 conditions each, 1 for an objectType change):
the mug's isDirty, simbotPickedUp, simbotLastParentReceptacle, simbotIsFilledWithWater and
simbotIsFilledWithCoffee (isFilledWithLiquid is overridden by the simbot ones): 5 x 2; the faucet's isToggled: 2;
the knife's isPickedUp and last parent: 2 x 2; the tomato slices' objectType (count 2, 1 condition): 2, their
simbotPickedUp and last parent: 2 x 2. Total 22. At the start each mug, faucet and knife component has only its
objectType met (8), and no tomato slice exists yet (the whole tomato earns nothing): 8 of 22.
"""

from __future__ import annotations

from dataclasses import replace

import pytest

from danli_plan.domain import DomainSpec
from danli_plan.teach.edh import load_edh
from danli_plan.teach.goals import (
    GoalComponent,
    count_goal_conditions,
    episode_score,
    goal_components,
    teach_records,
)
from danli_plan.teach.importer import import_edh
from danli_plan.world import Agent, Instance, WorldState
from tests.helpers.teach_edh import KITCHEN, TOMATO


@pytest.fixture(scope="module")
def setup(teach: DomainSpec):
    edh = load_edh(KITCHEN, teach.ontology)
    return edh, import_edh(edh, teach), goal_components(edh.state_changes)


def test_components_one_per_changed_property_with_overrides(setup) -> None:
    _, _, components = setup
    keys = {(c.object_type, c.prop, c.count) for c in components}
    assert ("Mug", "isFilledWithLiquid", 1) not in keys
    assert ("TomatoSliced", "objectType", 2) in keys and ("TomatoSliced", "simbotPickedUp", 1) in keys
    assert ("Knife", "isPickedUp", 1) in keys and ("Faucet", "isToggled", 1) in keys
    assert len(components) == 11
    last = next(c for c in components if c.object_type == "Mug" and c.prop == "simbotLastParentReceptacle")
    assert last.conditions == {"objectType": "Mug", "simbotLastParentReceptacle": "CoffeeMachine"}


def _final(scene) -> tuple[WorldState, dict[str, str], set[str]]:
    """The fixture's kitchen after the future: clean mug with coffee in the machine, faucet off, knife on the
    counter, the tomato cut in two and one slice on the plate."""
    world = scene.world
    changed = {
        "Mug_0": replace(world.by_id["Mug_0"], parents=("CoffeeMachine_0",),
                         states={"isDirty": False, "isFilledWithLiquid": True, "simbotIsFilledWithWater": True, "simbotIsFilledWithCoffee": True}),
        "Faucet_0": replace(world.by_id["Faucet_0"], states={"isToggled": False}),
        "Knife_0": replace(world.by_id["Knife_0"], parents=("CounterTop_0",)),
        "Tomato_0": replace(world.by_id["Tomato_0"], states={"isSliced": True}),
    }
    slices = (Instance("TomatoSliced_0", "TomatoSliced", parents=("CounterTop_0",)),
              Instance("TomatoSliced_1", "TomatoSliced", parents=("Plate_0",)))
    final = WorldState(tuple(changed.get(i.id, i) for i in world.instances) + slices, Agent(world.agent.position, 0.0, None))
    ids = {**scene.object_ids, "TomatoSliced_0": f"{TOMATO}|TomatoSliced_0", "TomatoSliced_1": f"{TOMATO}|TomatoSliced_1"}
    return final, ids, {"Knife_0", "Mug_0", "TomatoSliced_1"}


def test_counts_at_the_start_are_the_file_s(setup, teach: DomainSpec) -> None:
    edh, scene, components = setup
    count = count_goal_conditions(components, teach_records(scene.world, scene.object_ids, scene.picked_up, teach.ontology))
    assert (count.total, count.satisfied, count.success) == (22, 8, False) == (edh.expected_init_total, edh.expected_init_satisfied, False)


def test_all_met_after_the_future(setup, teach: DomainSpec) -> None:
    _, scene, components = setup
    final, ids, picked = _final(scene)
    count = count_goal_conditions(components, teach_records(final, ids, picked, teach.ontology))
    assert (count.total, count.satisfied, count.success) == (22, 22, True)


def test_partial_progress_and_metrics(setup, teach: DomainSpec) -> None:
    """Only the mug done and the faucet off: 10 + 2 + the knife's 2 objectType conditions = 14 of 22;
    GC = 1 - (22 - 14) / (22 - 8) = 6/14."""
    _, scene, components = setup
    final, ids, _ = _final(scene)
    undone = {"Knife_0": scene.world.by_id["Knife_0"], "Tomato_0": scene.world.by_id["Tomato_0"]}
    partial = WorldState(tuple(undone.get(i.id, i) for i in final.instances if not i.id.startswith("TomatoSliced")),
                         Agent(None, 0.0, "Knife_0"))
    start = teach_records(scene.world, scene.object_ids, scene.picked_up, teach.ontology)
    end = teach_records(partial, ids, {"Knife_0", "Mug_0"}, teach.ontology)
    assert count_goal_conditions(components, end).satisfied == 14
    score = episode_score(components, start, end, reference_length=15, agent_length=30)
    assert score.goal_condition_success == pytest.approx(6 / 14)
    assert not score.success and score.path_length_weight == pytest.approx(0.5)


def test_sink_and_basin_stand_for_each_other_and_slices_count_wholes(teach: DomainSpec) -> None:
    basin = {"objectId": "Sink|+00.00|+00.90|+00.00|SinkBasin", "objectType": "SinkBasin", "simbotObjectClass": ["SinkBasin", "Sink"]}
    plate = {"objectId": "Plate|+00.00|+00.90|+00.00", "objectType": "Plate", "simbotLastParentReceptacle": basin["objectId"]}
    placed = GoalComponent("Plate", "simbotLastParentReceptacle", "Sink|+01.00|+00.90|+00.00", 1)
    assert count_goal_conditions([placed], [basin, plate]).satisfied == 2
    whole = {"objectId": "Apple|+00.00|+00.90|+00.00", "objectType": "Apple"}
    sliced = GoalComponent("AppleSliced", "objectType", "AppleSliced", 3)
    # a whole that could become the slices makes TEACh check a single instance; it earns nothing itself
    assert (count_goal_conditions([sliced], [whole]).total, count_goal_conditions([sliced], [whole]).satisfied) == (3, 0)


def test_a_run_in_the_simulator_is_scored_like_teach(teach: DomainSpec) -> None:
    """The simulator names slices `TomatoSliced_from_Tomato_0_<n>`; they get the objectIds AI2-THOR gives."""
    from danli_plan.teach.pipeline import read_instance, score_run
    read = read_instance(KITCHEN, teach)
    final, _, _ = _final(read.scene)
    renamed = {"TomatoSliced_0": "TomatoSliced_from_Tomato_0_1", "TomatoSliced_1": "TomatoSliced_from_Tomato_0_2"}
    final = WorldState(tuple(replace(i, id=renamed.get(i.id, i.id)) for i in final.instances), final.agent)
    score = score_run(read, final, {"Mug_0", "TomatoSliced_from_Tomato_0_2"}, agent_length=15, domain=teach)
    assert (score.init_total, score.init_satisfied, score.final_total, score.final_satisfied) == (22, 8, 22, 22)
    assert score.success and score.goal_condition_success == 1.0 and score.path_length_weight == 1.0


def test_a_sliced_whole_stays_and_its_new_slices_carry_its_last_parent(teach: DomainSpec) -> None:
    world = WorldState((
        Instance("CounterTop_0", "CounterTop", centroid=(0.0, 0.9, 0.0)),
        Instance("Tomato_0", "Tomato", states={"isSliced": True}, parents=("CounterTop_0",), centroid=(0.1, 0.95, 0.0)),
        Instance("TomatoSliced_from_Tomato_0_1", "TomatoSliced", parents=("CounterTop_0",), centroid=(0.1, 0.95, 0.0)),
    ), Agent((1.0, 0.9, 0.0)))
    ids = {"CounterTop_0": "CounterTop|+00.00|+00.90|+00.00", "Tomato_0": "Tomato|+00.10|+00.95|+00.00"}
    records = {r["objectId"]: r for r in teach_records(world, ids, (), teach.ontology)}
    assert records["Tomato|+00.10|+00.95|+00.00"]["isSliced"] is True
    piece = records["Tomato|+00.10|+00.95|+00.00|TomatoSliced_0"]
    assert piece["simbotLastParentReceptacle"] == "CounterTop|+00.00|+00.90|+00.00" and "simbotPickedUp" not in piece
    left_out = teach_records(world, ids, (), teach.ontology, include_sliced=False)
    assert "Tomato|+00.10|+00.95|+00.00" not in {r["objectId"] for r in left_out}
