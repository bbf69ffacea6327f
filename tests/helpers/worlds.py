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


def kitchen_corner_data() -> dict[str, Any]:
    """The kitchen corner as a world-state file's JSON (the agent at the origin)."""
    return {"schema_version": 1, "domain": "teach", "agent": {"position": [0, 0.9, 0]}, "instances": list(KITCHEN_CORNER)}
