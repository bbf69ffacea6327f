"""Output files are replaced in one rename, with the permissions a plain `open` gives, and nothing is left
behind when writing fails."""

from __future__ import annotations

import os
import stat
from pathlib import Path

import pytest

from danli_plan.files import atomic_replace, atomic_write


def test_atomic_write_replaces_the_file_with_the_umask_permissions(tmp_path: Path) -> None:
    target = tmp_path / "out" / "world.json"
    previous = os.umask(0o022)
    try:
        atomic_write(target, "first")
        atomic_write(target, b"second")
    finally:
        os.umask(previous)
    assert target.read_text() == "second"
    assert stat.S_IMODE(target.stat().st_mode) == 0o644
    assert [p.name for p in target.parent.iterdir()] == ["world.json"]


def test_a_failed_write_leaves_the_old_file_and_no_temporary(tmp_path: Path) -> None:
    target = tmp_path / "plan.txt"
    target.write_text("old")

    def fail(tmp: Path) -> None:
        tmp.write_text("half")
        raise RuntimeError("disk full")

    with pytest.raises(RuntimeError):
        atomic_replace(target, fail)
    assert target.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["plan.txt"]
