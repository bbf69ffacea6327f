"""The agent run in the simulator's tiny kitchen with the viewer's recorder watching, for the viewer's tests."""

from __future__ import annotations

import json
from typing import Any

from danli_plan.agent.environments import FRAME_SIZE
from danli_plan.agent.executor import AgentConfig, EpisodeRun, Executor
from danli_plan.agent.navigator import Navigator
from danli_plan.agent.pap import ProcedurePlanner
from danli_plan.agent.perception import OraclePerception
from danli_plan.domain import DomainSpec
from danli_plan.sim.simulator import Simulator
from danli_plan.subgoal import Subgoal
from danli_plan.viewer import Recorder
from tests.helpers.sim_worlds import item, kitchen_items, kitchen_scene


def occupied_sink_items() -> list[dict[str, Any]]:
    """The tiny kitchen with a bowl in the sink: cleaning the mug needs the sink cleared first (a recovery)."""
    bowl = item("Bowl_0", (2.0, 0.95, 0.3), (0.2, 0.08, 0.2), "SinkBasin_0", isDirty=False)
    return [e for e in kitchen_items() if e["id"] != "Bowl_0"] + [bowl]


def recorded_run(teach: DomainSpec, subgoals: tuple[Subgoal, ...], items: list[dict[str, Any]] | None = None, perception: Any = None,
                 config: AgentConfig = AgentConfig(), recorder: Recorder | None = None) -> tuple[EpisodeRun, Simulator, Recorder]:
    """The procedures agent (fast, no planner process) on the subgoals, watched by a Recorder (a new one by default)."""
    sim = Simulator(kitchen_scene(items), frame_size=FRAME_SIZE)
    recorder = recorder or Recorder()
    executor = Executor(sim, teach, ProcedurePlanner(teach), perception or OraclePerception(), Navigator(teach.ontology), config,
                        observer=recorder)
    return executor.run(subgoals), sim, recorder


def embedded_data(page: str) -> dict[str, Any]:
    """The trace data a viewer page carries (the JSON in its `trace-data` script element)."""
    start = page.index('<script type="application/json" id="trace-data">') + len('<script type="application/json" id="trace-data">')
    return json.loads(page[start:page.index("</script>", start)])
