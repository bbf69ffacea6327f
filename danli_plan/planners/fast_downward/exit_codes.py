"""What the exit codes of Fast Downward's translator and search mean, and the status each gives.

Exit codes (driver/returncodes.py of the bundled Fast Downward 26.6): 0 solved; 1-3 (plan found,
then out of memory/time, anytime searches) solved if a plan file exists; 10-13 unsolvable (12,
"search ended without a plan", is reported as unsolvable even for incomplete searches); 20/22/24
memout; 21/23 timeout; anything else, or death by a signal, error (SIGXCPU from the CPU backstop:
timeout).  This version has no exit code 25.
"""

from __future__ import annotations

import signal

# Exit codes of driver/returncodes.py (Fast Downward 26.6).
SUCCESS = 0
PLAN_FOUND_PARTIAL = {1, 2, 3}  # plan found, then out of memory and/or time (anytime search)
_UNSOLVABLE = {10, 11, 12, 13}
ANYTIME_ENDS = {12, 13}
"""How an iterated search ends when its last phase finds nothing cheaper: the plan files it wrote before count."""
_MEMOUT = {20, 22, 24}
_TIMEOUT = {21, 23}
TRANSLATE_OUT_OF_MEMORY = 20
TRANSLATE_CRITICAL_ERROR = 30
TRANSLATE_INPUT_ERROR = 31
_TRANSLATE_EXIT_CODE_MEANINGS = {
    0: "success",
    1: "error",
    2: "bad translator options",
    10: "translator proved the task unsolvable",
    20: "translator ran out of memory",
    21: "translator ran out of time",
    30: "translator critical error",
    31: "translator input error",
}
_SEARCH_EXIT_CODE_MEANINGS = {
    0: "success",
    1: "plan found, then out of memory",
    2: "plan found, then out of time",
    3: "plan found, then out of memory and time",
    11: "search proved the task unsolvable",
    12: "search ended without a plan (unsolvable or incomplete search)",
    13: "search proved the task unsolvable within the cost bound",
    22: "search ran out of memory",
    23: "search ran out of time",
    24: "search ran out of memory and time",
    32: "search critical error",
    33: "search input error (bad search string or SAS file)",
    34: "search configuration unsupported",
    35: "driver critical error",
    36: "driver input error",
    37: "driver unsupported",
}

def status_of(code: int | None, signum: int | None) -> str:
    """The result status for a failed translator or search process."""
    if signum == signal.SIGXCPU:  # the CPU-time backstop
        return "timeout"
    if signum is not None:
        return "error"
    if code in _UNSOLVABLE:
        return "unsolvable"
    if code in _MEMOUT:
        return "memout"
    if code in _TIMEOUT:
        return "timeout"
    return "error"


def describe(component: str, code: int | None, signum: int | None, tail: str) -> str:
    if signum is not None:
        try:
            name = signal.Signals(signum).name
        except ValueError:
            name = str(signum)
        head = f"{component} killed by signal {name}"
    else:
        meanings = (
            _TRANSLATE_EXIT_CODE_MEANINGS if component == "translator"
            else _SEARCH_EXIT_CODE_MEANINGS
        )
        meaning = meanings.get(code if code is not None else -1, "unknown exit code")
        head = f"{component} exit code {code} ({meaning})"
    return f"{head}: {tail}" if tail else head
