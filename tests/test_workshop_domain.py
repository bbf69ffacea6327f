"""The workshop domain (domains/workshop): a second domain that is data only, planned end to end.

Plans are checked against what a person would do: search before using what nobody has seen, open the
toolbox before taking a tool out, switch the charger on to charge, clear a full charger, charge a cordless
drill before screwing with it; and pruning drops the clutter of the large workshop.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest

from danli_plan.compiler import compile_problem
from danli_plan.domain import DomainSpec, load_domain
from danli_plan.plan import parse_plan
from danli_plan.planning import plan_subgoals
from danli_plan.subgoal import parse_subgoal
from danli_plan.validate import validate_plan
from danli_plan.world import WorldState
from danli_plan.world_io import load_world, world_from_dict

ROOT = Path(__file__).resolve().parent.parent
DOMAIN = ROOT / "domains" / "workshop"
EXAMPLES = DOMAIN / "examples"


@pytest.fixture(scope="module")
def workshop() -> DomainSpec:
    return load_domain(DOMAIN)


def example(domain: DomainSpec, name: str) -> WorldState:
    return load_world(EXAMPLES / name, domain.ontology)


def plan(domain: DomainSpec, w: WorldState, *goals: str):
    result, compiled = plan_subgoals(domain, w, [s for g in goals for s in parse_subgoal(g)])
    assert result.solved, result.message
    return [f"{s.action} {' '.join(s.args)}" for s in result.plan], result, compiled


def index(steps: list[str], prefix: str) -> int:
    return next(n for n, s in enumerate(steps) if s.startswith(prefix))


def obj(ident: str, pos: tuple[float, float] = (1.0, 1.0), parents: tuple[str, ...] = (), **states: bool) -> dict[str, Any]:
    return {"id": ident, "class": ident.split("_")[0], "centroid": [pos[0], 0.9, pos[1]], "size": [0.2, 0.2, 0.2],
            "parents": list(parents), "states": states}


def world(domain: DomainSpec, *instances: dict[str, Any]) -> WorldState:
    data = {"schema_version": 1, "domain": "workshop", "agent": {"position": [0.0, 0.9, 0.0], "heading": 0, "holding": None},
            "instances": list(instances)}
    return world_from_dict(data, domain.ontology, "<test>")


# the domain itself

def test_the_domain_is_data_only_and_loads(workshop: DomainSpec) -> None:
    assert workshop.name == "workshop"
    assert not list(DOMAIN.rglob("*.py"))
    assert len([c for c in workshop.ontology.classes.values() if not c.structural]) == 30
    assert {"goto", "search", "pickup", "place", "open", "close", "toggleon", "toggleoff", "screwon", "bolton"} == set(workshop.pddl.actions)
    assert workshop.type_of("Toolbox") == "item" and workshop.type_of("Workbench") == "fixture"
    assert {"thing", "object"} <= set(workshop.pddl.ancestors("item"))
    assert {"isCharged", "isAssembled", "isAttached", "isStored", "isPickedUp", "parentReceptacles"} <= set(workshop.predicates)
    assert set(workshop.special_patients) == {"Kit", "Enclosure", "ChargedDrone", "ReadyDrone"}


@pytest.mark.parametrize("name", ["bench.json", "workshop.json", "unseen_patient.json"])
def test_examples_load(workshop: DomainSpec, name: str) -> None:
    w = example(workshop, name)
    assert w.domain == "workshop"
    assert all(i.id.startswith(i.class_name + "_") for i in w.instances)


# the small bench

def test_bench_frame_is_assembled_with_the_screwdriver_from_the_toolbox(workshop: DomainSpec) -> None:
    steps, result, compiled = plan(workshop, example(workshop, "bench.json"), "Frame isAssembled")
    assert steps[-1].startswith("ScrewOn Frame_0 Panel_0 Screw_") and steps[-1].endswith(" Screwdriver_0 Workbench_0")
    assert index(steps, "Open Toolbox_0") < index(steps, "Pickup Screwdriver_0")
    assert index(steps, "Place Frame_0 Workbench_0") < len(steps) - 1
    assert index(steps, "Place Panel_0 Frame_0") < len(steps) - 1
    assert not compiled.explanation.dummies
    assert "Mug_0" in compiled.explanation.pruned and "Phone_0" in compiled.explanation.pruned
    assert result.kept_objects < result.total_objects == 16


def test_bench_phone_is_charged_on_the_charger_switched_on(workshop: DomainSpec) -> None:
    steps, result, _ = plan(workshop, example(workshop, "bench.json"), "Phone isCharged")
    assert "ToggleOn Charger_0" in steps and "Place Phone_0 Charger_0" in steps
    assert index(steps, "Pickup Phone_0") < index(steps, "Place Phone_0 Charger_0")
    assert result.kept_objects == 4


def test_bench_kit_is_brought_to_the_bench_without_unpacking(workshop: DomainSpec) -> None:
    steps, _, _ = plan(workshop, example(workshop, "bench.json"), "Kit parentReceptacles Workbench")
    assert steps == ["Goto start Toolbox_0", "Pickup Toolbox_0", "Goto Toolbox_0 Workbench_0", "Place Toolbox_0 Workbench_0"]


def test_bench_phone_is_stored_in_the_drawer_and_the_drawer_closed(workshop: DomainSpec) -> None:
    steps, _, _ = plan(workshop, example(workshop, "bench.json"), "Phone isStored")
    assert index(steps, "Open Drawer_0") < index(steps, "Place Phone_0 Drawer_0")
    assert steps[-1] == "Close Drawer_0"


def test_bench_enclosure_screws_two_panels_on_and_searches_the_second(workshop: DomainSpec) -> None:
    steps, _, compiled = plan(workshop, example(workshop, "bench.json"), "Enclosure isAssembled")
    assert "Panel_dummy" in compiled.explanation.dummies  # the bench has one panel; the enclosure needs two
    screwed = [s.split() for s in steps if s.startswith("ScrewOn Frame_0 ")]
    assert len(screwed) == 2 and {s[2] for s in screwed} == {"Panel_0", "Panel_dummy"}
    assert len({s[3] for s in screwed}) == 2  # a screw each
    assert index(steps, "Search ") < index(steps, "Pickup Panel_dummy")


# the large workshop: clutter, closed storage, no screwdriver seen, an unseen wrench

def test_workshop_frame_searches_for_a_screwdriver(workshop: DomainSpec) -> None:
    steps, result, compiled = plan(workshop, example(workshop, "workshop.json"), "Frame isAssembled")
    assert "Screwdriver_dummy" in compiled.explanation.dummies
    searched = index(steps, "Search ")
    assert steps[searched].endswith(" Screwdriver_dummy")
    assert searched < index(steps, "Pickup Screwdriver_dummy")
    assert steps[-1].startswith("ScrewOn Frame_0 ") and steps[-1].endswith(" Screwdriver_dummy Workbench_1")
    assert compiled.explanation.excluded == {"Frame_1": "already satisfies `Frame isAssembled`"}
    screw = steps[-1].split()[3]
    if screw in ("Screw_0", "Screw_1", "Screw_2"):  # in the parts box in the closed drawer
        assert index(steps, "Open Drawer_2") < index(steps, f"Pickup {screw}")
    assert result.total_objects == 78 and result.kept_objects * 3 < result.total_objects
    assert not any(i.startswith(("Mug_", "Book_", "Cable_", "Tape_")) for i in compiled.explanation.kept)


def test_workshop_chassis_opens_the_toolbox_and_searches_the_unseen_wrench(workshop: DomainSpec) -> None:
    steps, result, compiled = plan(workshop, example(workshop, "workshop.json"), "Chassis isAssembled")
    assert not compiled.explanation.dummies  # the wrench is in the world state, unobserved
    assert index(steps, "Open Toolbox_0") < index(steps, "Pickup Wrench_0")
    assert index(steps, "Search ") < index(steps, "Pickup Wrench_0") and "Wrench_0" in steps[index(steps, "Search ")]
    assert steps[-1].startswith("BoltOn Chassis_0 Wheel_") and " Bolt_" in steps[-1] and steps[-1].endswith(" Wrench_0 Workbench_0")
    assert result.kept_objects * 3 < result.total_objects


def test_workshop_laptop_and_phone_are_charged_together(workshop: DomainSpec) -> None:
    steps, result, compiled = plan(workshop, example(workshop, "workshop.json"), "Laptop isCharged", "Phone isCharged")
    assert "Laptop_1" in compiled.explanation.excluded  # charged already: the other laptop is charged
    laptop, phone = index(steps, "Place Laptop_0 Charger_"), index(steps, "Place Phone_0 Charger_")
    if steps[laptop].split()[-1] == steps[phone].split()[-1]:  # one device at a time on a pad
        first, second = sorted((laptop, phone))
        taken_off = f"Pickup {steps[first].split()[1]}"
        assert taken_off in steps[first + 1:second]
    assert result.kept_objects <= 10


def test_workshop_hammer_is_put_away(workshop: DomainSpec) -> None:
    steps, _, _ = plan(workshop, example(workshop, "workshop.json"), "Hammer_2 isPutAway")
    opened = next(s for s in steps if s.startswith("Open "))
    container = opened.split()[1]
    assert index(steps, opened) < index(steps, f"Place Hammer_2 {container}")
    assert steps[-1] == f"Close {container}"


def test_workshop_kit_needs_a_screwdriver_put_into_the_toolbox(workshop: DomainSpec) -> None:
    steps, _, compiled = plan(workshop, example(workshop, "workshop.json"), "Kit parentReceptacles Workbench")
    assert "Screwdriver_dummy" in compiled.explanation.dummies
    assert index(steps, "Open Toolbox_0") < index(steps, "Place Screwdriver_dummy Toolbox_0")
    assert any(s.startswith("Place Toolbox_0 Workbench_") for s in steps)


def test_workshop_ready_drone_is_assembled_with_a_charged_battery_in_it(workshop: DomainSpec) -> None:
    steps, result, _compiled = plan(workshop, example(workshop, "workshop.json"), "ReadyDrone isPickedUp")
    assert steps[-1] == "Pickup Drone_0"
    assert any(s.startswith("ScrewOn Drone_0 Propeller_") for s in steps)
    placed = index(steps, "Place Battery_")
    battery = steps[placed].split()[1]
    assert f"Place {battery} Drone_0" in steps
    charged_on = [n for n, s in enumerate(steps) if s.startswith(f"Place {battery} Charger_")]
    assert charged_on and charged_on[0] < steps.index(f"Place {battery} Drone_0")
    assert result.kept_objects * 3 < result.total_objects


# the patients themselves unseen

def test_unseen_drone_is_a_dummy_patient_found_then_charged(workshop: DomainSpec) -> None:
    steps, _, compiled = plan(workshop, example(workshop, "unseen_patient.json"), "Drone isCharged")
    assert list(compiled.explanation.dummies) == ["Drone_dummy"]
    assert index(steps, "Search ") < index(steps, "Pickup Drone_dummy") < index(steps, "Place Drone_dummy Charger_0")
    assert "ToggleOn Charger_0" in steps


def test_unseen_phone_in_the_closed_drawer(workshop: DomainSpec) -> None:
    steps, result, compiled = plan(workshop, example(workshop, "unseen_patient.json"), "Phone isCharged")
    assert not compiled.explanation.dummies
    assert index(steps, "Open Drawer_0") < index(steps, "Pickup Phone_0")
    assert index(steps, "Search ") < index(steps, "Pickup Phone_0") and steps[index(steps, "Search ")].endswith(" Phone_0")
    assert "ToggleOn Charger_0" in steps and "Place Phone_0 Charger_0" in steps
    assert result.kept_objects == 4


def test_unseen_laptop_is_searched_for(workshop: DomainSpec) -> None:
    steps, _, _ = plan(workshop, example(workshop, "unseen_patient.json"), "Laptop isPickedUp")
    assert steps == ["Search start Laptop_0", "Pickup Laptop_0"]


def test_unseen_drone_is_assembled_at_the_workbench(workshop: DomainSpec) -> None:
    steps, _, compiled = plan(workshop, example(workshop, "unseen_patient.json"), "Drone isAssembled")
    assert "Drone_dummy" in compiled.explanation.dummies
    assert steps[-1] == "ScrewOn Drone_dummy Propeller_0 Screw_0 Screwdriver_0 Workbench_0"
    assert index(steps, "Search ") < index(steps, "Place Drone_dummy Workbench_0")


# small worlds for one rule each

def test_a_cordless_drill_is_charged_before_screwing(workshop: DomainSpec) -> None:
    w = world(workshop, obj("Workbench_0", (1, 1)), obj("Frame_0", (1, 1), ("Workbench_0",)), obj("Panel_0", (1, 1), ("Workbench_0",)),
              obj("Screw_0", (1, 1), ("Workbench_0",)), obj("PowerDrill_0", (2, 1), ("Workbench_0",)),
              obj("Desk_0", (0, 2)), obj("Charger_0", (0, 2), ("Desk_0",), isToggled=False))
    steps, _, compiled = plan(workshop, w, "Frame isAssembled")
    assert not compiled.explanation.dummies  # the drill is a screw tool: no screwdriver is searched for
    assert steps[-1] == "ScrewOn Frame_0 Panel_0 Screw_0 PowerDrill_0 Workbench_0"
    assert index(steps, "Place PowerDrill_0 Charger_0") < len(steps) - 1
    assert "ToggleOn Charger_0" in steps


def test_a_charger_that_is_on_is_not_switched_again(workshop: DomainSpec) -> None:
    w = world(workshop, obj("Desk_0", (1, 1)), obj("Charger_0", (1, 1), ("Desk_0",), isToggled=True), obj("Phone_0", (2, 1), ("Desk_0",)))
    steps, _, _ = plan(workshop, w, "Phone isCharged")
    assert steps == ["Goto start Phone_0", "Pickup Phone_0", "Goto Phone_0 Charger_0", "Place Phone_0 Charger_0"]


def test_a_full_charger_is_cleared_first(workshop: DomainSpec) -> None:
    w = world(workshop, obj("Desk_0", (1, 1)), obj("Charger_0", (1, 1), ("Desk_0",), isToggled=True),
              obj("Laptop_0", (1, 1), ("Charger_0",), isCharged=True), obj("Phone_0", (2, 1), ("Desk_0",)))
    steps, _, _ = plan(workshop, w, "Phone isCharged")
    assert index(steps, "Pickup Laptop_0") < index(steps, "Place Phone_0 Charger_0")
    assert any(s.startswith("Place Laptop_0 ") and not s.endswith("Charger_0") for s in steps)


def test_bolting_needs_a_wrench_not_a_screwdriver(workshop: DomainSpec) -> None:
    w = world(workshop, obj("Workbench_0", (1, 1)), obj("Chassis_0", (1, 1), ("Workbench_0",)), obj("Wheel_0", (1, 1), ("Workbench_0",)),
              obj("Bolt_0", (1, 1), ("Workbench_0",)), obj("Screwdriver_0", (1, 1), ("Workbench_0",)))
    steps, _, compiled = plan(workshop, w, "Wheel isAttached")
    assert "Wrench_dummy" in compiled.explanation.dummies
    assert steps[-1] == "BoltOn Chassis_0 Wheel_0 Bolt_0 Wrench_dummy Workbench_0"


def test_no_workbench_seen_adds_one(workshop: DomainSpec) -> None:
    w = world(workshop, obj("Table_0", (1, 1)), obj("Frame_0", (1, 1), ("Table_0",)), obj("Panel_0", (1, 1), ("Table_0",)),
              obj("Screw_0", (1, 1), ("Table_0",)), obj("Screwdriver_0", (1, 1), ("Table_0",)))
    steps, _, compiled = plan(workshop, w, "Frame isAssembled")
    assert "Workbench_dummy" in compiled.explanation.dummies
    assert steps[-1] == "ScrewOn Frame_0 Panel_0 Screw_0 Screwdriver_0 Workbench_dummy"


# the model's rules, checked with the validator on hand-written plans

def check(domain: DomainSpec, w: WorldState, goal: str, text: str):
    compiled = compile_problem(domain, w, parse_subgoal(goal))
    return validate_plan(domain.pddl, compiled.problem, parse_plan(text))


def test_a_screw_in_a_box_in_a_closed_drawer_is_blocked(workshop: DomainSpec) -> None:
    w = example(workshop, "workshop.json")
    blocked = check(workshop, w, "Frame isAssembled", "(Goto start Screw_0)\n(Pickup Screw_0)")
    assert blocked.failed_step == 1 and "isblocked screw_0" in blocked.reason
    opened = check(workshop, w, "Frame isAssembled", "(Goto start Drawer_2)\n(Open Drawer_2)\n(Goto Drawer_2 Screw_0)\n(Pickup Screw_0)")
    assert opened.failed_step is None  # every step applies; only the goal is not reached


def test_attached_parts_cannot_be_taken_off(workshop: DomainSpec) -> None:
    verdict = check(workshop, example(workshop, "workshop.json"), "Frame isAssembled", "(Goto start Panel_3)\n(Pickup Panel_3)")
    assert verdict.failed_step == 1 and "isattached panel_3" in verdict.reason


# the command, end to end

def test_the_command_plans_a_workshop_example() -> None:
    danli = shutil.which("danli") or str(Path(sys.executable).parent / "danli")
    command = [danli] if Path(danli).exists() else [sys.executable, "-m", "cli.main"]
    run = subprocess.run([*command, "plan", "domains/workshop/examples/workshop.json", "--goal", "Chassis isAssembled", "--explain"],
                         capture_output=True, text=True, cwd=ROOT, env={**os.environ, "PYTHONPATH": str(ROOT)}, timeout=120)
    assert run.returncode == 0, run.stderr
    assert "BoltOn Chassis_0" in run.stdout and "kept 17 of 78 instances" in run.stdout
