"""scripts/build_subgoal_model.py: the chosen subgoal model rebuilt from nothing, stage by stage, resumably."""

from __future__ import annotations

import importlib.util
import json
import sys
from pathlib import Path
from types import ModuleType

import pytest

pytest.importorskip("torch")

from cli.exits import run_reporting
from learned.predictor import load_predictor

ROOT = Path(__file__).resolve().parent.parent


def _script() -> ModuleType:
    spec = importlib.util.spec_from_file_location("build_subgoal_model", ROOT / "scripts" / "build_subgoal_model.py")
    assert spec and spec.loader
    script = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = script  # dataclasses look their module up by name
    spec.loader.exec_module(script)
    return script


@pytest.fixture(scope="module")
def built(tmp_path_factory: pytest.TempPathFactory) -> tuple[ModuleType, Path, list[str]]:
    script, work = _script(), tmp_path_factory.mktemp("build") / "work"
    lines: list[str] = []
    script.build(work, script.recipe(tiny=True), workers=1, say=lines.append)
    return script, work, lines


def test_every_stage_reads_only_what_an_earlier_stage_made() -> None:
    made: set[str] = set()
    for stage in _script().recipe():
        inputs = [getattr(stage, "episodes", None), getattr(stage, "data", None), *getattr(stage, "upsample", ()),
                  getattr(stage, "init_from", None)]
        assert {name for name in inputs if name} <= made, stage
        made.add(stage.name)


def test_the_tiny_chain_builds_the_fine_tuned_model_and_the_judges(built: tuple[ModuleType, Path, list[str]]) -> None:
    _, work, lines = built
    assert len(lines) == 14 and all(line.startswith(f"[{n}/14] ") for n, line in enumerate(lines, 1))
    model = load_predictor(work / "model")
    assert model.loaded.training.data[0] == f"init {work / 'model-scratch'}"
    assert model.loaded.options.horizon_words
    assert not (work / "model.partial").exists()
    for judge in ("seg-judge", "seg-check", "seg-judge-diff", "seg-check-diff"):
        assert list((work / judge).glob("*.json"))


def test_a_second_run_skips_every_stage_and_changes_nothing(built: tuple[ModuleType, Path, list[str]]) -> None:
    script, work, _ = built
    weights = (work / "model" / "model.safetensors").stat().st_mtime_ns
    lines: list[str] = []
    script.build(work, script.recipe(tiny=True), workers=1, say=lines.append)
    assert all(line.endswith(": complete, skipped") for line in lines) and len(lines) == 14
    assert (work / "model" / "model.safetensors").stat().st_mtime_ns == weights


def test_a_work_folder_of_another_recipe_is_one_line_error(built: tuple[ModuleType, Path, list[str]],
                                                           capsys: pytest.CaptureFixture[str]) -> None:
    script, work, _ = built
    record = work / ".done" / "episodes-test.json"
    kept = record.read_text()
    record.write_text(json.dumps({**json.loads(kept), "n": 3}))
    try:
        assert run_reporting(lambda: script.main(["--work", str(work), "--tiny", "--workers", "1"])) == 2
    finally:
        record.write_text(kept)
    error = capsys.readouterr().err
    assert error.count("\n") == 1 and "episodes-test was built with" in error and "choose another --work" in error


def test_bad_arguments_are_one_line_errors(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    script = _script()
    (tmp_path / "file").write_text("")
    assert run_reporting(lambda: script.main(["--work", str(tmp_path / "file")])) == 2
    assert run_reporting(lambda: script.main(["--work", str(tmp_path / "w"), "--workers", "0"])) == 2
    errors = capsys.readouterr().err.splitlines()
    assert len(errors) == 2 and "must be a folder" in errors[0] and "--workers 0" in errors[1]
    assert not (tmp_path / "w").exists()
