"""The viewer's page as a file: self-contained (no network), its data what the recorder collected with repeated
tables and images stored once, small enough for long episodes, written atomically."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from danli_plan.agent.actor import Limits
from danli_plan.agent.executor import AgentConfig
from danli_plan.subgoal import Subgoal
from danli_plan.viewer import render_html, trace_data, write_html
from danli_plan.viewer.records import GoalReport
from tests.helpers.viewer_runs import embedded_data, occupied_sink_items, recorded_run

CHORES = (("Mug", "isClean"), ("Bread", "isSliced"), ("Potato", "isCooked"), ("Mug", "simbotIsFilledWithCoffee"),
          ("HousePlant", "isFilledWithLiquid"), ("Apple", "isSliced"), ("Egg", "isCooked"), ("Cup", "isClean"))


@pytest.fixture(scope="module")
def sink_trace(teach):
    _, _, recorder = recorded_run(teach, (Subgoal("Mug", "isClean"),), occupied_sink_items())
    dialog = (("Commander", "rinse the mug </script><b>now</b>"), ("Driver", "ok"))
    return recorder.trace("tiny_0001", "Clean All X", "pap/oracle/oracle", dialog, GoalReport(2, 1, ("Cup_0 isClean",), False))


def test_the_page_carries_the_trace_and_nothing_from_the_network(sink_trace) -> None:
    page = render_html(sink_trace)
    assert "http://" not in page and "https://" not in page and "<link rel=\"stylesheet\"" not in page
    assert page.count("<script") == 2 and "<style>" in page
    data = embedded_data(page)
    assert data == json.loads(json.dumps(trace_data(sink_trace)))
    assert data["dialog"][0] == ["Commander", "rinse the mug </script><b>now</b>"], "the dialog stays text"
    assert data["goal"] == {"total": 2, "satisfied": 1, "unmet": ["Cup_0 isClean"], "success": False}
    assert len(data["steps"]) == len(sink_trace.steps)


def test_steps_refer_to_shared_tables_and_images(sink_trace) -> None:
    data = trace_data(sink_trace)
    steps = data["steps"]
    referenced = {s["believed"] for s in steps} | {s["truth"] for s in steps}
    assert referenced == set(data["tables"]) and len(data["tables"]) < 2 * len(steps), "equal tables are stored once"
    assert {row for rows in data["tables"].values() for row in rows} == set(data["rows"]), "and equal rows too"
    last = [data["rows"][row] for row in data["tables"][steps[-1]["believed"]]]
    assert [r["id"] for r in last] == [b.id for b in sink_trace.steps[-1].believed]
    images = {s["frame"] for s in steps} | {s["depth"] for s in steps} | {layer["image"] for s in steps for layer in s["layers"]}
    assert images == set(data["images"]) and all(uri.startswith("data:image/png;base64,") for uri in data["images"].values())
    recovery = next(r for s in steps for r in s["recoveries"])
    assert recovery["strategy"] == "clear_receptacle" and recovery["path"][0][1] in (True, False)
    assert data["palette"]["Mug"].startswith("#") and len(data["palette"]["Mug"]) == 7


def test_three_hundred_steps_stay_under_ten_megabytes(teach, tmp_path: Path) -> None:
    subgoals = tuple(Subgoal(*chore) for chore in CHORES * 3)
    run, _, recorder = recorded_run(teach, subgoals, config=AgentConfig(limits=Limits(episode_steps=300)))
    path = write_html(recorder.trace("tiny", "chores", "pap/oracle/oracle"), tmp_path / "long.html")
    assert run.steps == 300 and len(embedded_data(path.read_text())["steps"]) == 301
    assert path.stat().st_size < 10 * 2 ** 20


def test_the_page_is_written_atomically_over_an_old_one(sink_trace, tmp_path: Path) -> None:
    path = tmp_path / "pages" / "trace.html"
    path.parent.mkdir()
    path.write_text("old")
    assert write_html(sink_trace, path) == path
    assert embedded_data(path.read_text())["episode"] == "tiny_0001"
    assert [p.name for p in path.parent.iterdir()] == ["trace.html"], "no temporary file left behind"
