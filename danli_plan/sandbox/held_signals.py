"""Ctrl-C and SIGTERM held while the process forks, so that a run stopped then still stops.

A signal that arrives during `os.fork` (or a `Popen` with a `preexec_fn`) has its Python handler run inside
the interpreter's after-fork hooks, which report the `KeyboardInterrupt` as "ignored" and go on: the run
would carry on as if never interrupted. While held, a terminal signal is only noted (whichever thread the
kernel gives it to, its Python handler runs in the main thread); `release()` puts the handlers back and
delivers what was noted, at a point where the caller can clean up the child. The child drops what it inherited.
"""

from __future__ import annotations

import signal
import threading
from types import FrameType, TracebackType
from typing import Any

TERMINAL_SIGNALS = (signal.SIGINT, signal.SIGTERM)


class HeldSignals:
    """From entry until `release()` (or the end of the `with`), `TERMINAL_SIGNALS` are noted, not handled;
    `release()` restores the handlers and raises each noted signal again. Outside the main thread it does
    nothing (Python runs signal handlers in the main thread only, never inside another thread's fork)."""

    def __init__(self) -> None:
        self._handlers: dict[int, Any] = {}
        self.pending: list[int] = []

    def __enter__(self) -> HeldSignals:
        if threading.current_thread() is threading.main_thread():
            self._handlers = {signum: signal.signal(signum, self._note) for signum in TERMINAL_SIGNALS}
        return self

    def _note(self, signum: int, frame: FrameType | None) -> None:
        if signum not in self.pending:
            self.pending.append(signum)

    def release(self, *, deliver: bool = True) -> None:
        """Restore the handlers and, with `deliver`, raise the noted signals (in the parent: a Ctrl-C raises
        `KeyboardInterrupt` here); a child calls it with `deliver=False`. Only the first call acts."""
        handlers, self._handlers = self._handlers, {}
        for signum, handler in handlers.items():
            signal.signal(signum, signal.SIG_DFL if handler is None else handler)  # None: a handler set outside Python
        pending, self.pending = self.pending, []
        if handlers and deliver:
            for signum in pending:
                signal.raise_signal(signum)

    def __exit__(self, kind: type[BaseException] | None, error: BaseException | None,
                 traceback: TracebackType | None) -> None:
        self.release()
