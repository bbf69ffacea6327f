"""Each branch of DANLI's matching algorithm, and the gate that keeps far objects apart."""

from __future__ import annotations

import numpy as np

from grounding.matching import match_class


def run(distance: list[list[float]], in_view: list[bool], gap: list[list[float]] | None = None):
    d = np.array(distance, dtype=float).reshape(len(distance), len(in_view))
    g = np.zeros_like(d) if gap is None else np.array(gap, dtype=float)
    return match_class(d, g, np.array(in_view, dtype=bool))


def test_equal_counts_match_by_minimum_total_distance() -> None:
    # greedy would pair detection 0 with instance 0 (0.1) and leave 1 with 0 at 1.0; the optimum crosses
    result = run([[0.1, 0.2], [0.15, 1.0]], [True, True])
    assert result.pairs == ((0, 1), (1, 0)) and result.new == () and result.removed == ()


def test_more_detections_match_then_register_the_rest() -> None:
    result = run([[0.2], [0.05], [0.9]], [True])
    assert result.pairs == ((1, 0),) and result.new == (0, 2) and result.removed == ()


def test_fewer_detections_match_then_remove_the_unmatched_in_view() -> None:
    result = run([[0.5, 0.1, 0.7]], [True, True, True])
    assert result.pairs == ((0, 1),) and result.new == () and result.removed == (0, 2)


def test_instances_out_of_view_are_never_removed_and_may_still_match() -> None:
    result = run([[0.4, 0.1]], [False, True])
    assert result.pairs == ((0, 1),) and result.removed == ()
    hidden = run([[0.1, 9.0], [0.2, 0.3]], [False, True], gap=[[0.0, 9.0], [0.0, 0.0]])
    assert hidden.pairs == ((0, 0), (1, 1)) and hidden.new == ()


def test_the_gate_makes_far_detections_new_and_keeps_the_instance() -> None:
    result = run([[3.0]], [True], gap=[[2.5]])
    assert result.pairs == () and result.new == (0,) and result.removed == ()


def test_no_detections_remove_every_instance_in_view() -> None:
    result = run([], [True, False, True])
    assert result.pairs == () and result.new == () and result.removed == (0, 2)
