"""A one-line progress bar on stderr for long runs: items done of all, failures, time so far."""

from __future__ import annotations

import sys
import time


class ProgressBar:
    """`step()` after each item; `close()` ends the line. Disabled, it prints nothing."""

    def __init__(self, total: int, done: int = 0, enabled: bool = True, unit: str = "items", failure: str = "failed") -> None:
        self.total, self.done, self.failed = total, done, 0
        self.unit, self.failure = unit, failure
        self.enabled = enabled and total > 0
        self.start = time.perf_counter()
        self._draw()

    def step(self, failed: int = 0) -> None:
        self.done += 1
        self.failed += failed
        self._draw()

    def _draw(self) -> None:
        if not self.enabled:
            return
        width = 30
        filled = int(width * self.done / self.total)
        elapsed = time.perf_counter() - self.start
        sys.stderr.write(f"\r[{'#' * filled}{'.' * (width - filled)}] {self.done}/{self.total} {self.unit}, "
                         f"{self.failed} {self.failure}, {elapsed:.0f} s")
        sys.stderr.flush()

    def close(self) -> None:
        if self.enabled:
            sys.stderr.write("\n")
