"""A temporary folder owned by a process that may kill the processes it hands it to: they make their temporary
files in it, and the owner removes it whatever ended them, so a killed planner's work files are not left behind."""

from __future__ import annotations

import contextlib
import os
import shutil
import tempfile
from collections.abc import Iterator


@contextlib.contextmanager
def owned_scratch(prefix: str) -> Iterator[str]:
    """A new temporary folder, removed with everything in it when the block ends (an exception included)."""
    path = tempfile.mkdtemp(prefix=prefix)
    try:
        yield path
    finally:
        shutil.rmtree(path, ignore_errors=True)


def use_scratch(path: str) -> None:
    """Make `path` this process's temporary folder, and its children's (`tempfile` and `TMPDIR`)."""
    tempfile.tempdir = path
    os.environ["TMPDIR"] = path
