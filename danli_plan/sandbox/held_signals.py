"""Ctrl-C and SIGTERM held while the process forks, so that a run stopped then still stops.

A signal that arrives during `os.fork` (or a `Popen` with a `preexec_fn`) has its Python handler run inside
the interpreter's after-fork hooks, which report the `KeyboardInterrupt` as "ignored" and go on: the run
would carry on as if never interrupted. Held (blocked) over the fork, the signal is delivered when the parent
releases it, at a point where the caller can clean up the child; the child releases the mask it inherited.
"""

from __future__ import annotations

import signal
from types import TracebackType

TERMINAL_SIGNALS = frozenset({signal.SIGINT, signal.SIGTERM})


class HeldSignals:
    """Blocks `TERMINAL_SIGNALS` from entry until `release()` (or the end of the `with`), which restores the
    mask found on entry; `release()` may be called more than once (only the first call acts)."""

    def __init__(self) -> None:
        self._previous: set[int | signal.Signals] | None = None

    def __enter__(self) -> HeldSignals:
        self._previous = signal.pthread_sigmask(signal.SIG_BLOCK, TERMINAL_SIGNALS)
        return self

    def release(self) -> None:
        """Restore the mask: a signal that came while it was held is handled now (in the parent, it raises)."""
        previous, self._previous = self._previous, None
        if previous is not None:
            signal.pthread_sigmask(signal.SIG_SETMASK, previous)

    def __exit__(self, kind: type[BaseException] | None, error: BaseException | None,
                 traceback: TracebackType | None) -> None:
        self.release()
