"""The viewer for an evaluated episode: where its page goes (every episode, or failed ones only), and the
EpisodeTrace assembled from the recorder, the episode (its dialog) and the evaluation's record (its scores)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from danli_plan.jobs import Record
from danli_plan.viewer.html import write_html
from danli_plan.viewer.recorder import Recorder
from danli_plan.viewer.records import EpisodeTrace, GoalReport


@dataclass(frozen=True)
class ViewerOutput:
    """Write the episode's viewer page to `path`; with `failed_only`, only when the task failed."""

    path: Path
    failed_only: bool = False

    def wanted(self, record: Record) -> bool:
        return not (self.failed_only and record.get("success"))


def goal_report(record: Record) -> GoalReport | None:
    """The goal conditions at the end as the evaluation's record counts them (None when it has no scores)."""
    if "success" not in record:
        return None
    return GoalReport(int(record["final_total"]), int(record["final_satisfied"]), tuple(record.get("unsatisfied", ())), bool(record["success"]))


def episode_trace(recorder: Recorder, episode: Any, record: Record) -> EpisodeTrace:
    """What the recorder saw, with the episode's dialog and the record's settings and goal conditions
    (`episode`: a danli_plan.agent.runnable.Runnable)."""
    return recorder.trace(episode.instance_id, episode.task, str(record.get("settings", "")), tuple(episode.dialog),
                          goal_report(record))


def write_viewer(output: ViewerOutput, recorder: Recorder, episode: Any, record: Record) -> Path | None:
    """Write the page where `output` says, when it wants this episode; the path written, or None."""
    if not output.wanted(record):
        return None
    return write_html(episode_trace(recorder, episode, record), output.path)


def html_name(episode_file: Path) -> str:
    """The page's file name for an episode file in a folder of pages (`unseen_0003.json` -> `unseen_0003.html`)."""
    return Path(episode_file).with_suffix(".html").name
