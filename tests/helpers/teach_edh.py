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
