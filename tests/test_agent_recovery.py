"""Recovery trees: every strategy is reachable, decisions follow DANLI's rules, the trees print."""

from __future__ import annotations

from danli_plan.agent.recovery import (
    CONDITIONS,
    STRATEGIES,
    TREES,
    Branch,
    ErrorContext,
    Strategy,
    decide,
    render_tree,
    tree_to_dict,
)


def _leaves(tree) -> set[str]:
    return {tree.name} if isinstance(tree, Strategy) else _leaves(tree.yes) | _leaves(tree.no)


def test_every_strategy_is_a_leaf_of_some_tree_and_every_condition_is_known() -> None:
    assert set().union(*(_leaves(t) for t in TREES.values())) == set(STRATEGIES)

    def conditions(tree) -> set[str]:
        return set() if isinstance(tree, Strategy) else {tree.condition} | conditions(tree.yes) | conditions(tree.no)
    assert set().union(*(conditions(t) for t in TREES.values())) <= set(CONDITIONS)


def test_interaction_failures_step_closer_then_replan_then_exclude() -> None:
    first = decide(ErrorContext("no_effect", "Pickup", "Mug_0", failures=1))
    again = decide(ErrorContext("no_effect", "Pickup", "Mug_0", failures=2))
    after_replan = decide(ErrorContext("no_effect", "Pickup", "Mug_0", failures=3, target_replans=1))
    assert [first.strategy, again.strategy, after_replan.strategy] == ["step_closer", "replan", "exclude_and_replan"]
    assert first.path[-1] == ("first_failure", True)


def test_occupied_receptacle_is_cleared_once_then_another_is_used() -> None:
    assert decide(ErrorContext("receptacle_occupied", "Place", "SinkBasin_0", occupied=True)).strategy == "clear_receptacle"
    assert decide(ErrorContext("no_effect", "Place", "SinkBasin_0", failures=1, occupied=True)).strategy == "clear_receptacle"
    assert decide(ErrorContext("receptacle_occupied", "Place", "SinkBasin_0", occupied=True, cleared=True)).strategy == "exclude_and_replan"


def test_missing_targets_closed_targets_and_full_hands_replan_once() -> None:
    for kind in ("target_closed", "hand_full"):
        assert decide(ErrorContext(kind, "Pickup", "Mug_0")).strategy == "replan"
        assert decide(ErrorContext(kind, "Pickup", "Mug_0", replans=1)).strategy == "give_up"
    assert decide(ErrorContext("target_missing", "Pickup", "Mug_0")).strategy == "replan"
    assert decide(ErrorContext("target_missing", "Pickup", "Mug_0", target_replans=1)).strategy == "give_up"
    assert decide(ErrorContext("target_missing", "Pickup", "Mug_0", unseen=1)).strategy == "give_up", \
        "a target no viewpoint showed in an earlier subgoal is not dropped and searched for again"
    assert decide(ErrorContext("target_missing", "ToggleOn", "CoffeeMachine_0", replans=1)).strategy == "replan", \
        "another target missing (the machine after the mug) is replanned for once too"


def test_collisions_recompute_the_path_until_too_many() -> None:
    assert decide(ErrorContext("collision", "Goto", "Mug_0", collisions=1)).strategy == "recompute_path"
    assert decide(ErrorContext("collision", "Goto", "Mug_0", collisions=9)).strategy == "give_up"


def test_planning_errors_replan_once_and_a_failed_search_gives_up() -> None:
    assert decide(ErrorContext("planner_error")).strategy == "replan"
    assert decide(ErrorContext("no_plan", replans=1)).strategy == "give_up"
    assert decide(ErrorContext("not_found", "Search", "Mug_dummy")).strategy == "give_up"


def test_decisions_log_their_reason_and_path() -> None:
    decision = decide(ErrorContext("no_effect", "Place", "CounterTop_0", failures=1)).to_dict()
    assert decision["strategy"] == "step_closer" and decision["reason"]
    assert decision["path"][0] == ["Did a navigation step collide?", False]


def test_trees_render_as_text_and_dicts() -> None:
    for tree in TREES.values():
        lines = render_tree(tree)
        assert lines[0].endswith("?") and any("-> give_up" in line for line in lines)
        data = tree_to_dict(tree)
        assert "question" in data and {"yes", "no"} <= set(data) if isinstance(tree, Branch) else "strategy" in data
