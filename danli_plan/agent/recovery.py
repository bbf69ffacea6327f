"""Recovery decision trees, as data: an exception met while executing a plan goes down a tree of yes/no
questions about its context to a strategy, and every decision is logged with the path that led to it.

The strategies are DANLI's (Zhang et al. 2022, section 3.4 and its code): replan once; clear an occupied
receptacle (an `isClear` subgoal) and retry the Place; step closer and retry; exclude the instance and
replan; recompute the path; give up on the subgoal. `danli recovery show` prints the trees.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

STRATEGIES = {
    "replan": "make the plan again on the updated world representation",
    "clear_receptacle": "plan `isClear` for the receptacle (take out what is in it), then retry the Place",
    "step_closer": "step forward once and retry the action",
    "exclude_and_replan": "leave the instance out of the world representation and replan",
    "recompute_path": "mark the blocked cell on the map and compute a new path",
    "give_up": "log the subgoal as not achieved with the reason and go on with the next one",
}

PRE_EXECUTION = ("target_missing", "hand_full", "receptacle_occupied", "target_closed")
"""Errors found before an action is sent: the world representation says it cannot work."""
POST_EXECUTION = ("no_effect", "collision")
"""Errors found after an action: the environment reports a failure (DANLI: the image did not change)."""
PLANNING = ("no_plan", "planner_error", "not_found", "no_path", "unverified")
"""Errors of planning itself: no plan, a planner crash or time-out, a search that found nothing, a target the
map has no way to, a plan that ran without achieving its subgoal."""


@dataclass(frozen=True)
class ErrorContext:
    """What the trees may ask about an exception: its kind and what the agent tried so far."""

    kind: str
    action: str = ""
    target: str | None = None
    failures: int = 0
    """Failures of this action on this target in the current subgoal, this one included."""
    replans: int = 0
    """Replans for this kind of error in the current subgoal so far."""
    target_replans: int = 0
    """Replans made after this action failed on this target."""
    cleared: bool = False
    """An `isClear` subgoal was tried already for this receptacle."""
    occupied: bool = False
    """The receptacle of a Place holds something, as far as the agent knows."""
    collisions: int = 0
    """Collisions met on the way to the current target."""
    unseen: int = 0
    """Earlier subgoals of the episode in which no viewpoint showed this target (an interaction's `not visible`)."""


@dataclass(frozen=True)
class Strategy:
    """A leaf: what to do, and why."""

    name: str
    reason: str


@dataclass(frozen=True)
class Branch:
    """A yes/no question about the context, answered by the named condition."""

    condition: str
    yes: Tree
    no: Tree


Tree = Branch | Strategy

MAX_COLLISIONS = 4

CONDITIONS: dict[str, tuple[str, Callable[[ErrorContext], bool]]] = {
    "is_target_missing": ("Did the target vanish or is it not visible?", lambda c: c.kind == "target_missing"),
    "is_hand_full": ("Is the hand full for a Pickup?", lambda c: c.kind == "hand_full"),
    "is_occupied_receptacle": ("Is the receptacle of the Place occupied?",
                               lambda c: c.kind == "receptacle_occupied" or (c.action == "Place" and c.occupied)),
    "is_target_closed": ("Is the target inside a closed receptacle, or a closed receptacle itself?", lambda c: c.kind == "target_closed"),
    "is_collision": ("Did a navigation step collide?", lambda c: c.kind == "collision"),
    "was_replanned": ("Was the plan made again for this error already?", lambda c: c.replans > 0),
    "was_cleared": ("Was the receptacle cleared already?", lambda c: c.cleared),
    "first_failure": ("Is this the first failure of the action on this target?", lambda c: c.failures <= 1),
    "was_replanned_for_target": ("Was the plan made again for this action on this target already?", lambda c: c.target_replans > 0),
    "was_unseen_before": ("Did no viewpoint show the target in an earlier subgoal either?", lambda c: c.unseen > 0),
    "few_collisions": (f"Fewer than {MAX_COLLISIONS} collisions on the way?", lambda c: c.collisions < MAX_COLLISIONS),
    "is_not_found": ("Did the search end without finding the object?", lambda c: c.kind == "not_found"),
    "is_no_path": ("Is there no way on the map to the target?", lambda c: c.kind == "no_path"),
}

PRE_EXECUTION_TREE: Tree = Branch(
    "is_target_missing",
    Branch("was_replanned_for_target",
           Strategy("give_up", "the target is still missing after replanning: object not found"),
           Branch("was_unseen_before",
                  Strategy("give_up", "no viewpoint showed the target in an earlier subgoal either: object not found"),
                  Strategy("replan", "the target vanished or is not visible: drop it from the table and replan once"))),
    Branch("is_occupied_receptacle",
           Branch("was_cleared",
                  Strategy("exclude_and_replan", "the receptacle is still occupied after clearing: use another one"),
                  Strategy("clear_receptacle", "the receptacle is occupied: take out what is in it, then retry the Place")),
           Branch("is_hand_full",
                  Branch("was_replanned",
                         Strategy("give_up", "the hand is still full after replanning"),
                         Strategy("replan", "the hand is full: replan, so that the plan puts the held object down first")),
                  Branch("is_target_closed",
                         Branch("was_replanned",
                                Strategy("give_up", "the target is still closed in after replanning"),
                                Strategy("replan", "the target is closed in: replan, so that the plan opens it first")),
                         Strategy("give_up", "an error no tree branch handles")))))

POST_EXECUTION_TREE: Tree = Branch(
    "is_collision",
    Branch("few_collisions",
           Strategy("recompute_path", "a navigation step collided: mark the cell blocked and compute a new path"),
           Strategy("give_up", "too many collisions: the target cannot be reached")),
    Branch("is_occupied_receptacle",
           Branch("was_cleared",
                  Strategy("exclude_and_replan", "the Place failed again on a cleared receptacle: use another one"),
                  Strategy("clear_receptacle", "the Place failed on an occupied receptacle: clear it, then retry")),
           Branch("first_failure",
                  Strategy("step_closer", "the interaction failed the first time: step forward once and retry"),
                  Branch("was_replanned_for_target",
                         Strategy("exclude_and_replan", "the interaction failed after replanning: exclude the instance and replan"),
                         Strategy("replan", "the interaction failed again: replan")))))

PLANNING_TREE: Tree = Branch(
    "is_not_found",
    Strategy("give_up", "the search ended without finding the object: object not found"),
    Branch("is_no_path",
           Branch("was_replanned",
                  Strategy("give_up", "the target still cannot be reached after replanning"),
                  Strategy("exclude_and_replan", "no way to the target on the map: exclude it and replan (another instance may do)")),
           Branch("was_replanned",
                  Strategy("give_up", "still no plan (or no effect) after replanning"),
                  Strategy("replan", "no plan, the planner failed, or the plan did not achieve the subgoal: replan once"))))

TREES: dict[str, Tree] = {"pre-execution": PRE_EXECUTION_TREE, "post-execution": POST_EXECUTION_TREE, "planning": PLANNING_TREE}


def tree_for(kind: str) -> Tree:
    """The tree that handles errors of this kind."""
    if kind in PRE_EXECUTION:
        return PRE_EXECUTION_TREE
    if kind in POST_EXECUTION:
        return POST_EXECUTION_TREE
    return PLANNING_TREE


@dataclass(frozen=True)
class Decision:
    """The strategy a tree chose for an exception, the questions on the way and their answers."""

    kind: str
    strategy: str
    reason: str
    path: tuple[tuple[str, bool], ...] = field(default_factory=tuple)
    target: str | None = None
    action: str = ""

    def to_dict(self) -> dict[str, object]:
        return {"error": self.kind, "action": self.action, "target": self.target, "strategy": self.strategy,
                "reason": self.reason, "path": [[CONDITIONS[c][0], answer] for c, answer in self.path]}


def decide(context: ErrorContext, tree: Tree | None = None) -> Decision:
    """Walk the tree for the context's error kind down to a strategy."""
    node = tree if tree is not None else tree_for(context.kind)
    path: list[tuple[str, bool]] = []
    while isinstance(node, Branch):
        answer = CONDITIONS[node.condition][1](context)
        path.append((node.condition, answer))
        node = node.yes if answer else node.no
    return Decision(context.kind, node.name, node.reason, tuple(path), context.target, context.action)


def render_tree(tree: Tree, indent: str = "") -> list[str]:
    """The tree as indented text: questions with their yes and no branches, strategies with reasons."""
    if isinstance(tree, Strategy):
        return [f"{indent}-> {tree.name}: {tree.reason}"]
    lines = [f"{indent}{CONDITIONS[tree.condition][0]}"]
    for label, child in (("yes", tree.yes), ("no", tree.no)):
        sub = render_tree(child, indent + "    ")
        lines.append(f"{indent}  {label}: {sub[0].strip()}")
        lines += sub[1:]
    return lines


def tree_to_dict(tree: Tree) -> dict[str, object]:
    if isinstance(tree, Strategy):
        return {"strategy": tree.name, "reason": tree.reason}
    return {"question": CONDITIONS[tree.condition][0], "condition": tree.condition,
            "yes": tree_to_dict(tree.yes), "no": tree_to_dict(tree.no)}
