"""The viewer's page in a real browser (headless Chromium): it opens from disk, the timeline moves with keys
and the slider, the map, instance table and frame follow it, the true instances toggle, the console stays
free of errors, and a screenshot shows a page, not a blank."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from danli_plan.subgoal import Subgoal
from danli_plan.viewer import write_html
from danli_plan.viewer.records import GoalReport
from tests.helpers.viewer_runs import occupied_sink_items, recorded_run

LOADED = "return Object.values(images).every((i) => i.complete && i.naturalWidth > 0);"
VIEW = """return {label: document.getElementById("step-label").textContent, map: document.getElementById("map").toDataURL(),
               frame: document.getElementById("frame").toDataURL(), depth: document.getElementById("depth").src,
               table: document.querySelector("#instances tbody").innerHTML, plan: document.getElementById("plan").innerHTML};"""


@pytest.fixture()
def page(teach, tmp_path: Path) -> Path:
    _, _, recorder = recorded_run(teach, (Subgoal("Mug", "isClean"),), occupied_sink_items())
    trace = recorder.trace("tiny_0001", "Clean All X", "pap/oracle/oracle", (("Commander", "rinse the mug"),), GoalReport(1, 1, (), True))
    return write_html(trace, tmp_path / "trace.html")


def _view(browser: Any) -> dict[str, str]:
    return browser.execute_script(VIEW)


def _press(browser: Any, key: str, times: int = 1) -> None:
    from selenium.webdriver.common.by import By

    body = browser.find_element(By.TAG_NAME, "body")
    for _ in range(times):
        body.send_keys(key)


def test_the_timeline_moves_map_table_and_frame(browser: Any, page: Path, tmp_path: Path) -> None:
    from matplotlib.image import imread
    from selenium.webdriver.common.by import By
    from selenium.webdriver.common.keys import Keys
    from selenium.webdriver.support.ui import WebDriverWait

    browser.get(page.as_uri())
    WebDriverWait(browser, 10).until(lambda b: b.execute_script(LOADED))
    start = _view(browser)
    assert start["label"].startswith("step 0 of 19")
    _press(browser, Keys.ARROW_RIGHT, 6)
    moved = _view(browser)
    assert moved["label"].startswith("step 6 of 19")
    assert moved["map"] != start["map"] and moved["frame"] != start["frame"] and moved["depth"] != start["depth"]
    assert moved["table"] != start["table"] and "picked up" in moved["table"]
    slider = browser.find_element(By.ID, "slider")
    slider.send_keys(Keys.END)
    last = _view(browser)
    assert last["label"].startswith("step 19 of 19") and last["table"] != moved["table"] and last["map"] != moved["map"]
    browser.find_element(By.ID, "show-truth").click()
    assert _view(browser)["map"] != last["map"]
    _press(browser, Keys.HOME)
    assert _view(browser)["map"] != start["map"], "the true instances are drawn too"
    errors = [entry for entry in browser.get_log("browser") if entry["level"] in ("SEVERE", "ERROR")]
    assert errors == []
    shot = tmp_path / "viewer.png"
    assert browser.save_screenshot(str(shot))
    pixels = imread(shot)[..., :3].reshape(-1, 3)
    assert pixels.std() > 0.05 and len({tuple(p) for p in pixels[::97]}) > 50, "the screenshot is not blank"
