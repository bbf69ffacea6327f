"""EDH segments cut from generated episodes: whether a segment's future replays from the world at its cut."""

from __future__ import annotations

from typing import Any

from danli_plan.episode import ActionRecord, Episode
from danli_plan.sim.replay import to_action
from danli_plan.sim.scene import Scene
from danli_plan.sim.simulator import Simulator


def future_replays(episode: Episode, segment: dict[str, Any]) -> bool:
    """Replay the episode's reference actions up to the segment's cut, then every action of the segment's
    future (its TEACh object ids mapped back to the episode's instances) from the world reached there."""
    sim = Simulator(Scene(episode.floor_plan, episode.world, "s", "seen", 0), None)
    for record in episode.driver_actions_future[:segment["danli_segment"]["cut"]]:
        sim.step(to_action(record))
    start = Simulator(Scene(episode.floor_plan, sim.world(), "s", "seen", 0), None)
    ids = segment["danli_instance_ids"]
    rest = [ActionRecord(a["action_name"], ids.get(a["oid"]) if a["oid"] else None, a["x"], a["y"])
            for a in segment["driver_actions_future"]]
    return all(start.step(to_action(r)).success for r in rest)
