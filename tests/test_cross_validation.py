"""Cross-validation folds over a few real instances: every file held out once, sizes within one, the split
fixed by the names, bad fold counts refused, fold folders holding exactly their files."""

from __future__ import annotations

from pathlib import Path

import pytest

from danli_plan.errors import InstanceTextError
from learned.cross_validation import copy_files, folds


def _files(n: int) -> list[Path]:
    return [Path(f"real/{k:02d}_{k * 7 % 13}.edh{k}.json") for k in range(n)]


def test_every_file_is_held_out_exactly_once_and_trained_on_elsewhere() -> None:
    files = _files(18)
    split = folds(files, 3)
    assert [f.index for f in split] == [0, 1, 2]
    held = [p for f in split for p in f.held]
    assert sorted(held) == sorted(files)
    assert {len(f.held) for f in split} == {6}
    for fold in split:
        assert set(fold.train) | set(fold.held) == set(files) and not set(fold.train) & set(fold.held)


def test_fold_sizes_differ_by_at_most_one_and_the_split_depends_on_the_names_only() -> None:
    files = _files(17)
    split = folds(files, 4)
    assert sorted(len(f.held) for f in split) == [4, 4, 4, 5]
    assert folds(list(reversed(files)), 4) == split
    assert folds(files, 4, seed=1) != split


def test_a_fold_count_that_cannot_split_the_files_is_refused() -> None:
    with pytest.raises(InstanceTextError, match="expected 2 to 3 folds for 3 instances, found 4"):
        folds(_files(3), 4)
    with pytest.raises(InstanceTextError, match="found 1"):
        folds(_files(3), 1)


def test_a_fold_folder_holds_exactly_its_files(tmp_path: Path) -> None:
    source = tmp_path / "real"
    source.mkdir()
    files = []
    for k in range(4):
        path = source / f"i{k}.json"
        path.write_text(f'{{"k": {k}}}')
        files.append(path)
    folder = copy_files(files[:3], tmp_path / "fold")
    (folder / "stale.json").write_text("{}")
    folder = copy_files(files[1:3], tmp_path / "fold")
    assert sorted(p.name for p in folder.iterdir()) == ["i1.json", "i2.json"]
    assert (folder / "i2.json").read_text() == '{"k": 2}'
