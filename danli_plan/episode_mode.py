"""How an episode is run: EDH (Execution from Dialog History: from the instance's start, with the dialog and
the driver's actions so far) or TfD (Two-agent task From Dialog: from the game's start, with the whole
dialog and no action history, to the whole task's end)."""

from __future__ import annotations

import enum

from danli_plan.errors import DanliError, did_you_mean


class Mode(enum.Enum):
    EDH = "edh"
    TFD = "tfd"


class ModeError(DanliError):
    """A mode that is not `edh` or `tfd`, or a file built for the other mode."""


def mode_of(name: str) -> Mode:
    """The mode called `name` (`edh`, `tfd`)."""
    names = [m.value for m in Mode]
    if name not in names:
        raise ModeError(f"mode `{name}`: expected one of {', '.join(names)}{did_you_mean(name, names)}")
    return Mode(name)
