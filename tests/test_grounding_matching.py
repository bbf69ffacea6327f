"""Each branch of DANLI's matching algorithm, the gate that keeps far objects apart, and the fast paths and the
costs of all classes at once against the general computation."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.optimize import linear_sum_assignment

from grounding.matching import GATE, NO_BOX, _assign, _match_many, _norm, match_class, match_costs, pair_costs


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


@settings(max_examples=300, deadline=None)
@given(st.integers(1, 4), st.integers(0, 5), st.data())
def test_the_fast_paths_match_as_the_assignment_solver_does(detections, stored, data) -> None:
    # small integers make ties (the solver's choice among equals is the fast path's too) and gates on the edge
    cells = st.integers(0, 4).map(float)
    distance = np.array(data.draw(st.lists(cells, min_size=detections * stored, max_size=detections * stored)),
                        dtype=float).reshape(detections, stored) / 4
    gap = np.array(data.draw(st.lists(cells, min_size=detections * stored, max_size=detections * stored)),
                   dtype=float).reshape(detections, stored) / 10
    in_view = np.array(data.draw(st.lists(st.booleans(), min_size=stored, max_size=stored)), dtype=bool)
    assert match_class(distance, gap, in_view) == _match_many(distance, gap, in_view, GATE)


@settings(max_examples=300, deadline=None)
@given(st.integers(1, 5), st.booleans(), st.data())
def test_one_row_or_column_is_assigned_as_the_solver_assigns_it(n, one_row, data) -> None:
    shape = (1, n) if one_row else (n, 1)
    distance = np.array(data.draw(st.lists(st.integers(0, 2).map(float), min_size=n, max_size=n))).reshape(shape)
    rows, columns = linear_sum_assignment(distance)
    assert _assign(distance, list(range(shape[0])), list(range(shape[1]))) == [(int(rows[0]), int(columns[0]))]


def _random_boxes(seed: int, seen: int, stored: int, boxless: int) -> tuple[np.ndarray, ...]:
    """Boxes of `seen` detections and `stored` instances (the `boxless`th has no box) and the instances' sizes."""
    rng = np.random.default_rng(seed)
    seen_lo = rng.uniform(0, 3, (seen, 3))
    seen_hi = seen_lo + rng.uniform(0.05, 0.6, (seen, 3))
    box_lo = rng.uniform(0, 3, (stored, 3))
    box_hi = box_lo + rng.uniform(0.05, 1.2, (stored, 3))
    box_lo[boxless] = box_hi[boxless] = np.nan
    return seen_lo, seen_hi, box_lo, box_hi, rng.uniform(0.5, 2.0, stored)


def test_the_costs_of_pairs_are_the_costs_in_the_matrix_of_all_pairs() -> None:
    seen_lo, seen_hi, box_lo, box_hi, largest = _random_boxes(5, 5, 7, boxless=2)
    distance, gap = match_costs(seen_lo, seen_hi, box_lo, box_hi, largest)
    rows, columns = np.array([0, 0, 3, 4, 4, 1]), np.array([2, 5, 0, 6, 1, 1])
    pair_distance, pair_gap = pair_costs(seen_lo[rows], seen_hi[rows], box_lo[columns], box_hi[columns], largest[columns])
    assert np.array_equal(pair_distance, distance[rows, columns]) and np.array_equal(pair_gap, gap[rows, columns])


def test_costs_of_many_classes_at_once_are_the_costs_of_each_class_alone() -> None:
    seen_lo, seen_hi, box_lo, box_hi, largest = _random_boxes(3, 6, 9, boxless=4)
    distance, gap = match_costs(seen_lo, seen_hi, box_lo, box_hi, largest)
    for rows, columns in ((slice(0, 2), slice(0, 3)), (slice(2, 5), slice(3, 7)), (slice(5, 6), slice(7, 9))):
        for c in range(columns.start, columns.stop):
            alone = match_costs(seen_lo[rows], seen_hi[rows], box_lo[c:c + 1], box_hi[c:c + 1], float(largest[c]))
            assert np.array_equal(distance[rows, c:c + 1], alone[0]) and np.array_equal(gap[rows, c:c + 1], alone[1])
    assert (distance[:, 4] == NO_BOX).all() and (gap[:, 4] == np.inf).all()


@settings(max_examples=100, deadline=None)
@given(st.lists(st.tuples(*[st.floats(-10.0, 10.0)] * 3), min_size=1, max_size=8))
def test_norm_is_numpys_to_the_bit(vectors) -> None:
    array = np.array(vectors)
    np.testing.assert_array_equal(_norm(array), np.linalg.norm(array, axis=-1))
