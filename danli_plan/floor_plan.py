"""Room geometry on a 0.25 m grid: which cells of the floor are inside the room, and the walls around them.

A floor plan is a grid of square cells whose `rows` are strings, `.` for floor inside the room and `#` for
wall mass outside it; row k covers z in [z0 + k * cell, z0 + (k + 1) * cell] and column j covers x likewise.
The agent stands at cell centres. The layout is documented in docs/simulator.md.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import Any

import numpy as np

from danli_plan.errors import DanliError

FORMAT = "danli-floor-plan"
VERSION = 1
CELL = 0.25
WALL_HEIGHT = 2.5


class FloorPlanError(DanliError):
    """A floor-plan dict that does not follow the format; the message names the field."""


@dataclass(frozen=True)
class FloorPlan:
    """A room: its cells (`.` floor, `#` outside), the grid origin (x0, z0) in metres, and a name that says
    which layout it is (unseen scenes use names that seen scenes never use)."""

    rows: tuple[str, ...]
    origin: tuple[float, float] = (0.0, 0.0)
    cell: float = CELL
    name: str = "room"
    room: str = "kitchen"
    wall_height: float = WALL_HEIGHT

    @property
    def shape(self) -> tuple[int, int]:
        """(rows along z, columns along x)."""
        return len(self.rows), len(self.rows[0]) if self.rows else 0

    @cached_property
    def inside(self) -> np.ndarray:
        """Boolean (rows, columns): True where the cell is floor inside the room."""
        return np.array([[c == "." for c in row] for row in self.rows], dtype=bool)

    @property
    def extent(self) -> tuple[float, float, float, float]:
        """(x0, z0, x1, z1) of the grid in metres."""
        n, m = self.shape
        x0, z0 = self.origin
        return x0, z0, x0 + m * self.cell, z0 + n * self.cell

    def cell_of(self, x: float, z: float) -> tuple[int, int]:
        """The (row, column) of the cell holding the point (may lie outside the grid)."""
        return int(np.floor((z - self.origin[1]) / self.cell)), int(np.floor((x - self.origin[0]) / self.cell))

    def centre(self, row: int, column: int) -> tuple[float, float]:
        """(x, z) of a cell's centre."""
        return (round(self.origin[0] + (column + 0.5) * self.cell, 4), round(self.origin[1] + (row + 0.5) * self.cell, 4))

    def is_inside(self, x: float, z: float) -> bool:
        row, column = self.cell_of(x, z)
        n, m = self.shape
        return 0 <= row < n and 0 <= column < m and self.rows[row][column] == "."

    @cached_property
    def wall_boxes(self) -> tuple[tuple[tuple[float, float, float], tuple[float, float, float]], ...]:
        """The wall mass as boxes (lo, hi): one per run of outside cells in a row, plus a border around the
        grid, so that rays and the agent stay in the room."""
        x0, z0, x1, z1 = self.extent
        h, c, t = self.wall_height, self.cell, 1.0
        boxes = [((x0 - t, 0.0, z0 - t), (x1 + t, h, z0)), ((x0 - t, 0.0, z1), (x1 + t, h, z1 + t)),
                 ((x0 - t, 0.0, z0), (x0, h, z1)), ((x1, 0.0, z0), (x1 + t, h, z1))]
        for k, row in enumerate(self.rows):
            j = 0
            while j < len(row):
                if row[j] == "#":
                    start = j
                    while j < len(row) and row[j] == "#":
                        j += 1
                    boxes.append(((x0 + start * c, 0.0, z0 + k * c), (x0 + j * c, h, z0 + (k + 1) * c)))
                else:
                    j += 1
        return tuple(boxes)

    def to_dict(self) -> dict[str, Any]:
        return {"format": FORMAT, "version": VERSION, "name": self.name, "room": self.room, "cell": self.cell,
                "origin": [self.origin[0], self.origin[1]], "wall_height": self.wall_height, "rows": list(self.rows)}

    @staticmethod
    def from_dict(data: Any, source: str = "<floor plan>") -> FloorPlan:
        """Read a dict written by `to_dict`; a malformed one is a FloorPlanError naming the field."""
        def fail(where: str, expected: str, found: Any) -> FloorPlanError:
            return FloorPlanError(f"{source}: {where}: expected {expected}, found {found!r}")

        if not isinstance(data, dict):
            raise fail("$", "a JSON object", type(data).__name__)
        if data.get("format") != FORMAT:
            raise fail("format", f"`{FORMAT}`", data.get("format"))
        if data.get("version") != VERSION:
            raise fail("version", str(VERSION), data.get("version"))
        rows = data.get("rows")
        if not isinstance(rows, list) or not rows or not all(isinstance(r, str) for r in rows):
            raise fail("rows", "a non-empty list of strings of `.` and `#`", rows)
        for k, row in enumerate(rows):
            if len(row) != len(rows[0]) or set(row) - {".", "#"}:
                raise fail(f"rows[{k}]", f"{len(rows[0])} characters, each `.` or `#`", row)
        if "." not in "".join(rows):
            raise fail("rows", "at least one floor cell `.`", rows)
        origin = data.get("origin", [0.0, 0.0])
        if not (isinstance(origin, list) and len(origin) == 2 and all(_number(v) for v in origin)):
            raise fail("origin", "[x0, z0] in metres", origin)
        cell = data.get("cell", CELL)
        if not _number(cell) or cell <= 0:
            raise fail("cell", "a positive number of metres", cell)
        height = data.get("wall_height", WALL_HEIGHT)
        if not _number(height) or height <= 0:
            raise fail("wall_height", "a positive number of metres", height)
        for key in ("name", "room"):
            if not isinstance(data.get(key, ""), str):
                raise fail(key, "a string", data.get(key))
        return FloorPlan(tuple(rows), (float(origin[0]), float(origin[1])), float(cell), data.get("name", "room"),
                         data.get("room", "kitchen"), float(height))


def _number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def rectangle(x0: float, z0: float, x1: float, z1: float, name: str = "room", room: str = "kitchen") -> FloorPlan:
    """A rectangular room whose grid covers [x0, x1] x [z0, z1] (snapped outwards to whole cells)."""
    columns = max(1, int(np.ceil((x1 - x0) / CELL - 1e-9)))
    rows = max(1, int(np.ceil((z1 - z0) / CELL - 1e-9)))
    return FloorPlan(tuple("." * columns for _ in range(rows)), (x0, z0), CELL, name, room)
