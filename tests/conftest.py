"""Shared fixtures: the teach domain, the kitchen corner as a world-state file, a headless browser. Builders and other helpers
live in tests/helpers/."""

from __future__ import annotations

import json
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from danli_plan.domain import DomainSpec, load_domain
from tests.helpers.browser import browser_or_reason
from tests.helpers.edh_toy import write_toy_episodes
from tests.helpers.worlds import kitchen_corner_data


@pytest.fixture(scope="session")
def teach() -> DomainSpec:
    return load_domain("teach")


@pytest.fixture(scope="module")
def toy_data(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """40 toy EDH episodes (tests/helpers/edh_toy.py) for the learned model's tests, written once per module."""
    return write_toy_episodes(tmp_path_factory.mktemp("toy"), 40, seed=1)


@pytest.fixture()
def corner(tmp_path: Path) -> Path:
    """The kitchen corner (tests/helpers/worlds.py) written as tmp_path/corner.json."""
    path = tmp_path / "corner.json"
    path.write_text(json.dumps(kitchen_corner_data()))
    return path


@pytest.fixture()
def browser(tmp_path: Path) -> Iterator[Any]:
    """Headless Chromium (selenium) on a fresh profile; the test is skipped, saying why, where none can start."""
    driver, reason = browser_or_reason(tmp_path / "chromium-profile")
    if driver is None:
        pytest.skip(reason)
    try:
        yield driver
    finally:
        driver.quit()
