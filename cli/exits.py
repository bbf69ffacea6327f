"""How a command ends: what stops it becomes one line on stderr and an exit status, never a traceback
(shared by `danli` and the benchmark scripts)."""

from __future__ import annotations

import os
import sys
from collections.abc import Callable

from danli_plan.errors import DanliError, RunInterrupted


def run_reporting(run: Callable[[], int | None], prog: str = "danli") -> int:
    """Run a command (or a benchmark script's `main`) and turn what stops it into one line on stderr and an
    exit status: bad input 2, an interruption 128 + the signal (how to resume), a closed pipe 1; no traceback."""
    try:
        return int(run() or 0)
    except RunInterrupted as stop:
        print(f"{prog}: {stop}", file=sys.stderr)
        return stop.exit_status
    except DanliError as error:
        print(f"{prog}: error: {error}", file=sys.stderr)
        return error.exit_status
    except KeyboardInterrupt:
        print(f"{prog}: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        # The reader of our output went away (`danli ... | head`): stop quietly, as Unix tools do.
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 1
