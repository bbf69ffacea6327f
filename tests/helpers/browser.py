"""Headless Chromium driven by selenium (Debian's `chromium` and `chromium-driver`), for tests of the viewer's
page; `browser_or_reason` says why there is none where it cannot start."""

from __future__ import annotations

import shutil
from pathlib import Path
from typing import Any

CHROMIUM_FLAGS = ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
                  "--disable-component-update", "--disable-sync", "--window-size=1600,1100")
CHROMIUM_BINARIES = ("chromium", "chromium-browser")


def browser_or_reason(profile: Path) -> tuple[Any, str]:
    """A selenium Chrome driver on a fresh profile in the folder `profile` and '', or None and why no browser can
    run here."""
    try:
        from selenium import webdriver
        from selenium.webdriver.chrome.service import Service
    except ImportError:
        return None, "selenium is not installed (pip install -e '.[test]')"
    binary = next((found for name in CHROMIUM_BINARIES if (found := shutil.which(name))), None)
    driver_path = shutil.which("chromedriver")
    if binary is None or driver_path is None:
        return None, "no chromium or chromedriver on PATH (apt-get install chromium chromium-driver)"
    options = webdriver.ChromeOptions()
    options.binary_location = binary
    for flag in (*CHROMIUM_FLAGS, f"--user-data-dir={profile}"):
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    try:
        return webdriver.Chrome(options=options, service=Service(driver_path)), ""
    except Exception as error:  # noqa: BLE001 - any failure to start is a reason to skip, said in the skip message
        return None, f"chromium did not start: {type(error).__name__}: {str(error).splitlines()[0] if str(error) else ''}"
