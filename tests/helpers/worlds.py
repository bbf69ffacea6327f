"""A small builder for world states of the teach domain, and the kitchen corner most planning tests use."""

from __future__ import annotations

from typing import Any

from danli_plan.domain import DomainSpec
from danli_plan.world import WorldState
from danli_plan.world_io import world_from_dict


def obj(ident: str, pos: tuple[float, float] = (1.0, 1.0), parents: tuple[str, ...] = (), **states: bool) -> dict[str, Any]:
    """One instance record at floor position (x, z); its class is the id's prefix."""
    return {"id": ident, "class": ident.split("_")[0], "centroid": [pos[0], 0.9, pos[1]], "size": [0.2, 0.2, 0.2],
            "parents": list(parents), "states": states}


def world(teach: DomainSpec, *instances: dict[str, Any], holding: str | None = None, position: tuple[float, float] = (0.0, 0.0)) -> WorldState:
    data = {"schema_version": 1, "domain": "teach", "agent": {"position": [position[0], 0.9, position[1]], "heading": 0, "holding": holding},
            "instances": list(instances)}
    return world_from_dict(data, teach.ontology, "<test>")


KITCHEN_CORNER = (
    obj("CounterTop_0", (1.0, 1.0)),
    obj("Cabinet_0", (2.0, 1.0), isOpen=False),
    obj("Mug_0", (2.0, 1.0), ("Cabinet_0",), isDirty=True),
    obj("SinkBasin_0", (0.5, 1.2)),
    obj("Faucet_0", (0.5, 1.4), isToggled=False),
    obj("CoffeeMachine_0", (1.5, 1.1), ("CounterTop_0",), isToggled=False),
    obj("Apple_0", (1.2, 1.0), ("CounterTop_0",)),
)

PLATE_IN_THE_SINK = (
    obj("SinkBasin_0", (2.1, 0.35)),
    obj("Faucet_0", (2.1, 0.06), isToggled=False),
    obj("StoveBurner_2", (4.35, 0.3)),
    obj("DiningTable_0", (1.2, 3.8)),
    obj("Kettle_0", (4.35, 0.3), ("StoveBurner_2",)),
    obj("Plate_0", (2.1, 0.35), ("SinkBasin_0",), isDirty=True),
)
"""To fill the kettle, first take the plate out of the sink basin (its one slot): the shape of gen-s0-0100 and
gen-s0-0130 of benchmarks/pruning.py, on which ENHSP's search pruned to helpful actions finds no plan."""


def kitchen_corner_data() -> dict[str, Any]:
    """The kitchen corner as a world-state file's JSON (the agent at the origin)."""
    return {"schema_version": 1, "domain": "teach", "agent": {"position": [0, 0.9, 0]}, "instances": list(KITCHEN_CORNER)}
