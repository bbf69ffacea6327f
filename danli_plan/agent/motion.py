"""The motion layer's protocol: how the executor turns Goto, facing and clicking into primitive actions.
`danli_plan.agent.navigator.Navigator` implements it on an occupancy map the agent builds as it goes."""

from __future__ import annotations

from collections.abc import Callable
from typing import Protocol

from danli_plan.agent.actor import Actor
from danli_plan.environment import Action
from danli_plan.world import Instance


class Motion(Protocol):
    """Primitive-level skills; each acts through `actor.act` so that limits and perception apply."""

    def look_around(self, actor: Actor) -> None:
        """Turn on the spot to see what is around."""

    def goto(self, actor: Actor, instance: Instance, until: Callable[[], bool] | None = None) -> str | None:
        """Walk to a pose from which the instance is in view and within reach; None on arrival (or as soon as `until`
        holds after a step: a search that sees what it looks for on the way stops there), else the error: `collision`
        (the cell is marked blocked, a retry computes a new path) or `no_path`."""

    def face(self, actor: Actor, instance: Instance, elsewhere: bool = True) -> bool:
        """Turn and look so that the instance is visible (with `elsewhere`, from other viewpoints too when it does not
        show from here); whether it is."""

    def step_closer(self, actor: Actor, target: str, elsewhere: bool = True) -> None:
        """Step once toward the target (recovery: step closer and retry) and face it there (`elsewhere`: as `face`)."""

    def click(self, actor: Actor, action: str, target: str) -> Action:
        """The interaction action on the target: a point inside its mask in the current view."""
