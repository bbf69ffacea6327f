"""Plans on the example world state of __NAME__ (run with `python -m pytest tests`)."""

from pathlib import Path

from danli_plan.planning import plan_subgoals
from danli_plan.subgoal import parse_subgoal
from danli_plan.world_io import load_world_and_domain

EXAMPLE = Path(__file__).resolve().parent.parent / "examples" / "example.json"


def test_book_goes_to_the_shelf_after_opening_the_box() -> None:
    domain, world = load_world_and_domain(EXAMPLE)
    result, _ = plan_subgoals(domain, world, parse_subgoal("Book parentReceptacles Shelf"))
    steps = [f"{s.action} {' '.join(s.args)}" for s in result.plan]
    assert result.solved, result.message
    assert steps.index("Open Box_0") < steps.index("Pickup Book_0")
    assert steps[-1] == "Place Book_0 Shelf_0"


def test_unseen_key_is_searched_for() -> None:
    domain, world = load_world_and_domain(EXAMPLE)
    result, _ = plan_subgoals(domain, world, parse_subgoal("Key isPickedUp"))
    assert result.solved, result.message
    assert [s.action for s in result.plan] == ["Search", "Pickup"]
