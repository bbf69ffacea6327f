"""The `danli` command run as a user runs it: a real process in the repository, this tree first on the path."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def danli(*args: str, cwd: Path = ROOT, env: dict[str, str] | None = None) -> subprocess.CompletedProcess[str]:
    """The command run as a user runs it; `env` adds variables to the environment."""
    command = [shutil.which("danli") or "", *args] if shutil.which("danli") else [sys.executable, "-m", "cli.main", *args]
    return subprocess.run(command, capture_output=True, text=True, cwd=cwd,
                          env={**os.environ, "PYTHONPATH": str(ROOT), **(env or {})}, timeout=120)
