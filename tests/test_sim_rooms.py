"""Living rooms, bedrooms and bathrooms (danli_plan.sim.rooms): furnished, compatible, reachable, and split
by floor-plan size."""

from __future__ import annotations

import pytest

from danli_plan.domain import load_domain
from danli_plan.sim import Simulator, generate_scene
from danli_plan.sim.rooms import ROOM_SPECS, sizes_for


@pytest.mark.parametrize("room", ["living_room", "bedroom", "bathroom"])
def test_other_rooms_are_furnished_reachable_and_split(room: str) -> None:
    ontology = load_domain("teach").ontology
    assert not set(sizes_for("seen", ROOM_SPECS[room])) & set(sizes_for("unseen", ROOM_SPECS[room]))
    for split in ("seen", "unseen"):
        scene = generate_scene(1, room=room, split=split)
        assert scene == generate_scene(1, room=room, split=split)
        assert scene.floor_plan.room == room and len(scene.world.instances) >= 15
        by_id = scene.world.by_id
        for instance in scene.world.instances:
            if instance.parents and ontology.affords(instance.class_name, "pickupable"):
                assert by_id[instance.parents[0]].class_name in ontology.classes[instance.class_name].receptacles
        sim = Simulator(scene, frame_size=None)
        assert sim.grid.pose_free(scene.start)
        furniture = [i for i in scene.world.instances if not i.parents and ontology.affords(i.class_name, "receptacle")]
        reached = [i for i in furniture if sim.route_to(i.id) is not None]
        assert len(reached) >= 0.8 * len(furniture)
