"""The hand-written EDH fixture of the TEACh tests, loaded fresh for each test that changes it."""

from __future__ import annotations

import copy
import json
from pathlib import Path
from typing import Any

KITCHEN = Path(__file__).resolve().parents[1] / "fixtures" / "teach" / "kitchen.edh.json"
_DATA = json.loads(KITCHEN.read_text())

MUG = "Mug|+00.20|+01.00|+00.10"
KNIFE = "Knife|+00.40|+00.95|-00.30"
TOMATO = "Tomato|+00.50|+00.98|+00.20"
PLATE = "Plate|+00.60|+00.96|+00.40"


def kitchen() -> dict[str, Any]:
    """A deep copy of the fixture's JSON, safe to edit."""
    return copy.deepcopy(_DATA)


def room_edh(**extra: Any) -> dict[str, Any]:
    """A small EDH instance for scene construction: a counter (a plate and a mug on it), a cabinet with a cup
    inside, an apple on the plate, a fork that fits nothing, a fridge, a sink, and a history that opens the
    cabinet and moves a knife onto the counter. The driver stands at (1, 1) facing -z."""
    data: dict[str, Any] = {
        "instance_id": "room.edh0", "game_id": "room", "pred_start_idx": 3,
        "dialog_history": [["Driver", "hi"], ["Commander", "put the mug in the sink"]],
        "driver_action_history": [
            {"action_name": "Open", "oid": "Cabinet|+01.80|+00.40|-01.00", "x": 0.5, "y": 0.5, "time_start": 1.0},
            {"action_name": "Pickup", "oid": "Knife|-00.50|+01.10|+01.20", "x": 0.5, "y": 0.5, "time_start": 2.0},
            {"action_name": "Place", "oid": "CounterTop|+00.00|+00.90|-01.00", "x": 0.5, "y": 0.5, "time_start": 3.0},
        ],
        "driver_actions_future": [
            {"action_name": "Pickup", "oid": "Mug|-00.20|+00.90|-01.00", "x": 0.5, "y": 0.5},
            {"action_name": "Place", "oid": "Sink|-01.50|+00.90|-01.00|SinkBasin", "x": 0.5, "y": 0.5},
            {"action_name": "Stop", "oid": None, "x": None, "y": None},
        ],
        "interactions": [
            {"agent_id": 1, "action_id": 100, "time_start": 0.5, "success": 1, "utterance": "hi"},
            {"agent_id": 0, "action_id": 100, "time_start": 0.6, "success": 1, "utterance": "put the mug in the sink"},
            {"agent_id": 1, "action_id": 2, "time_start": 0.8, "success": 1, "pose": [1.0, -1.0, 0.9, 0, 0, 180]},
            {"agent_id": 1, "action_id": 100, "time_start": 9.0, "success": 1, "utterance": "done"},
        ],
        "init_state_diff": {"agents": {}, "objects": {
            "CounterTop|+00.00|+00.90|-01.00": {"distance": 1.0},
            "Plate|+00.20|+00.90|-01.00": {"distance": 1.0},
            "Apple|+00.20|+00.97|-01.00": {"distance": 1.0},
            "Mug|-00.20|+00.90|-01.00": {"distance": 1.0},
            "Cabinet|+01.80|+00.40|-01.00": {"distance": 1.0},
            "Cup|+01.80|+00.30|-01.00": {"distance": 1.0},
            "Fork|+01.00|+01.50|+01.00": {"distance": 1.0},
            "Fridge|-01.50|+00.00|+01.00": {"distance": 1.0},
            "Sink|-01.50|+00.90|-01.00": {"distance": 1.0},
            "Sink|-01.50|+00.90|-01.00|SinkBasin": {"distance": 1.0},
            "Knife|-00.50|+01.10|+01.20": {"distance": 1.0, "position": {"x": 0.4, "y": 0.9, "z": -1.0}, "simbotPickedUp": 1},
        }},
        "state_changes": {"agents": {}, "objects": {
            "Mug|-00.20|+00.90|-01.00": {"simbotPickedUp": 1, "simbotLastParentReceptacle": "Sink|-01.50|+00.90|-01.00|SinkBasin"},
        }},
        "final_state_diff": {"agents": {}, "objects": {
            "Cabinet|+01.80|+00.40|-01.00": {"isOpen": True},
            "Knife|-00.50|+01.10|+01.20": {"simbotPickedUp": 1, "simbotLastParentReceptacle": "CounterTop|+00.00|+00.90|-01.00"},
            "Mug|-00.20|+00.90|-01.00": {"simbotPickedUp": 1, "simbotLastParentReceptacle": "Sink|-01.50|+00.90|-01.00|SinkBasin"},
        }},
        "expected_init_goal_conditions_total": 4,
        "expected_init_goal_conditions_satisfied": 2,
    }
    data.update(extra)
    return data
