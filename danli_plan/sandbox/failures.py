"""Why a sandboxed child gave no result, as values that survive pickling across the process boundary."""

from __future__ import annotations

import enum
from dataclasses import dataclass


class FailureKind(enum.Enum):
    """What went wrong in a child; callers branch on this, never on a message."""

    TIMEOUT = "timeout"
    """The deadline passed; the child and its process group were killed."""
    MEMORY = "memory"
    """The child ran out of memory (a `MemoryError` under its address-space limit)."""
    RAISED = "raised"
    """The child's function raised; `Failure.error` holds the exception when it could be pickled."""
    DIED = "died"
    """The child ended without handing back a result (a crash or a signal)."""


@dataclass(frozen=True)
class Failure:
    """A child's failure: its kind, a one-line message and, for `RAISED`, the exception itself."""

    kind: FailureKind
    message: str
    error: BaseException | None = None


class SandboxFailure(Exception):
    """Raised in the parent for a child that gave no result; `.failure` says why."""

    def __init__(self, failure: Failure) -> None:
        super().__init__(failure.message)
        self.failure = failure

    @property
    def kind(self) -> FailureKind:
        return self.failure.kind

    def __reduce__(self) -> tuple[type[SandboxFailure], tuple[Failure]]:
        return SandboxFailure, (self.failure,)
