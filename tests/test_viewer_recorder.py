"""The viewer's per-step records, collected by the recorder while the agent runs in the tiny kitchen: one per
action, with the subgoal, plan step, frames, map, instance table, changes and recovery decisions of that step."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from danli_plan.agent.actor import Limits
from danli_plan.agent.executor import AgentConfig
from danli_plan.agent.memory import WorldMemory
from danli_plan.agent.perception import OraclePerception
from danli_plan.agent.recovery import CONDITIONS
from danli_plan.environment import Observation
from danli_plan.subgoal import Subgoal
from danli_plan.viewer import MapLayer, Recorder
from danli_plan.viewer.images import downsample
from danli_plan.viewer.recorder import changes_between
from danli_plan.viewer.records import BelievedInstance, ChangeKind, StateBelief, SubgoalStatus
from tests.helpers.viewer_runs import occupied_sink_items, recorded_run

MUG_CLEAN = (Subgoal("Mug", "isClean"),)


@pytest.fixture(scope="module")
def sink(teach):
    """Cleaning the mug when a bowl is in the sink: the sink is cleared (a nested subgoal) first."""
    return recorded_run(teach, MUG_CLEAN, occupied_sink_items())


def _png_size(data: bytes) -> tuple[int, int]:
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    return int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")


def test_one_record_for_the_start_and_each_action(sink) -> None:
    run, _, recorder = sink
    assert [s.index for s in recorder.steps] == list(range(run.steps + 1))
    assert recorder.steps[0].action is None
    sent = [e for e in run.trace.events if e["event"] == "action"]
    assert [(s.action.name, s.action.success) for s in recorder.steps[1:]] == [(e["action"], e["success"]) for e in sent]
    assert recorder.steps[-1].action.name == "Stop"


def test_each_step_knows_its_subgoal_plan_step_and_navigation_target(sink) -> None:
    _, _, recorder = sink
    look_around = recorder.steps[1:4]
    assert all(s.subgoal is None and s.plan == () for s in look_around)
    working = [s for s in recorder.steps if s.subgoal is not None]
    assert working and all(s.plan_step is not None and 0 <= s.plan_step < len(s.plan) for s in working)
    going = [s for s in working if s.plan[s.plan_step].startswith("(Goto")]
    assert going and all(s.nav_target == s.plan[s.plan_step].rstrip(")").split()[-1] and s.nav_point is not None for s in going)
    assert all(s.nav_target is None for s in working if not s.plan[s.plan_step].startswith("(Goto"))


def test_the_recovery_decision_comes_with_its_path_through_the_tree(sink) -> None:
    _, _, recorder = sink
    recoveries = [r for s in recorder.steps for r in s.recoveries]
    assert [(r.error, r.strategy) for r in recoveries] == [("receptacle_occupied", "clear_receptacle")]
    questions = {text for text, _ in CONDITIONS.values()}
    assert recoveries[0].path and all(q in questions for q, _ in recoveries[0].path)
    assert recoveries[0].detail == "`SinkBasin_0` holds Bowl_0" and recoveries[0].target == "SinkBasin_0"


def test_subgoal_statuses_include_the_nested_one(sink) -> None:
    _, _, recorder = sink
    final = {(s.subgoal, s.nested): s.status for s in recorder.steps[-1].subgoals}
    assert final == {("Mug isClean", False): SubgoalStatus.ACHIEVED, ("SinkBasin_0 isClear", True): SubgoalStatus.ACHIEVED}
    during = [s for s in recorder.steps if s.subgoal == "SinkBasin_0 isClear"]
    assert during and all(dict((g.subgoal, g.status) for g in s.subgoals)["SinkBasin_0 isClear"] is SubgoalStatus.ACTIVE for s in during)


def test_the_instance_table_matches_the_memory_and_first_seen_stays(sink) -> None:
    _, sim, recorder = sink
    last = recorder.steps[-1]
    assert {b.id for b in last.believed} <= {i.id for i in sim.world().instances}
    assert {t.id for t in last.truth} == {i.id for i in sim.world().instances}
    first_seen = {}
    for step in recorder.steps:
        for row in step.believed:
            assert first_seen.setdefault(row.id, step.index) == row.first_seen
    mug = next(b for b in last.believed if b.id == "Mug_0")
    assert not dict((s.name, s.value) for s in mug.states)["isDirty"] and mug.parents == ("SinkBasin_0",)


def test_changes_name_what_the_agent_did(sink) -> None:
    _, _, recorder = sink
    details = [(s.action.name, c.id, c.detail) for s in recorder.steps[1:] for c in s.changes if c.kind is ChangeKind.CHANGED]
    assert ("Pickup", "Bowl_0", "in/on SinkBasin_0 -> nothing; picked up") in details
    assert any(name == "ToggleOn" and ident == "Faucet_0" and "isToggled false -> true" in detail for name, ident, detail in details)
    assert all(c.kind is ChangeKind.ADDED for c in recorder.steps[0].changes) and recorder.steps[0].changes


def test_frames_are_shared_pngs_with_the_click_inside(sink) -> None:
    _, _, recorder = sink
    steps = recorder.steps
    assert all(s.frame in recorder.images.images and s.depth in recorder.images.images for s in steps)
    assert all(_png_size(recorder.images.images[s.frame]) == (64, 64) for s in steps)
    assert len(recorder.images.images) < 3 * len(steps), "equal images are stored once"
    clicks = [s.action for s in steps if s.action is not None and s.action.name in ("Pickup", "Place", "ToggleOn")]
    assert clicks and all(a.point is not None and 0 <= a.point[0] <= 1 and 0 <= a.point[1] <= 1 for a in clicks)


def test_the_map_is_the_navigators_occupancy_grid(sink) -> None:
    _, _, recorder = sink
    layers = {layer.name: layer for s in recorder.steps for layer in s.layers}
    assert set(layers) == {"occupancy"} and layers["occupancy"].cell == 0.25 and layers["occupancy"].origin == (0.0, 0.0)
    assert _png_size(recorder.images.images[layers["occupancy"].image]) == (16, 14)
    assert recorder.extent == (0.0, 0.0, 4.0, 3.5)


class MappingPerception(OraclePerception):
    """The oracle with a map of its own (as a voxel map would give): the viewer draws that instead of the grid."""

    def update(self, memory: WorldMemory, observation: Observation, step: int) -> list[str]:
        self.seen = step
        return super().update(memory, observation, step)

    def map_layers(self) -> tuple[MapLayer, ...]:
        image = np.full((7, 8, 3), 40 + self.seen, dtype=np.uint8)
        return (MapLayer("voxels", image, (0.0, 0.0), 0.5),)


def test_a_perception_contributes_its_own_map_layers(teach) -> None:
    run, _, recorder = recorded_run(teach, MUG_CLEAN, perception=MappingPerception())
    assert {layer.name for s in recorder.steps for layer in s.layers} == {"voxels"}
    assert len({s.layers[0].image for s in recorder.steps}) == run.steps, "a new map after each observation (Stop brings none)"


def test_a_limit_that_ends_the_episode_is_kept_with_the_last_step(teach) -> None:
    run, _, recorder = recorded_run(teach, MUG_CLEAN, config=AgentConfig(limits=Limits(episode_steps=8)))
    trace = recorder.trace("tiny", "Clean", "danli")
    assert run.ended_by.startswith("episode limit") and len(trace.steps) == 9
    assert any(n.startswith("episode ended: episode limit reached") for n in trace.steps[-1].notes)
    assert [(s.subgoal, s.status) for s in trace.steps[-1].subgoals] == [("Mug isClean", SubgoalStatus.FAILED)]


def _row(ident: str, parents: tuple[str, ...] = (), **states: bool) -> BelievedInstance:
    return BelievedInstance(ident, ident.split("_")[0], tuple(StateBelief(k, v) for k, v in sorted(states.items())), parents, 0, (1.0, 1.0), None)


def test_changes_between_two_tables() -> None:
    before = (_row("Mug_0", ("CounterTop_0",), isDirty=True), _row("Apple_0"))
    after = (_row("Mug_0", ("SinkBasin_0",), isDirty=False), _row("Egg_0"), replace(_row("Apple_0"), position=(2.0, 1.0), excluded=True))
    found = {(c.id, c.kind): c.detail for c in changes_between(before, after)}
    assert found == {("Apple_0", ChangeKind.CHANGED): "moved; excluded", ("Egg_0", ChangeKind.ADDED): "Egg",
                     ("Mug_0", ChangeKind.CHANGED): "isDirty true -> false; in/on CounterTop_0 -> SinkBasin_0"}
    assert {(c.id, c.kind) for c in changes_between(after, before)} >= {("Egg_0", ChangeKind.REMOVED)}
    assert changes_between(before, before) == ()


def test_downsampling_keeps_the_longer_side_within_the_limit() -> None:
    image = np.arange(300 * 200).reshape(300, 200)
    assert downsample(image, 128).shape == (100, 67) and downsample(image, 300).shape == (300, 200)


def test_recorder_frames_are_downsampled(teach) -> None:
    _, _, recorder = recorded_run(teach, MUG_CLEAN, recorder=Recorder(max_frame_side=32))
    assert {_png_size(recorder.images.images[s.frame]) for s in recorder.steps} == {(32, 32)}
    assert {_png_size(recorder.images.images[s.depth]) for s in recorder.steps} == {(32, 32)}
