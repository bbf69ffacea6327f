"""Actions typed by people: `Forward`, `turn left`, `Pickup Mug_0` (by instance id) or `Pickup 0.52 0.61`
(by view point y x)."""

from __future__ import annotations

from danli_plan.environment import INTERACTION_ACTIONS, TEACH_ACTIONS, Action
from danli_plan.errors import DanliError, did_you_mean

_BY_LOWER = {name.lower().replace(" ", ""): name for name in TEACH_ACTIONS}


class ActionSyntaxError(DanliError):
    """An action text that names no TEACh action or gives a bad target."""


def parse_action(text: str) -> Action:
    """An Action from text; an interaction needs an instance id or a point `y x` after its name."""
    words = text.split()
    if not words:
        raise ActionSyntaxError("empty action: expected a TEACh action such as `Forward` or `Pickup Mug_0`")
    for n in (2, 1):
        key = "".join(words[:n]).lower()
        if key in _BY_LOWER:
            name, rest = _BY_LOWER[key], words[n:]
            break
    else:
        raise ActionSyntaxError(f"action `{text}`: not a TEACh action{did_you_mean(words[0], TEACH_ACTIONS)}; "
                                f"expected one of {', '.join(TEACH_ACTIONS)}")
    if name not in INTERACTION_ACTIONS:
        if rest:
            raise ActionSyntaxError(f"action `{text}`: {name} takes no target, found `{' '.join(rest)}`")
        return Action(name)
    if len(rest) == 1:
        return Action(name, instance=rest[0])
    if len(rest) == 2:
        try:
            return Action(name, point=(float(rest[0]), float(rest[1])))
        except ValueError:
            pass
    raise ActionSyntaxError(f"action `{text}`: {name} needs a target, an instance id (`{name} Mug_0`) "
                            f"or a view point y x in [0, 1] (`{name} 0.5 0.5`)")


def action_text(action: Action) -> str:
    """The text `parse_action` reads back as the same action."""
    if action.instance is not None:
        return f"{action.name} {action.instance}"
    if action.point is not None:
        return f"{action.name} {action.point[0]:.3f} {action.point[1]:.3f}"
    return action.name
