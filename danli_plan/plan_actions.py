"""Plan steps of the household domain as TEACh agent actions: which TEACh action carries out a PDDL action,
and which of its arguments is the instance the action addresses (the receptacle of a Place, the container a
Pour fills). Goto and Search are not here: they become navigation."""

from __future__ import annotations

from danli_plan.plan import PlanStep

INTERACTIONS: dict[str, tuple[str, int]] = {
    "Pickup": ("Pickup", 0), "Place": ("Place", 1), "Open": ("Open", 0), "Close": ("Close", 0),
    "ToggleOn": ("ToggleOn", 0), "ToggleOff": ("ToggleOff", 0), "Slice": ("Slice", 0),
    "PourToFillable": ("Pour", 1), "PourToSink": ("Pour", 1),
}
"""PDDL action -> (TEACh action, index of the argument it addresses)."""
_BY_LOWER = {name.lower(): known for name, known in INTERACTIONS.items()}


def interaction(step: PlanStep) -> tuple[str, str] | None:
    """The TEACh action and target instance of an interaction step (PDDL names are case-insensitive); None for
    any other step."""
    known = _BY_LOWER.get(step.action.lower())
    if known is None:
        return None
    name, argument = known
    return name, step.args[argument]
