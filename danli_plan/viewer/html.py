"""The viewer's page: an EpisodeTrace as one self-contained HTML file (the page's CSS and script inline, images
as data URIs, no network), written atomically. Tables and map layers that repeat from step to step are
stored once, as the images are."""

from __future__ import annotations

import base64
import hashlib
import html
import json
from dataclasses import asdict
from importlib import resources
from pathlib import Path
from typing import Any

from danli_plan.files import atomic_write
from danli_plan.viewer.records import EpisodeTrace

PAGE_FILES = ("page.html", "page.css", "page.js")


def trace_data(trace: EpisodeTrace) -> dict[str, Any]:
    """The JSON the page's script reads: the episode, its steps, images as data URIs by id; a step's instance
    tables are ids in `tables`, each a list of row ids in `rows`, so that a row (or a table) that stays the
    same from step to step is stored once."""
    tables: dict[str, list[str]] = {}
    rows: dict[str, Any] = {}

    def table(values: list[Any]) -> str:
        ids = [_shared(rows, row) for row in values]
        return _shared(tables, ids)

    steps = []
    for step in trace.steps:
        data = asdict(step)
        data["pose"] = {"x": step.pose.x, "z": step.pose.z, "heading": step.pose.heading, "pitch": step.pose.pitch}
        data["believed"], data["truth"] = table(data["believed"]), table(data["truth"])
        steps.append(data)
    goal = asdict(trace.goal) if trace.goal is not None else None
    return {"episode": trace.episode, "task": trace.task, "settings": trace.settings, "dialog": [list(d) for d in trace.dialog],
            "extent": list(trace.extent) if trace.extent else None, "goal": goal, "palette": dict(trace.palette),
            "steps": steps, "tables": tables, "rows": rows,
            "images": {ident: "data:image/png;base64," + base64.b64encode(data).decode() for ident, data in trace.images.items()}}


def _shared(store: dict[str, Any], value: Any) -> str:
    """The id of `value` in `store` (added if new): the digest of its JSON."""
    ident = hashlib.sha1(json.dumps(value, sort_keys=True).encode()).hexdigest()[:10]
    store.setdefault(ident, value)
    return ident


def render_html(trace: EpisodeTrace) -> str:
    """The page as text."""
    page, style, script = (resources.files("danli_plan.viewer").joinpath(name).read_text() for name in PAGE_FILES)
    data = json.dumps(trace_data(trace), separators=(",", ":")).replace("<", "\\u003c")
    title = html.escape(f"{trace.episode} ({trace.task}): danli viewer")
    return page.replace("{{title}}", title).replace("{{style}}", style).replace("{{script}}", script).replace("{{data}}", data)


def write_html(trace: EpisodeTrace, path: Path) -> Path:
    """Write the page to `path` (a temporary file renamed over it); the path."""
    atomic_write(Path(path), render_html(trace))
    return Path(path)
