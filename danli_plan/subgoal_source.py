"""The `SubgoalPredictor` protocol: dialog and action history in, completed and future subgoals out.

Implementations: the episode's gold subgoals (oracle), rules over the dialog, and the learned predictor in
`learned/`. They are chosen by name so that a user can plug in their own.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from enum import Enum
from typing import Any, Protocol, runtime_checkable

from danli_plan.errors import InstanceTextError
from danli_plan.subgoal import Subgoal


class Horizon(Enum):
    """How far the future subgoals reach: to the end of the task (generated episodes' gold subgoals) or to the
    driver's next turn (a TEACh EDH instance, annotated from the state changes of its future segment)."""

    TASK = "task"
    SEGMENT = "segment"


def horizon_of(instance: Mapping[str, Any], where: str = "instance") -> Horizon:
    """An instance's horizon: its `danli_horizon` key, else TASK for a danli episode file and SEGMENT for an
    instance in TEACh's EDH layout."""
    stated = instance.get("danli_horizon")
    if stated is not None:
        try:
            return Horizon(stated)
        except ValueError:
            raise InstanceTextError(f"{where}: danli_horizon: expected one of {', '.join(h.value for h in Horizon)}, "
                                    f"found {stated!r}") from None
    return Horizon.TASK if instance.get("format") == "danli-episode" else Horizon.SEGMENT


@dataclass(frozen=True)
class SubgoalPrediction:
    """Subgoals the history shows done already, and those still to do, in order."""

    completed: tuple[Subgoal, ...]
    future: tuple[Subgoal, ...]


@runtime_checkable
class SubgoalPredictor(Protocol):
    """Reads an instance in the EDH layout (`dialog_history`, `driver_action_history`, ...) and predicts."""

    def predict(self, instance: Mapping[str, Any]) -> SubgoalPrediction: ...


@runtime_checkable
class BatchSubgoalPredictor(SubgoalPredictor, Protocol):
    """A predictor that reads many instances in one call (the learned model: one decoding loop for all), each to
    its own horizon (`danli_horizon`) unless `horizon` says one for all."""

    def predict_many(self, instances: Sequence[Mapping[str, Any]], *,
                     horizon: Horizon | None = None) -> list[SubgoalPrediction]: ...


def predict_all(source: SubgoalPredictor, instances: Sequence[Mapping[str, Any]]) -> list[SubgoalPrediction]:
    """`source`'s predictions of the instances, each to its own horizon: in one call when the source batches."""
    if isinstance(source, BatchSubgoalPredictor):
        return source.predict_many(instances)
    return [source.predict(instance) for instance in instances]


def dialog_turns(instance: Mapping[str, Any]) -> Sequence[tuple[str, str]]:
    """The (speaker, utterance) pairs of an EDH-layout instance: TEACh's `dialog_history_cleaned` (typos
    mended) where the instance has it."""
    turns = instance.get("dialog_history_cleaned") or instance.get("dialog_history") or []
    where = instance.get("instance_id", "instance")
    if not isinstance(turns, list):
        raise InstanceTextError(f"{where}: dialog_history: expected a list of [speaker, utterance] pairs, found {type(turns).__name__}")
    for n, turn in enumerate(turns):
        if not (isinstance(turn, (list, tuple)) and len(turn) >= 2 and all(isinstance(t, str) for t in turn[:2])):
            raise InstanceTextError(f"{where}: dialog_history[{n}]: expected [speaker, utterance], found {turn!r}"[:200])
    return [(turn[0], turn[1]) for turn in turns]
