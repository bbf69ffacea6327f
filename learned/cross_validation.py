"""K-fold cross-validation over a few real instances: which files each fold trains on and which it scores.

With 18 real training instances, a choice judged on their own scores is judged on what it was fitted to; the
folds let a model train on the other folds (with generated data) and be scored on instances it never saw,
and pooling the held-out predictions of every fold gives one figure over all of them.
"""

from __future__ import annotations

import shutil
import zlib
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from danli_plan.errors import InstanceTextError


@dataclass(frozen=True)
class Fold:
    index: int
    train: tuple[Path, ...]
    held: tuple[Path, ...]


def folds(files: Sequence[Path], k: int, seed: int = 0) -> list[Fold]:
    """`k` folds of `files`: ordered by a hash of (seed, file name) and dealt in turn, so every file is held
    out exactly once, fold sizes differ by at most one, and the split depends on the names, not their order."""
    if k < 2 or k > len(files):
        raise InstanceTextError(f"cross-validation: expected 2 to {len(files)} folds for {len(files)} instances, found {k}")
    order = sorted(files, key=lambda f: (zlib.crc32(f"{seed}:{f.name}".encode()), f.name))
    held = [tuple(order[n::k]) for n in range(k)]
    return [Fold(n, tuple(f for f in sorted(files) if f not in held[n]), tuple(sorted(held[n]))) for n in range(k)]


def copy_files(files: Sequence[Path], folder: Path) -> Path:
    """A folder holding exactly `files` (copies, replacing what it held), to train on as one data folder."""
    if folder.exists():
        shutil.rmtree(folder)
    folder.mkdir(parents=True)
    for path in files:
        shutil.copyfile(path, folder / path.name)
    return folder
