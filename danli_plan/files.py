"""Files in and out: JSON read with one clear error naming the file and line, and output that never leaves a
half-written file (write a temporary file, then rename it)."""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path
from typing import Any

from danli_plan.errors import DanliError


def atomic_write(path: Path, text: str | bytes) -> None:
    """Replace `path` with `text` (or bytes) in one rename, so readers see the old file or the new one."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb" if isinstance(text, bytes) else "w") as handle:
            handle.write(text)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def read_json(path: Path, error: type[DanliError], what: str = "file", hint: str = "check the path") -> Any:
    """The parsed JSON of a file; an unreadable or malformed one is an `error` naming the file (and line)."""
    try:
        text = Path(path).read_text()
    except OSError as problem:
        raise error(f"{path}: cannot read the {what} ({problem.strerror}); {hint}") from None
    try:
        return json.loads(text)
    except json.JSONDecodeError as problem:
        raise error(f"{path}:{problem.lineno}:{problem.colno}: malformed JSON: {problem.msg}") from None
