"""Property: random valid world states never crash the compiler, and every plan returned validates."""

from __future__ import annotations

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from danli_plan.compiler import compile_problem
from danli_plan.domain import load_domain
from danli_plan.planning import solve_task
from danli_plan.subgoal import Subgoal
from danli_plan.validate import validate_plan
from danli_plan.world_io import world_from_dict

TEACH = load_domain("teach")
FIXTURES = ["CounterTop", "Cabinet", "Fridge", "SinkBasin", "Faucet", "StoveBurner", "StoveKnob", "Microwave", "Toaster", "CoffeeMachine",
            "DiningTable"]
ITEMS = ["Mug", "Cup", "Plate", "Bowl", "Pot", "Pan", "Bread", "BreadSliced", "Potato", "Tomato", "Apple", "Knife", "HousePlant", "Lettuce"]
STATES = ["isDirty", "isOpen", "isToggled", "isFilledWithLiquid", "isCooked", "isSliced"]
GOALS = [Subgoal("Mug", "simbotIsFilledWithCoffee"), Subgoal("Plate", "isClean"), Subgoal("Potato", "isCooked"),
         Subgoal("Bread", "isSliced"), Subgoal("BreadSliced", "isCooked"), Subgoal("Apple", "parentReceptacles", "Plate"),
         Subgoal("HousePlant", "isFilledWithLiquid"), Subgoal("Cup", "isEmptied"), Subgoal("Potato", "simbotIsBoiled"),
         Subgoal("Tableware", "isClean"), Subgoal("Toast", "parentReceptacles", "Plate"), Subgoal("Mug", "isPickedUp")]


@st.composite
def worlds(draw: st.DrawFn) -> dict:
    counters: dict[str, int] = {}
    instances: list[dict] = []

    def new(cls: str) -> dict:
        n = counters.get(cls, 0)
        counters[cls] = n + 1
        affordances = TEACH.ontology.classes[cls].affordances
        states = {s: draw(st.booleans()) for s in STATES if draw(st.booleans())}
        record = {"id": f"{cls}_{n}", "class": cls, "states": states,
                  "centroid": [draw(st.floats(0, 6)), 0.9, draw(st.floats(0, 5))], "size": [0.2, 0.2, 0.2]}
        if "pickupable" in affordances:
            hosts = [i["id"] for i in instances if i["class"] in TEACH.ontology.classes[cls].receptacles]
            if hosts and draw(st.booleans()):
                record["parents"] = [draw(st.sampled_from(hosts))]
        instances.append(record)
        return record

    for cls in draw(st.lists(st.sampled_from(FIXTURES), min_size=1, max_size=8)):
        new(cls)
    for cls in draw(st.lists(st.sampled_from(ITEMS), min_size=0, max_size=10)):
        new(cls)["observed"] = draw(st.booleans())
    return {"schema_version": 1, "domain": "teach", "agent": {"position": [3, 0.9, 2.5]}, "instances": instances}


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(data=worlds(), goal=st.sampled_from(GOALS), prune=st.booleans())
def test_compiler_never_crashes_and_plans_validate(data: dict, goal: Subgoal, prune: bool) -> None:
    world = world_from_dict(data, TEACH.ontology)
    compiled = compile_problem(TEACH, world, [goal], prune=prune)
    assert compiled.kept_instances <= len(world.instances)
    result = solve_task(TEACH.pddl, compiled.problem, TEACH.pddl_text, "fast-downward", 5.0, compiled.names, TEACH.goto_action)
    assert result.status in ("solved", "unsolvable", "timeout"), result.message
    if result.solved:
        lowered = tuple(type(s)(s.action, tuple(a.lower() for a in s.args)) for s in result.plan)
        assert validate_plan(TEACH.pddl, compiled.problem, lowered).valid
