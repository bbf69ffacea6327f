"""Mutants of valid files of each kind (tests/helpers/fuzzing.py) through each reader: success or a DanliError,
never another exception. CI runs a few dozen per reader; benchmarks/fuzz_readers.py runs 10,000."""

from __future__ import annotations

import random
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from danli_plan.errors import DanliError
from danli_plan.sim.episode_generation import generate_episodes
from tests.helpers.fuzzing import Reader, readers


@pytest.fixture(scope="module")
def by_name(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Reader]:
    folder = tmp_path_factory.mktemp("episode")
    generate_episodes(folder, 1, seed=3, split="unseen", families=("Coffee",), progress=False)
    return {reader.name: reader for reader in readers(next(folder.glob("*.json")))}


@pytest.mark.parametrize("name", ["pddl-domain", "pddl-problem", "world-state", "episode", "edh"])
@settings(max_examples=40, deadline=None, database=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(rng=st.randoms(use_true_random=False))
def test_a_mutant_is_read_or_one_danli_error(name: str, rng: random.Random, by_name: dict[str, Reader],
                                             tmp_path: Path) -> None:
    reader = by_name[name]
    path = tmp_path / f"mutant-{name}"
    path.write_bytes(reader.mutant(rng))
    try:
        reader.read(path)
    except DanliError as error:
        assert str(error).startswith(str(path))


@pytest.mark.parametrize("name", ["pddl-domain", "pddl-problem", "world-state", "episode", "edh"])
def test_the_valid_file_of_each_kind_reads(name: str, by_name: dict[str, Reader], tmp_path: Path) -> None:
    path = tmp_path / name
    path.write_bytes(by_name[name].seed)
    by_name[name].read(path)
