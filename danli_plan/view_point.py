"""Clicking on an instance: the view point (y, x) in [0, 1] that TEACh's interaction actions take, from an
observation's segmentation or, without frames, through its camera."""

from __future__ import annotations

import numpy as np

from danli_plan.environment import Observation


def point_on(observation: Observation, instance_id: str) -> tuple[float, float] | None:
    """A point inside the instance's mask (the mask pixel nearest the mask's centre of mass); without frames,
    the projection of its box's centre if that lies in view. None when it is not to be seen."""
    if observation.segmentation is not None:
        if instance_id not in observation.segment_ids:
            return None
        rows, columns = np.nonzero(observation.segmentation == observation.segment_ids.index(instance_id))
        if not len(rows):
            return None
        height, width = observation.segmentation.shape
        k = int(np.argmin((rows - rows.mean()) ** 2 + (columns - columns.mean()) ** 2))
        return (float((rows[k] + 0.5) / height), float((columns[k] + 0.5) / width))
    instance = next((i for i in observation.visible if i.id == instance_id), None)
    if instance is None or instance.centroid is None:
        return None
    (y, x), depth = observation.camera.project(observation.pose, np.array(instance.centroid))
    if depth <= 0 or not (0.0 <= y <= 1.0 and 0.0 <= x <= 1.0):
        return None
    return (float(y), float(x))
