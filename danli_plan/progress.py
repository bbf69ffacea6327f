"""A one-line progress bar on stderr for long work (training, batch prediction)."""

from __future__ import annotations

import sys
import time


class ProgressBar:
    """`[#####.....] 120/900 steps, loss 0.41, 35 s`, redrawn in place at most five times a second; scripts
    pass `enabled=False` to keep their logs clean."""

    def __init__(self, total: int, unit: str, done: int = 0, enabled: bool = True) -> None:
        self.total, self.done, self.unit = total, done, unit
        self.enabled = enabled and total > 0
        self.start = time.perf_counter()
        self.note = ""
        self._drawn = 0.0

    def update(self, done: int, note: str = "") -> None:
        self.done, self.note = done, note or self.note
        now = time.perf_counter()
        if now - self._drawn >= 0.2 or done >= self.total:
            self._drawn = now
            self._draw()

    def _draw(self) -> None:
        if not self.enabled:
            return
        width = 30
        filled = int(width * min(self.done, self.total) / self.total)
        note = f", {self.note}" if self.note else ""
        sys.stderr.write(f"\r[{'#' * filled}{'.' * (width - filled)}] {self.done}/{self.total} {self.unit}{note}, "
                         f"{time.perf_counter() - self.start:.0f} s ")
        sys.stderr.flush()

    def close(self) -> None:
        if self.enabled:
            self._draw()
            sys.stderr.write("\n")
