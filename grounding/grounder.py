"""One frame at a time, detections to the instance table: point cloud, voxel map and floor map updates,
per-class matching (grounding.matching), state fusion and relations. Also told the effects of the agent's
own actions (it picked an instance up, put it somewhere, sliced it), which override what frames say."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace

import numpy as np

from danli_plan.detection import Detection
from danli_plan.environment import Pose
from danli_plan.ontology import Ontology
from danli_plan.world import Instance
from grounding.camera import NEAR, FrameCamera
from grounding.instances import InstanceTable, Sighting, TrackedInstance, sighting
from grounding.matching import GATE, ClassMatch, match_class
from grounding.occupancy import FloorMap
from grounding.pointcloud import PointCloud, point_cloud
from grounding.relations import Box, Boxes
from grounding.voxels import VoxelMap

MIN_POINTS = 1
"""Detections with fewer depth readings have no 3D extent and are left out."""
ESTABLISHED = 3
UNSETTLE_RADIUS = 1.5
"""Metres around what the agent acted on within which an action may change states (a knob and its burner)."""
CENTRE_WEIGHT = 0.1
SIZE_GATE = 0.5
"""The gate widens by this share of an instance's largest extent (up to 1 m): an opened cabinet shows its
back wall, half a metre behind the front that was seen before."""
TWIN_OVERLAP = 0.5
"""Intersection over union of two boxes of one class above which they are one instance registered twice."""
OCCLUSION_SLACK = 0.1
"""Metres in front of an instance's nearest point that a pixel's depth may be and still show it."""
NO_VOXELS = np.zeros(0, dtype=np.int64)
_CORNERS = np.array([(a, b, c) for a in (0.0, 1.0) for b in (0.0, 1.0) for c in (0.0, 1.0)])

Certain = Mapping[str, Mapping[str, bool]]


@dataclass(frozen=True)
class GroundingSettings:
    """How the grounding decides; the defaults are what the benchmark measured."""

    gate: float = GATE
    view_fraction: float = 0.004
    """A stored instance counts as in view when this share of the frame should show it unoccluded."""
    max_range: float = 5.0
    """Metres beyond which a stored instance is not expected to be detected."""
    look_alikes: tuple[tuple[str, ...], ...] = ()
    """Groups of classes that look alike (the domain's `perception.json`): a detection of one whose centroid
    lies in the box of an established instance of another is taken for that instance's class."""
    misses_to_remove: int = 2
    """Frames in a row that must show a stored instance and detect nothing of it before it is removed (1: at
    the first such frame, as DANLI's matching does)."""
    largest_extent: Mapping[str, float] = field(default_factory=dict)
    """Class -> the largest floor extent one instance has (the domain's `perception.json`): a detection that
    would grow an instance's box past it is not that instance (the cabinet beside it)."""


@dataclass(frozen=True)
class FrameResult:
    """What one frame did: per detection the id it became (None: left out), registered and removed ids."""

    assigned: tuple[str | None, ...]
    new: tuple[str, ...]
    removed: tuple[str, ...]
    changed: frozenset[str] = frozenset()
    """Ids whose record changed (box, states or parent)."""


@dataclass
class _Frame:
    cloud: PointCloud
    certain: Certain
    step: int
    assigned: list[str | None]
    in_view: set[str]
    new: list[str] = field(default_factory=list)
    removed: list[str] = field(default_factory=list)


class Grounder:
    """The grounded world of one episode: voxel map, floor map and instance table."""

    def __init__(self, ontology: Ontology, settings: GroundingSettings | None = None) -> None:
        self.ontology, self.settings = ontology, settings or GroundingSettings()
        self.table = InstanceTable()
        self.voxels: VoxelMap | None = None
        self.floor: FloorMap | None = None
        self.frame = 0
        self.masks: dict[str, np.ndarray] = {}
        """Id -> its mask in the latest frame, for the instances that frame showed."""
        self.placed: dict[str, str] = {}
        """Id -> the receptacle the agent put it in, certain until it is picked up again."""
        self._alike = {c: {o for g in self.settings.look_alikes if c in g for o in g if o != c}
                       for g in self.settings.look_alikes for c in g}
        """Class -> the classes that look like it."""

    # -- frames ----------------------------------------------------------------------------------
    def observe(self, pose: Pose, camera: FrameCamera, depth: np.ndarray, detections: Sequence[Detection], step: int,
                certain: Certain | None = None) -> FrameResult:
        """Ground one frame's detections (already checked against the frame) seen from `pose`; `certain`
        holds the states set by the agent's own actions (id -> state -> value)."""
        self.frame += 1
        cloud = point_cloud(camera, depth)
        if self.voxels is None or self.floor is None:
            self.voxels = VoxelMap.around(pose)
            origin = (float(self.voxels.origin[0]), float(self.voxels.origin[2]))
            self.floor = FloorMap(origin, (self.voxels.shape[2], self.voxels.shape[0]), self.voxels.size)
        voxels = self.voxels.pixel_voxels(cloud)
        boxes: list[Sighting | None] = []
        objects = np.zeros(depth.shape, dtype=bool)
        for detection in detections:
            objects |= detection.mask
            points = cloud.points[detection.mask & cloud.valid]
            boxes.append(sighting(points, NO_VOXELS) if len(points) >= MIN_POINTS else None)
        detections = self._relabel(detections, boxes)
        covered = self.voxels.update(cloud, voxels, [(d.class_name, d.mask) for d in detections])
        sightings = [None if s is None else replace(s, voxels=cells) for s, cells in zip(boxes, covered, strict=True)]
        self.floor.update(cloud, objects, pose)
        frame = _Frame(cloud, certain or {}, step, [None] * len(detections), self._in_view(cloud, certain or {}))
        by_class: dict[str, list[int]] = {}
        for k, (d, s) in enumerate(zip(detections, sightings, strict=True)):
            if s is not None:
                by_class.setdefault(d.class_name, []).append(k)
        for ident in frame.in_view:
            by_class.setdefault(self.table[ident].class_name, [])
        stored = self.table.by_class(lambda i: not i.carried and not i.gone)
        for class_name in sorted(by_class):
            self._match(class_name, by_class[class_name], stored.get(class_name, []), sightings, frame)
        self._merge_twins({i for i in frame.assigned if i is not None}, frame)
        self.masks = {}
        for k, assigned in enumerate(frame.assigned):
            if assigned is not None:
                self.table[assigned].belief.add(detections[k].states)
                self.masks[assigned] = detections[k].mask
        seen = {i for i in frame.assigned if i is not None}
        changed = self._relate(seen) | seen
        return FrameResult(tuple(frame.assigned), tuple(frame.new), tuple(frame.removed), frozenset(changed))

    def _merge_twins(self, seen: set[str], frame: _Frame) -> None:
        """A fixture (a class that cannot be picked up) seen in this frame whose box mostly overlaps another
        instance's of its class, not seen in this frame, is that instance registered twice (a cabinet whose door
        swung open): one of them stays (the one the agent's actions know, else the one seen in more frames),
        with both boxes. Things that can be picked up lie side by side (slices): matching keeps them apart."""
        boxed = self.table.by_class(lambda i: i.lo is not None and i.hi is not None and not i.carried and not i.gone)
        for ident in sorted(seen):
            instance = self.table.instances.get(ident)
            if (instance is None or instance.lo is None or instance.hi is None
                    or self.ontology.affords(instance.class_name, "pickupable")):
                continue
            for other in boxed.get(instance.class_name, []):
                if other.id in seen or other.id not in self.table or other.lo is None or other.hi is None:
                    continue
                if box_overlap(instance.lo, instance.hi, other.lo, other.hi) < TWIN_OVERLAP:
                    continue
                keep, drop = sorted((instance, other), key=lambda i: (i.id not in frame.certain and i.id not in self.placed,
                                                                        -len(i.frames), i.id))
                keep.absorb(drop)
                for held in self.table.instances.values():
                    if held.parent == drop.id:
                        held.parent = keep.id
                self.placed = {i: (keep.id if r == drop.id else r) for i, r in self.placed.items() if i != drop.id}
                self.table.remove(drop.id)
                frame.removed.append(drop.id)
                frame.assigned = [keep.id if a == drop.id else a for a in frame.assigned]
                if drop is instance:
                    break

    def _relabel(self, detections: Sequence[Detection], sightings: list[Sighting | None]) -> list[Detection]:
        """Detections with the class of the established instance (seen in ESTABLISHED frames) of a look-alike
        class whose box holds their centroid: one confused frame neither registers a twin nor removes it."""
        result = list(detections)
        if not any(self._alike.get(d.class_name) for d in detections):
            return result
        established = [i for i in self.table.instances.values()
                       if i.lo is not None and len(i.frames) >= ESTABLISHED and not i.carried and not i.gone]
        for k, (detection, seen) in enumerate(zip(detections, sightings, strict=True)):
            others = self._alike.get(detection.class_name)
            if not others or seen is None:
                continue
            holders = [i for i in established if i.class_name in others
                       and bool(np.all((i.lo <= seen.centroid) & (seen.centroid <= i.hi)))]
            if holders:
                result[k] = replace(detection, class_name=max(holders, key=lambda i: len(i.frames)).class_name)
        return result

    def _match(self, class_name: str, rows: list[int], stored: list[TrackedInstance], sightings: list[Sighting | None],
               frame: _Frame) -> None:
        """Match the class's detections (`rows`, each with a sighting) with its `stored` instances (neither
        carried nor gone)."""
        in_view = np.array([i.id in frame.in_view for i in stored], dtype=bool)
        if not rows and not in_view.any():
            return
        seen = [s for s in (sightings[k] for k in rows) if s is not None]
        if seen:
            distance, gap = match_costs(seen, [i.box for i in stored], self.settings.largest_extent.get(class_name))
            result = match_class(distance, gap, in_view, self.settings.gate)
        else:  # nothing of the class detected: the instances in view are gone
            result = ClassMatch((), (), tuple(int(b) for b in np.flatnonzero(in_view)))
        for a, b in result.pairs:
            stored[b].merge(seen[a], self.frame, frame.step)
            frame.assigned[rows[a]] = stored[b].id
        for a in result.new:
            instance = self.table.register(class_name)
            instance.merge(seen[a], self.frame, frame.step)
            frame.assigned[rows[a]] = instance.id
            frame.new.append(instance.id)
        for b in result.removed:
            stored[b].misses += 1
            if stored[b].misses < self.settings.misses_to_remove:
                continue
            self.table.remove(stored[b].id)
            self.placed.pop(stored[b].id, None)
            frame.removed.append(stored[b].id)

    def _in_view(self, cloud: PointCloud, certain: Certain) -> set[str]:
        """The stored instances the frame should show: box in front of the camera and within range,
        centroid in the frame, enough of its image unoccluded, not carried, gone, or in a closed receptacle."""
        candidates = [i for i in self.table.instances.values()
                      if i.box is not None and not i.carried and not i.gone and not self._enclosed(i, certain)]
        if not candidates:
            return set()
        lo = np.array([i.box[0] for i in candidates])  # type: ignore[index]
        hi = np.array([i.box[1] for i in candidates])  # type: ignore[index]
        camera, depth = cloud.camera, cloud.depth
        height, width = depth.shape
        rows, columns, z = camera.project(lo[:, None, :] + (hi - lo)[:, None, :] * _CORNERS[None])
        cr, cc, cz = camera.project((lo + hi) / 2)
        ok = ((z > NEAR).all(axis=1) & (cr >= 0) & (cr < height) & (cc >= 0) & (cc < width)
              & (cz <= self.settings.max_range))
        r0 = np.clip(np.floor(rows.min(axis=1)), 0, height).astype(int)
        r1 = np.clip(np.ceil(rows.max(axis=1)), 0, height).astype(int)
        c0 = np.clip(np.floor(columns.min(axis=1)), 0, width).astype(int)
        c1 = np.clip(np.ceil(columns.max(axis=1)), 0, width).astype(int)
        nearest = z.min(axis=1) - OCCLUSION_SLACK
        wanted = self.settings.view_fraction * height * width
        result = set()
        for k in np.flatnonzero(ok & (r1 > r0) & (c1 > c0)):
            window = depth[r0[k]:r1[k], c0[k]:c1[k]]
            if np.count_nonzero((window >= nearest[k]) | (window == 0)) >= wanted:
                result.add(candidates[k].id)
        return result

    def _enclosed(self, instance: TrackedInstance, certain: Certain) -> bool:
        """Inside a receptacle that is closed (as far as the grounding or the agent's actions know)."""
        parent = self.table.instances.get(instance.parent or "")
        if parent is None:
            return False
        states, _ = parent.belief.fused(certain.get(parent.id))
        return "isOpen" in states and not states["isOpen"]

    def _relate(self, seen: set[str]) -> set[str]:
        """Parents from the boxes (the agent's placements stay) for the instances seen in this frame and
        those whose parent is gone; the ids whose parent changed."""
        boxes = [Box(i.id, i.class_name, *i.box) for i in self.table.instances.values()
                 if i.box is not None and not i.carried and not i.gone]
        every = Boxes(boxes, self.ontology)
        changed = set()
        for box in boxes:
            instance = self.table[box.id]
            if box.id not in seen and box.id not in self.placed and (instance.parent is None or instance.parent in self.table):
                continue
            parent = self.placed.get(box.id) or every.parent_of(box)
            if parent != instance.parent:
                instance.parent = parent
                changed.add(box.id)
        return changed

    # -- the agent's own actions -----------------------------------------------------------------
    def picked_up(self, ident: str) -> None:
        """The agent holds the instance: it is nowhere in the room until it is put down."""
        instance = self.table.instances.get(ident)
        if instance is not None:
            instance.moved(None)
            instance.parent = None
            self.placed.pop(ident, None)

    def put(self, ident: str, receptacle: str) -> None:
        """The agent put the instance in or on the receptacle: it is sought there until seen again."""
        instance, target = self.table.instances.get(ident), self.table.instances.get(receptacle)
        if instance is None:
            return
        instance.moved(target.box if target is not None else None)
        instance.carried = False
        if target is not None:
            instance.parent = receptacle
            self.placed[ident] = receptacle

    def sliced(self, ident: str) -> None:
        """The instance was sliced: its pieces replace it in the room, it stays in the table."""
        instance = self.table.instances.get(ident)
        if instance is not None:
            instance.gone = True

    def unsettle_near(self, ident: str, radius: float = UNSETTLE_RADIUS) -> None:
        """The agent's action on the instance may have changed it and what is near it (in it, on the burner it
        heats, in the sink the faucet fills): unsettle their state evidence."""
        target = self.table.instances.get(ident)
        centre = target.centroid if target is not None else None
        if centre is None:
            return
        for instance in self.table.instances.values():
            other = instance.centroid
            if instance.carried or (other is not None and float(np.linalg.norm(other - centre)) <= radius):
                instance.belief.unsettle()

    def held(self, class_name: str) -> str:
        """Register an instance the agent holds before it ever saw it (known by its class only)."""
        instance = self.table.register(class_name)
        instance.carried = True
        return instance.id

    # -- what it believes ------------------------------------------------------------------------
    def instance(self, ident: str, certain: Mapping[str, bool] | None = None) -> Instance:
        """An instance of the table as the agent's world representation holds it."""
        tracked = self.table[ident]
        states, confidence = tracked.belief.fused(certain)
        box = tracked.box
        centroid = size = None
        if box is not None:
            centroid = tuple(round(float(v), 4) for v in (box[0] + box[1]) / 2)
            size = tuple(round(float(v), 4) for v in box[1] - box[0])
        parents = (tracked.parent,) if tracked.parent and tracked.parent in self.table else ()
        return Instance(ident, tracked.class_name, True, states, parents, centroid, size, confidence)  # type: ignore[arg-type]


def match_costs(seen: Sequence[Sighting], boxes: Sequence[tuple[np.ndarray, np.ndarray] | None],
                largest: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """(D, V) costs of detections against stored instances' boxes (None: no box, never matched); a pair whose
    boxes together would span more than `largest` metres on the floor (x or z) never matches.

    The distance runs from a detection's centroid to the instance's box (a part of an object seen at the
    border of the view has its centroid inside the object's box, not at its centre), plus a tenth of the
    distance between the centroids, so that ties go to the nearer centre. The gap is the distance between
    the boxes (0 when they touch or overlap), less SIZE_GATE of the instance's largest extent (up to 1 m).
    """
    distance = np.full((len(seen), len(boxes)), 1e6)
    gap = np.full((len(seen), len(boxes)), np.inf)
    having = [b for b, box in enumerate(boxes) if box is not None]
    if not seen or not having:
        return distance, gap
    blo = np.array([boxes[b][0] for b in having])[None]  # type: ignore[index]
    bhi = np.array([boxes[b][1] for b in having])[None]  # type: ignore[index]
    slo = np.array([s.lo for s in seen])[:, None]
    shi = np.array([s.hi for s in seen])[:, None]
    centroid = (slo + shi) / 2
    inside = np.linalg.norm(np.maximum(np.maximum(blo - centroid, centroid - bhi), 0.0), axis=-1)
    distance[:, having] = inside + CENTRE_WEIGHT * np.linalg.norm(centroid - (blo + bhi) / 2, axis=-1)
    apart = np.linalg.norm(np.maximum(np.maximum(blo - shi, slo - bhi), 0.0), axis=-1)
    gap[:, having] = apart - SIZE_GATE * np.minimum((bhi - blo).max(axis=-1), 1.0)
    if largest is not None:
        span = (np.maximum(shi, bhi) - np.minimum(slo, blo))[..., [0, 2]].max(axis=-1)
        gap[:, having] = np.where(span > largest, np.inf, gap[:, having])
    return distance, gap


def box_overlap(alo: np.ndarray, ahi: np.ndarray, blo: np.ndarray, bhi: np.ndarray) -> float:
    """Intersection over union of two axis-aligned boxes (extents of at least 1 cm)."""
    inter = float(np.prod(np.maximum(np.minimum(ahi, bhi) - np.maximum(alo, blo), 0.0)))
    union = float(np.prod(np.maximum(ahi - alo, 0.01)) + np.prod(np.maximum(bhi - blo, 0.01))) - inter
    return inter / union if union > 0 else 0.0
