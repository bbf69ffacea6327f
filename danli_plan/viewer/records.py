"""What the viewer shows, one frozen record per agent step: the action and why (subgoal, plan step), what the
agent saw (frame ids), where it is and goes, its map layers, the instance table it believes in next to the
true instances, what changed since the step before, subgoal statuses, and the recovery decisions met there.

Images are referred to by id (danli_plan.viewer.images.ImageStore), so that repeated frames and maps are
stored once per episode.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum

from danli_plan.environment import Pose


class ChangeKind(StrEnum):
    ADDED = "added"
    REMOVED = "removed"
    CHANGED = "changed"


class SubgoalStatus(StrEnum):
    ACTIVE = "active"
    ACHIEVED = "achieved"
    FAILED = "failed"


@dataclass(frozen=True)
class ActionRecord:
    """A primitive action as sent, with the clicked point (y, x in [0, 1] of the view it was chosen on)."""

    name: str
    target: str | None
    point: tuple[float, float] | None
    success: bool
    reason: str | None


@dataclass(frozen=True)
class StateBelief:
    """One state of an instance and, where the perception gives one, its confidence."""

    name: str
    value: bool
    confidence: float | None = None
    certain: bool = False
    """Set by the agent's own action (certain until another action changes it)."""


@dataclass(frozen=True)
class BelievedInstance:
    """A row of the agent's instance table."""

    id: str
    class_name: str
    states: tuple[StateBelief, ...]
    parents: tuple[str, ...]
    first_seen: int
    position: tuple[float, float] | None
    """(x, z) on the floor."""
    size: tuple[float, float] | None
    excluded: bool = False
    held: bool = False


@dataclass(frozen=True)
class TrueInstance:
    """An instance as it really is (from the environment's true world, where it gives one)."""

    id: str
    class_name: str
    position: tuple[float, float] | None
    size: tuple[float, float] | None
    parents: tuple[str, ...]


@dataclass(frozen=True)
class Change:
    """What changed in the instance table since the step before."""

    id: str
    kind: ChangeKind
    detail: str


@dataclass(frozen=True)
class RecoveryRecord:
    """An exception and the recovery tree's decision, with the questions asked on the way and their answers."""

    error: str
    action: str
    target: str | None
    detail: str
    strategy: str
    reason: str
    path: tuple[tuple[str, bool], ...]


@dataclass(frozen=True)
class SubgoalRecord:
    subgoal: str
    status: SubgoalStatus
    nested: bool = False
    reason: str = ""


@dataclass(frozen=True)
class LayerRef:
    """A map layer of this step: its image id and where it lies (top-left corner (x0, z0), metres per pixel)."""

    name: str
    image: str
    origin: tuple[float, float]
    cell: float


@dataclass(frozen=True)
class StepRecord:
    """Everything the viewer shows at one step (`index` actions sent so far; 0 is the start)."""

    index: int
    action: ActionRecord | None
    subgoal: str | None
    plan: tuple[str, ...]
    plan_step: int | None
    """Index in `plan` of the step being executed (those before it are done)."""
    pose: Pose
    holding: str | None
    nav_target: str | None
    nav_point: tuple[float, float] | None
    frame: str | None
    depth: str | None
    layers: tuple[LayerRef, ...]
    believed: tuple[BelievedInstance, ...]
    truth: tuple[TrueInstance, ...]
    changes: tuple[Change, ...]
    subgoals: tuple[SubgoalRecord, ...]
    recoveries: tuple[RecoveryRecord, ...]
    notes: tuple[str, ...]
    """Other events since the step before: plans made, instances found, bindings, limits."""


@dataclass(frozen=True)
class GoalReport:
    """The task's goal conditions on the true world at the end."""

    total: int
    satisfied: int
    unmet: tuple[str, ...]
    success: bool


@dataclass(frozen=True)
class EpisodeTrace:
    """An episode as the viewer shows it: what it is, its dialog, its steps, the images they refer to."""

    episode: str
    task: str
    settings: str
    dialog: tuple[tuple[str, str], ...]
    steps: tuple[StepRecord, ...]
    images: dict[str, bytes]
    """PNG bytes by id."""
    extent: tuple[float, float, float, float] | None
    """(x0, z0, x1, z1) of the room, for the map."""
    goal: GoalReport | None = None
    palette: tuple[tuple[str, str], ...] = ()
    """Class name -> colour (#rrggbb), the frames' colours, for the map."""
