"""The methods a perception from frames adds to `Perception` (`FramePerception`), as no-ops: test perceptions that
only need to count as one from frames (the search asks whether there is one; the executor matches its own ids)."""

from __future__ import annotations

from typing import Any


class NoFrames:
    """Sees nothing of its own: no point on an instance, no map, no poses, no figures."""

    def acted(self, action: Any, result: Any, target: str | None) -> None: ...

    def sees(self, ident: str) -> bool:
        return False

    def refresh(self) -> None: ...

    def point_on(self, ident: str) -> tuple[float, float] | None:
        return None

    def occupancy(self) -> Any:
        return None

    def seen_from(self, ident: str) -> tuple[Any, ...]:
        return ()

    def figures(self, truth: Any, held: str | None) -> Any:
        return None
