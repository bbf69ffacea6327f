"""TEACh's action vocabulary: ids, names and kinds, and the dense index TEACh's models use.

Encoded from TEACh's `default_definitions.json` and `action_to_action_idx.json` (TEACh, MIT-0, Amazon): the
dense `action_idx` of an action is its position in `ACTIONS`.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class TeachAction:
    """One TEACh action: its id in the game files, its name, and its kind (`Motion`, `ObjectInteraction`, ...)."""

    action_id: int
    name: str
    kind: str
    pose_delta: tuple[float, ...] = ()


ACTIONS: tuple[TeachAction, ...] = (
    TeachAction(0, "Stop", "Motion", (0, 0, 0, 0, 0, 0)),
    TeachAction(1, "Move to", "Motion"),
    TeachAction(2, "Forward", "Motion", (0.25, 0, 0, 0, 0, 0)),
    TeachAction(3, "Backward", "Motion", (-0.25, 0, 0, 0, 0, 0)),
    TeachAction(4, "Turn Left", "Motion", (0, 0, 0, 0, 0, 90)),
    TeachAction(5, "Turn Right", "Motion", (0, 0, 0, 0, 0, -90)),
    TeachAction(6, "Look Up", "Motion", (0, 0, 0, 0, -30, 0)),
    TeachAction(7, "Look Down", "Motion", (0, 0, 0, 0, 30, 0)),
    TeachAction(8, "Pan Left", "Motion", (0, 0.25, 0, 0, 0, 0)),
    TeachAction(9, "Pan Right", "Motion", (0, -0.25, 0, 0, 0, 0)),
    TeachAction(10, "Move Up", "Motion", (0, 0, 0.25, 0, 0, 0)),
    TeachAction(11, "Move Down", "Motion", (0, 0, -0.25, 0, 0, 0)),
    TeachAction(12, "Double Forward", "Motion", (0.5, 0, 0, 0, 0, 0)),
    TeachAction(13, "Double Backward", "Motion", (-0.5, 0, 0, 0, 0, 0)),
    TeachAction(300, "Navigation", "MapGoal"),
    TeachAction(200, "Pickup", "ObjectInteraction"),
    TeachAction(201, "Place", "ObjectInteraction"),
    TeachAction(202, "Open", "ObjectInteraction"),
    TeachAction(203, "Close", "ObjectInteraction"),
    TeachAction(204, "ToggleOn", "ObjectInteraction"),
    TeachAction(205, "ToggleOff", "ObjectInteraction"),
    TeachAction(206, "Slice", "ObjectInteraction"),
    TeachAction(207, "Dirty", "ObjectInteraction"),
    TeachAction(208, "Clean", "ObjectInteraction"),
    TeachAction(209, "Fill", "ObjectInteraction"),
    TeachAction(210, "Empty", "ObjectInteraction"),
    TeachAction(211, "Pour", "ObjectInteraction"),
    TeachAction(212, "Break", "ObjectInteraction"),
    TeachAction(400, "BehindAboveOn", "ChangeCamera"),
    TeachAction(401, "BehindAboveOff", "ChangeCamera"),
    TeachAction(500, "OpenProgressCheck", "ProgressCheck"),
    TeachAction(501, "SelectOid", "ProgressCheck"),
    TeachAction(502, "SearchObject", "ProgressCheck"),
    TeachAction(100, "Text", "Keyboard"),
    TeachAction(101, "Speech", "Audio"),
    TeachAction(102, "Beep", "Audio"),
)

BY_NAME: dict[str, TeachAction] = {a.name: a for a in ACTIONS}
BY_ID: dict[int, TeachAction] = {a.action_id: a for a in ACTIONS}
ACTION_INDEX: dict[str, int] = {a.name: n for n, a in enumerate(ACTIONS)}


def is_interaction(name: str) -> bool:
    """True for actions that address an object (Pickup, Place, ToggleOn, ...)."""
    action = BY_NAME.get(name)
    return action is not None and action.kind == "ObjectInteraction"
