"""The `SubgoalPredictor` protocol: dialog and action history in, completed and future subgoals out.

Implementations: the episode's gold subgoals (oracle), rules over the dialog, and the learned predictor in
`learned/`. They are chosen by name so that a user can plug in their own.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Protocol, runtime_checkable

from danli_plan.subgoal import Subgoal


@dataclass(frozen=True)
class SubgoalPrediction:
    """Subgoals the history shows done already, and those still to do, in order."""

    completed: tuple[Subgoal, ...]
    future: tuple[Subgoal, ...]


@runtime_checkable
class SubgoalPredictor(Protocol):
    """Reads an instance in the EDH layout (`dialog_history`, `driver_action_history`, ...) and predicts."""

    def predict(self, instance: Mapping[str, Any]) -> SubgoalPrediction: ...


def dialog_turns(instance: Mapping[str, Any]) -> Sequence[tuple[str, str]]:
    """The (speaker, utterance) pairs of an EDH-layout instance: TEACh's `dialog_history_cleaned` (typos
    mended) where the instance has it."""
    return [(str(role), str(text)) for role, text in instance.get("dialog_history_cleaned") or instance.get("dialog_history", [])]
