"""`danli_plan.files.json_files`: the one listing of episode folders every command uses."""

from __future__ import annotations

from pathlib import Path

import pytest

from danli_plan.errors import DanliError
from danli_plan.files import json_files


class _ListingError(DanliError):
    pass


def test_folders_give_their_json_files_sorted_without_hidden_or_summary_files(tmp_path: Path) -> None:
    for name in ("b.json", "a.json", ".a.json.tmp.json", "run.summary.json", "notes.txt"):
        (tmp_path / name).write_text("{}")
    (tmp_path / "deeper").mkdir()
    (tmp_path / "deeper" / "c.json").write_text("{}")
    single = tmp_path / "deeper" / "c.json"
    assert json_files([tmp_path], _ListingError, "episodes") == [tmp_path / "a.json", tmp_path / "b.json"]
    assert json_files([tmp_path], _ListingError, "episodes", recursive=True) == [
        tmp_path / "a.json", tmp_path / "b.json", single]
    assert json_files([single, tmp_path / "deeper"], _ListingError, "episodes") == [single, single]


def test_a_missing_path_is_an_error_saying_what_was_expected(tmp_path: Path) -> None:
    with pytest.raises(_ListingError, match=r"missing: no such file or folder; expected generated episodes$"):
        json_files([tmp_path / "missing"], _ListingError, "generated episodes")
