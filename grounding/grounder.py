"""One frame at a time, detections to the instance table: point cloud, voxel map and floor map updates,
per-class matching (grounding.matching), state fusion and relations. Also told the effects of the agent's
own actions (it picked an instance up, put it somewhere, sliced it), which override what frames say."""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

from danli_plan.detection import Detection, look_alike_classes
from danli_plan.environment import Pose
from danli_plan.ontology import Ontology
from danli_plan.world import Instance, Vector
from grounding.camera import NEAR, FrameCamera
from grounding.depth_filter import depth_error, labels_at, smooth_depth, smoothing_radius
from grounding.instances import InstanceTable, Sighting, TrackedInstance, boxes
from grounding.matching import GATE, ClassMatch, look_alike_costs, match_class, pair_costs
from grounding.occupancy import FloorMap
from grounding.pointcloud import PointCloud, point_cloud
from grounding.relations import Boxes, Holders
from grounding.twins import box_overlap, overlaps
from grounding.voxels import VoxelMap

TWIN_OVERLAP = 0.5
"""Intersection over union of two boxes of one class above which they are one instance registered twice."""
OCCLUSION_SLACK = 0.1
"""Metres in front of an instance's nearest point that a pixel's depth may be and still show it."""
_NO_BOX = (np.full(3, np.nan), np.full(3, np.nan))
"""The box of an instance that has none, in the cost arrays (grounding.matching: never matched)."""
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
    """Groups of classes that look alike (the domain's `perception.json`): a detection of one may be matched,
    at a cost, with an instance of another whose box holds its centroid, and an instance takes the class most
    of its frames detected."""
    misses_to_remove: int = 2
    """Frames in a row that must show a stored instance and detect nothing of it before it is removed (1: at
    the first such frame, as DANLI's matching does)."""
    depth_smoothing: int | None = None
    """Pixels on each side that the depth is smoothed over before it is unprojected (grounding.depth_filter;
    0: the depth as it comes; None: as many as the error each frame shows needs, 0 for a clean frame)."""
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
    areas: tuple[int, ...] = ()
    """Per detection, the pixels its mask covers (`Detection.area`)."""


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
        self.alike = look_alike_classes(self.settings.look_alikes)
        """Class -> the classes that look like it."""
        self._kind = {c: min([c, *others]) for c, others in self.alike.items()}
        """Class -> the name of its kind, the first of it and its look-alikes: matching goes kind by kind."""
        self.holders = Holders(ontology)

    # -- frames ----------------------------------------------------------------------------------
    def observe(self, pose: Pose, camera: FrameCamera, depth: np.ndarray, detections: Sequence[Detection], step: int,
                certain: Certain | None = None) -> FrameResult:
        """Ground one frame's detections (already checked against the frame) seen from `pose`; `certain`
        holds the states set by the agent's own actions (id -> state -> value)."""
        self.frame += 1
        certain = certain or {}
        flat = [d.mask.reshape(-1).nonzero()[0] for d in detections]  # np.flatnonzero without its wrapper's cost
        labels = labels_at(flat, depth.shape)
        radius = self.settings.depth_smoothing
        if radius is None:
            radius = smoothing_radius(depth_error(depth, labels))
        cloud = point_cloud(camera, smooth_depth(depth, labels, radius))
        if self.voxels is None or self.floor is None:
            self.voxels = VoxelMap.around(pose)
            origin = (float(self.voxels.origin[0]), float(self.voxels.origin[2]))
            self.floor = FloorMap(origin, (self.voxels.shape[2], self.voxels.shape[0]), self.voxels.size)
        voxels = self.voxels.pixel_voxels(cloud)
        pixels = cloud.readings(flat)
        bounds = boxes(cloud.columns, pixels)
        objects = labels >= 0
        covered = self.voxels.update(cloud, voxels, [(d.class_name, p) for d, p in zip(detections, pixels, strict=True)])
        sightings = [None if b is None else Sighting(b[0], b[1], cells, len(p))
                     for b, cells, p in zip(bounds, covered, pixels, strict=True)]
        self.floor.update(cloud, objects, pose)
        frame = _Frame(cloud, certain, step, [None] * len(detections), self._in_view(cloud, certain))
        self._match_all(detections, sightings, frame)
        self._merge_twins({i for i in frame.assigned if i is not None}, frame)
        if self.alike:
            self._reclass({i for i in frame.assigned if i is not None}, frame)
        self.masks = {}
        for k, assigned in enumerate(frame.assigned):
            if assigned is not None:
                self.table[assigned].belief.add(detections[k].states)
                self.masks[assigned] = detections[k].mask
        seen = {i for i in frame.assigned if i is not None}
        changed = self._relate(seen) | seen
        return FrameResult(tuple(frame.assigned), tuple(frame.new), tuple(frame.removed), frozenset(changed), tuple(len(f) for f in flat))

    def _match_all(self, detections: Sequence[Detection], sightings: list[Sighting | None], frame: _Frame) -> None:
        """Match kind by kind (a class with its look-alikes; in name order) the detections with a sighting and the
        stored instances (neither carried nor gone), with the costs of every kind's pairs computed at once. A
        detection may be matched with an instance of a look-alike class, at CLASS_COST, where its centroid lies in
        the instance's box: the class a detector reports is evidence, summed over the frames (`_reclass`)."""
        kind = self._kind
        rows: dict[str, list[int]] = {}
        for k, (d, s) in enumerate(zip(detections, sightings, strict=True)):
            if s is not None:
                rows.setdefault(kind.get(d.class_name, d.class_name), []).append(k)
        for ident in frame.in_view:
            name = self.table[ident].class_name
            rows.setdefault(kind.get(name, name), [])
        stored: dict[str, list[TrackedInstance]] = {}
        for instance in self.table.instances.values():
            key = kind.get(instance.class_name, instance.class_name)
            if key in rows and not instance.carried and not instance.gone:
                stored.setdefault(key, []).append(instance)
        kinds = sorted(rows)
        # rows and columns grouped by kind; the costs of the pairs of each kind (pair_costs), one block per kind
        seen = [sightings[k] for c in kinds for k in rows[c]]
        names = [detections[k].class_name for c in kinds for k in rows[c]]
        columns = [i for c in kinds for i in stored.get(c, [])]
        pair_rows: list[int] = []
        pair_columns: list[int] = []
        r = c = 0
        for key in kinds:
            detected, kept = len(rows[key]), len(stored.get(key, []))
            for a in range(r, r + detected):
                pair_rows += [a] * kept
                pair_columns += range(c, c + kept)
            r, c = r + detected, c + kept
        distance = gap = np.zeros(0)
        if pair_rows:
            held = [_NO_BOX if (box := instance.box) is None else box for instance in columns]
            seen_rows, box_columns = np.array(pair_rows), np.array(pair_columns)
            box_lo, box_hi = np.array([b[0] for b in held])[box_columns], np.array([b[1] for b in held])[box_columns]
            extents = self.settings.largest_extent
            largest = np.array([extents.get(i.class_name, np.inf) for i in columns])[box_columns] if extents else None
            seen_lo, seen_hi = np.array([s.lo for s in seen])[seen_rows], np.array([s.hi for s in seen])[seen_rows]  # type: ignore[union-attr]
            distance, gap = pair_costs(seen_lo, seen_hi, box_lo, box_hi, largest)
            if self.alike:
                other = np.array(names)[seen_rows] != np.array([i.class_name for i in columns])[box_columns]
                if other.any():
                    distance, gap = look_alike_costs(distance, gap, other, seen_lo, seen_hi, box_lo, box_hi)
        at = 0
        for key in kinds:
            mine, theirs = rows[key], stored.get(key, [])
            shape, size = (len(mine), len(theirs)), len(mine) * len(theirs)
            self._match(mine, theirs, detections, sightings, distance[at:at + size].reshape(shape), gap[at:at + size].reshape(shape), frame)
            at += size

    def _reclass(self, seen: set[str], frame: _Frame) -> None:
        """An instance seen in this frame that more frames detected as a look-alike class than as its own is an
        instance of that class (its first sightings were confused): it is registered anew as one, with all it
        was seen as, and the old id goes."""
        for ident in sorted(seen):
            instance = self.table.instances.get(ident)
            if instance is None or not instance.votes:
                continue
            best = max(sorted(instance.votes), key=instance.votes.__getitem__)
            if instance.votes[best] <= instance.votes.get(instance.class_name, 0):
                continue
            renamed = self.table.register(best)
            renamed.absorb(instance)
            renamed.parent, renamed.anchor, renamed.misses = instance.parent, instance.anchor, instance.misses
            renamed.belief = instance.belief
            self._replace(instance, renamed, frame)
            frame.new.append(renamed.id)

    def _replace(self, drop: TrackedInstance, keep: TrackedInstance, frame: _Frame) -> None:
        """`keep` stands for `drop` from now on (in the relations, the agent's placements and this frame's
        assignments); `drop` leaves the table."""
        for held in self.table.instances.values():
            if held.parent == drop.id:
                held.parent = keep.id
        self.placed = {(keep.id if i == drop.id else i): (keep.id if r == drop.id else r) for i, r in self.placed.items()}
        self.table.remove(drop.id)
        frame.removed.append(drop.id)
        frame.assigned = [keep.id if a == drop.id else a for a in frame.assigned]

    def _merge_twins(self, seen: set[str], frame: _Frame) -> None:
        """A fixture (a class that cannot be picked up) seen in this frame whose box mostly overlaps another
        instance's of its class, not seen in this frame, is that instance registered twice (a cabinet whose door
        swung open): one of them stays (the one the agent's actions know, else the one seen in more frames),
        with both boxes. Things that can be picked up lie side by side (slices): matching keeps them apart."""
        if not self._may_have_twins(seen):
            return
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
                self._replace(drop, keep, frame)
                if drop is instance:
                    break

    def _may_have_twins(self, seen: set[str]) -> bool:
        """Whether a fixture seen in this frame may overlap another instance of its class by TWIN_OVERLAP
        (all pairs at once; _merge_twins then tests them one by one)."""
        boxed = [i for i in self.table.instances.values() if i.lo is not None and i.hi is not None and not i.carried and not i.gone]
        fixtures = [i for i in boxed if i.id in seen and not self.ontology.affords(i.class_name, "pickupable")]
        kinds = {i.class_name for i in fixtures}
        others = [i for i in boxed if i.class_name in kinds and i.id not in seen]
        if not others:
            return False
        pairs = np.array([a.class_name for a in fixtures])[:, None] == np.array([b.class_name for b in others])[None]
        return overlaps(np.array([i.lo for i in fixtures]), np.array([i.hi for i in fixtures]),
                        np.array([i.lo for i in others]), np.array([i.hi for i in others]), pairs, TWIN_OVERLAP)

    def _match(self, rows: list[int], stored: list[TrackedInstance], detections: Sequence[Detection],
               sightings: list[Sighting | None], distance: np.ndarray, gap: np.ndarray, frame: _Frame) -> None:
        """Match one kind's detections (`rows`, each with a sighting) with its `stored` instances (neither
        carried nor gone), given their costs (match_costs); a new instance takes its detection's class."""
        in_view = [i.id in frame.in_view for i in stored]
        if not rows and not any(in_view):
            return
        seen = [s for s in (sightings[k] for k in rows) if s is not None]
        if seen:
            result = match_class(distance, gap, in_view, self.settings.gate)
        else:  # nothing of the class detected: the instances in view are gone
            result = ClassMatch((), (), tuple(b for b, shown in enumerate(in_view) if shown))
        for a, b in result.pairs:
            stored[b].merge(seen[a], self.frame, frame.step, detections[rows[a]].class_name)
            frame.assigned[rows[a]] = stored[b].id
        for a in result.new:
            class_name = detections[rows[a]].class_name
            instance = self.table.register(class_name)
            instance.merge(seen[a], self.frame, frame.step, class_name)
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
        candidates, lows, highs = [], [], []
        closed: dict[str | None, bool] = {}  # per parent
        for instance in self.table.instances.values():
            if instance.carried or instance.gone or (box := instance.box) is None:
                continue
            parent = instance.parent
            shut = closed.get(parent)
            if shut is None:
                shut = closed[parent] = self._closed(parent, certain)
            if not shut:
                candidates.append(instance.id)
                lows.append(box[0])
                highs.append(box[1])
        if not candidates:
            return set()
        lo, hi = np.array(lows), np.array(highs)
        camera, depth = cloud.camera, cloud.depth
        height, width = depth.shape
        rows, columns, z = camera.project(lo[:, None, :] + (hi - lo)[:, None, :] * _CORNERS[None])
        cr, cc, cz = camera.project((lo + hi) / 2)
        ok = ((z > NEAR).all(axis=1) & (cr >= 0) & (cr < height) & (cc >= 0) & (cc < width)
              & (cz <= self.settings.max_range))
        # the image's bounds (first row, row past the last, first column, column past the last), in the frame
        bounds = np.stack([np.floor(rows.min(axis=1)), np.ceil(rows.max(axis=1)), np.floor(columns.min(axis=1)),
                           np.ceil(columns.max(axis=1))])
        r0, r1, c0, c1 = np.minimum(np.maximum(bounds, 0.0), np.array([[height], [height], [width], [width]])).astype(int)
        nearest = z.min(axis=1) - OCCLUSION_SLACK
        wanted = self.settings.view_fraction * height * width
        drawn = np.flatnonzero(ok & (r1 > r0) & (c1 > c0) & ((r1 - r0) * (c1 - c0) >= wanted))  # a smaller image cannot show enough
        if not len(drawn):
            return set()
        shown = np.where(depth == 0, np.inf, depth)  # no reading: nothing in front
        result = set()
        images = zip(drawn.tolist(), r0[drawn].tolist(), r1[drawn].tolist(), c0[drawn].tolist(), c1[drawn].tolist(),
                     nearest[drawn], strict=True)
        for k, top, bottom, left, right, near in images:  # `near` stays a float64: a float32 frame is compared in float64
            if np.count_nonzero(shown[top:bottom, left:right] >= near) >= wanted:
                result.add(candidates[k])
        return result

    def _closed(self, receptacle: str | None, certain: Certain) -> bool:
        """Whether a receptacle of the table is closed (as far as the grounding or the agent's actions know): what
        is in it is out of sight."""
        parent = self.table.instances.get(receptacle) if receptacle is not None else None
        return parent is not None and parent.belief.holds("isOpen", certain.get(parent.id)) is False

    def _relate(self, seen: set[str]) -> set[str]:
        """Parents from the boxes (the agent's placements stay) for the instances seen in this frame and
        those whose parent is gone; the ids whose parent changed."""
        live = [(i, box) for i in self.table.instances.values() if not i.carried and not i.gone and (box := i.box) is not None]
        asked = [k for k, (i, _) in enumerate(live) if i.id not in self.placed
                 and (i.id in seen or (i.parent is not None and i.parent not in self.table))]
        found: dict[int, str | None] = {}
        if asked:
            boxes = Boxes([i.id for i, _ in live], [i.class_name for i, _ in live], np.array([b[0] for _, b in live]),
                          np.array([b[1] for _, b in live]), self.ontology, self.holders)
            found = dict(zip(asked, boxes.parents_at(asked), strict=True))
        changed = set()
        for k, (instance, _) in enumerate(live):
            if k in found:
                parent = found[k]
            elif instance.id in self.placed:
                parent = self.placed[instance.id]
            else:
                continue
            if parent != instance.parent:
                instance.parent = parent
                changed.add(instance.id)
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

    def unsettle(self, changeable: Iterable[tuple[str, str]]) -> None:
        """The agent's action may have changed these (instance id, state) pairs (what the domain says it may
        change: the slices in the microwave it switched on, what lies in the sink under the faucet): unsettle
        their evidence, so that the next frame that shows them decides."""
        for ident, state in changeable:
            instance = self.table.instances.get(ident)
            if instance is not None:
                instance.belief.unsettle(state)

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
        centroid, size = (None, None) if box is None else box_geometry(tuple(box[0].tolist()), tuple(box[1].tolist()))
        parents = (tracked.parent,) if tracked.parent and tracked.parent in self.table else ()
        return Instance(ident, tracked.class_name, True, states, parents, centroid, size, confidence)


@lru_cache(maxsize=4096)
def box_geometry(lo: tuple[float, ...], hi: tuple[float, ...]) -> tuple[Vector, Vector]:
    """The centroid and size of a box (its corners as Python floats: the same values as numpy's, without its
    per-call cost), rounded to 0.1 mm; cached, since most of the boxes a frame reports did not grow."""
    centroid = tuple([round((a + b) / 2, 4) for a, b in zip(lo, hi, strict=True)])
    size = tuple([round(b - a, 4) for a, b in zip(lo, hi, strict=True)])
    return centroid, size  # type: ignore[return-value]
