"""A self-contained HTML viewer of an episode: what the agent saw, believed and decided at each step.

    from danli_plan.agent.evaluation import AgentSettings, evaluate_episode
    from danli_plan.viewer import ViewerOutput
    record = evaluate_episode("episodes/unseen_0003.json", AgentSettings(), viewer=ViewerOutput(Path("trace.html")))

`Recorder` is the executor observer that collects one `StepRecord` per step; `write_html` writes an
`EpisodeTrace` as one HTML file. See docs/viewer.md.
"""

from danli_plan.viewer.episode import ViewerOutput, episode_trace, write_viewer
from danli_plan.viewer.html import render_html, trace_data, write_html
from danli_plan.viewer.layers import MapLayer, MapLayerSource, occupancy_layer
from danli_plan.viewer.recorder import Recorder
from danli_plan.viewer.records import EpisodeTrace, StepRecord

__all__ = ["EpisodeTrace", "MapLayer", "MapLayerSource", "Recorder", "StepRecord", "ViewerOutput", "episode_trace",
           "occupancy_layer", "render_html", "trace_data", "write_html", "write_viewer"]
