"""A one-line progress bar on stderr for long runs: items done of all, failures, time so far, and the rate."""

from __future__ import annotations

import sys
import time


class ProgressBar:
    """`step()` after each item; `close()` ends the line. Disabled, it prints nothing. With `failure=""` no
    failure count is shown; `note` adds a figure of the work so far (a training loss)."""

    def __init__(self, total: int, done: int = 0, enabled: bool = True, unit: str = "items", failure: str = "failed") -> None:
        self.total, self.done, self.resumed, self.failed = total, done, done, 0
        self.unit, self.failure = unit, failure
        self.enabled = enabled and total > 0
        self.start = time.perf_counter()
        self.note = ""
        self._draw()

    def step(self, failed: int = 0, note: str = "") -> None:
        self.done += 1
        self.failed += failed
        self.note = note or self.note
        self._draw()

    def _draw(self) -> None:
        if not self.enabled:
            return
        width = 30
        filled = int(width * self.done / self.total)
        elapsed = time.perf_counter() - self.start
        failures = f"{self.failed} {self.failure}, " if self.failure else ""
        note = f"{self.note}, " if self.note else ""
        rate = (self.done - self.resumed) / elapsed if elapsed > 0 else 0.0
        sys.stderr.write(f"\r[{'#' * filled}{'.' * (width - filled)}] {self.done}/{self.total} {self.unit}, "
                         f"{failures}{note}{elapsed:.0f} s, {rate:.1f}/s ")
        sys.stderr.flush()

    def close(self) -> None:
        if self.enabled:
            sys.stderr.write("\n")
