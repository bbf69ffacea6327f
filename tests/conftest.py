"""Shared fixtures: the teach domain and the kitchen corner as a world-state file. Builders and other helpers
live in tests/helpers/."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from danli_plan.domain import DomainSpec, load_domain
from tests.helpers.worlds import kitchen_corner_data


@pytest.fixture(scope="session")
def teach() -> DomainSpec:
    return load_domain("teach")


@pytest.fixture()
def corner(tmp_path: Path) -> Path:
    """The kitchen corner (tests/helpers/worlds.py) written as tmp_path/corner.json."""
    path = tmp_path / "corner.json"
    path.write_text(json.dumps(kitchen_corner_data()))
    return path
