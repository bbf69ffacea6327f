"""Tests of danli_plan.planners.paused_gc: automatic collections off inside, restored after, also on an error."""

from __future__ import annotations

import gc
from collections.abc import Iterator

import pytest

from danli_plan.planners.paused_gc import paused_gc


@pytest.fixture
def collector() -> Iterator[None]:
    """Put the collector's state back whatever a test leaves."""
    was = gc.isenabled()
    yield
    if was:
        gc.enable()
    else:
        gc.disable()


def test_collections_are_off_inside_and_on_again_after(collector: None) -> None:
    gc.enable()
    with paused_gc():
        assert not gc.isenabled()
    assert gc.isenabled()


def test_collections_come_back_after_an_error(collector: None) -> None:
    gc.enable()
    with pytest.raises(RuntimeError), paused_gc():
        raise RuntimeError("grounding failed")
    assert gc.isenabled()


def test_a_caller_that_turned_collections_off_keeps_them_off(collector: None) -> None:
    gc.disable()
    with paused_gc(), paused_gc():
        assert not gc.isenabled()
    assert not gc.isenabled()
