"""The one error hierarchy of danli: every message says where, what was expected, what was found, and a hint."""

from __future__ import annotations

import difflib
from collections.abc import Iterable


class DanliError(Exception):
    """Base of every error the toolkit raises on bad input; the command prints it as one line, exit 2."""

    exit_status = 2


class WorldStateError(DanliError):
    """A world-state file that does not follow the schema."""


class OntologyError(DanliError):
    """A domain's ontology or planning metadata that is malformed."""


class PDDLSyntaxError(DanliError):
    """PDDL text that does not parse; the message starts with file:line:col."""


class PDDLError(DanliError):
    """PDDL that parses but is inconsistent: undeclared names, wrong arities, wrong types."""


class SubgoalError(DanliError):
    """A subgoal that names an unknown predicate or class, or misses or has an extra destination."""


class PlannerError(DanliError):
    """An unknown or uninstalled planner, or a planner option it does not accept."""


class BackendError(DanliError):
    """An unknown execution backend, or one whose package is not installed (Ray)."""


class PlanFileError(DanliError):
    """A plan file that does not parse or names an action or object the problem does not have."""


class TeachError(DanliError):
    """A TEACh EDH instance (or an episode to export) that does not follow the layout: the message names the
    file and the field."""


def did_you_mean(word: str, choices: Iterable[str]) -> str:
    """A hint naming the closest known choice, or '' when nothing is close."""
    options = list(choices)
    lowered = {c.lower(): c for c in options}
    if word.lower() in lowered:
        return f" (did you mean `{lowered[word.lower()]}`?)"
    close = difflib.get_close_matches(word, options, n=1, cutoff=0.6)
    return f" (did you mean `{close[0]}`?)" if close else ""


class InstanceTextError(DanliError):
    """An EDH-layout instance the subgoal predictor cannot read: no dialog, malformed turns or actions."""


class SubgoalModelError(DanliError):
    """A subgoal-model folder that is missing, incomplete, or made for another ontology."""


class MissingExtraError(DanliError):
    """An optional extra (such as `learned`: torch, transformers) that a command needs is not installed."""


class RunInterrupted(DanliError):
    """A batch run stopped by SIGINT or SIGTERM: the records so far are kept, and the same command resumes it.

    The exit status is the shell's for the signal: 130 for SIGINT, 143 for SIGTERM.
    """

    def __init__(self, message: str, exit_status: int) -> None:
        super().__init__(message)
        self.exit_status = exit_status
