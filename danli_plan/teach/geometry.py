"""Boxes of real TEACh objects: the bounding box a record gives, or a class's default box placed at the
position its objectId encodes (`domains/<domain>/object_sizes.json`: a size, and where on the box an
AI2-THOR position sits: the bottom of a mug, the centre of a tomato, the top of a counter)."""

from __future__ import annotations

import enum
from collections.abc import Mapping
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

from danli_plan.domain import DomainSpec
from danli_plan.errors import TeachError, did_you_mean
from danli_plan.files import read_json
from danli_plan.world import Vector

SIZES_FILE = "object_sizes.json"


class Anchor(enum.Enum):
    """Where the position of an AI2-THOR object sits on its box."""

    BOTTOM = "bottom"
    CENTRE = "centre"
    TOP = "top"


class Source(enum.Enum):
    """Where a box's position and size came from."""

    RECORD = "record"
    """The record's bounding box (centre and size)."""
    POSITION = "position"
    """The record's `position`, with the class's default size."""
    OBJECT_ID = "object id"
    """The position the objectId encodes, with the class's default size."""


@dataclass(frozen=True)
class ClassBox:
    size: Vector
    anchor: Anchor


@dataclass(frozen=True)
class Box:
    """An axis-aligned box: its lowest and highest corners."""

    lo: Vector
    hi: Vector

    @property
    def centre(self) -> Vector:
        return ((self.lo[0] + self.hi[0]) / 2, (self.lo[1] + self.hi[1]) / 2, (self.lo[2] + self.hi[2]) / 2)

    @property
    def size(self) -> Vector:
        return (self.hi[0] - self.lo[0], self.hi[1] - self.lo[1], self.hi[2] - self.lo[2])

    def covers(self, x: float, z: float, tolerance: float) -> bool:
        """Whether the floor point (x, z) lies over the box's footprint widened by `tolerance`."""
        return self.lo[0] - tolerance <= x <= self.hi[0] + tolerance and self.lo[2] - tolerance <= z <= self.hi[2] + tolerance

    def footprint_distance(self, x: float, z: float) -> float:
        dx = max(self.lo[0] - x, 0.0, x - self.hi[0])
        dz = max(self.lo[2] - z, 0.0, z - self.hi[2])
        return float((dx * dx + dz * dz) ** 0.5)


def class_boxes(domain: DomainSpec) -> Mapping[str, ClassBox]:
    """The default box of every class of the domain (an error names the file and class when one is missing)."""
    return _load(domain.folder / SIZES_FILE, tuple(sorted(domain.ontology.classes)))


@lru_cache(maxsize=4)
def _load(path: Path, classes: tuple[str, ...]) -> Mapping[str, ClassBox]:
    data = read_json(path, TeachError, "object sizes", f"a domain that imports TEACh scenes needs {SIZES_FILE}")
    table = data.get("classes") if isinstance(data, dict) else None
    if not isinstance(table, dict):
        raise TeachError(f"{path}: classes: expected an object of class -> {{size, anchor}}")
    boxes: dict[str, ClassBox] = {}
    for name, entry in table.items():
        boxes[name] = _entry(path, name, entry)
    missing = [c for c in classes if c not in boxes]
    if missing:
        raise TeachError(f"{path}: classes: no default size for `{missing[0]}` ({len(missing)} classes missing); add "
                         f'"{missing[0]}": {{"size": [x, y, z], "anchor": "bottom"}}')
    return boxes


def _entry(path: Path, name: str, entry: Any) -> ClassBox:
    where = f"{path}: classes.{name}"
    size = entry.get("size") if isinstance(entry, dict) else None
    if not (isinstance(size, list) and len(size) == 3 and all(isinstance(v, (int, float)) and v >= 0 for v in size)):
        raise TeachError(f"{where}.size: expected [x, y, z], three sizes in metres >= 0, found {size!r}")
    anchor = entry.get("anchor", "bottom")
    names = [a.value for a in Anchor]
    if anchor not in names:
        raise TeachError(f"{where}.anchor: expected one of {', '.join(names)}, found {anchor!r}{did_you_mean(str(anchor), names)}")
    return ClassBox((float(size[0]), float(size[1]), float(size[2])), Anchor(anchor))


def record_box(record: Mapping[str, Any], encoded: Vector, default: ClassBox) -> tuple[Box, Source]:
    """The object's box: the record's bounding box when it has a size, else the default box placed at the
    record's `position` or else at the position the objectId encodes (`encoded`)."""
    box = record.get("axisAlignedBoundingBox")
    if isinstance(box, dict):
        centre, size = _vector(box.get("center")), _vector(box.get("size"))
        if centre is not None and size is not None and min(size) > 0:
            return _around(centre, size), Source.RECORD
    position = _vector(record.get("position"))
    return placed(position or encoded, default), Source.POSITION if position is not None else Source.OBJECT_ID


def placed(position: Vector, default: ClassBox) -> Box:
    """A class's default box with its anchor at `position`."""
    x, y, z = position
    sy = default.size[1]
    cy = {Anchor.BOTTOM: y + sy / 2, Anchor.CENTRE: y, Anchor.TOP: y - sy / 2}[default.anchor]
    return _around((x, cy, z), default.size)


def inside(box: Box, container: Box) -> Box:
    """`box` moved the least distance that puts it inside `container` (centred on an axis it is too big for)."""
    shift = []
    for k in range(3):
        room = container.size[k] - box.size[k]
        if room <= 0:
            shift.append(container.centre[k] - box.centre[k])
        else:
            shift.append(min(max(box.lo[k], container.lo[k]), container.lo[k] + room) - box.lo[k])
    lo = tuple(v + d for v, d in zip(box.lo, shift, strict=True))
    hi = tuple(v + d for v, d in zip(box.hi, shift, strict=True))
    return Box(lo, hi)  # type: ignore[arg-type]


def _around(centre: Vector, size: Vector) -> Box:
    (x, y, z), (sx, sy, sz) = centre, size
    return Box((x - sx / 2, y - sy / 2, z - sz / 2), (x + sx / 2, y + sy / 2, z + sz / 2))


def _vector(value: Any) -> Vector | None:
    if isinstance(value, dict) and all(isinstance(value.get(k), (int, float)) and not isinstance(value.get(k), bool) for k in "xyz"):
        return (float(value["x"]), float(value["y"]), float(value["z"]))
    return None
