"""The corpus of bad files (tests/fixtures/bad_files/manifest.json) through the command: every file the toolkit
reads, broken every way, is one line naming the file and what was expected, exit status 2, never a traceback."""

from __future__ import annotations

import json
import os
import shutil
from pathlib import Path
from typing import Any

import pytest

from cli.main import main
from tests.helpers.command import danli

ROOT = Path(__file__).resolve().parents[1]
CORPUS = ROOT / "tests" / "fixtures" / "bad_files"
MANIFEST = json.loads((CORPUS / "manifest.json").read_text())


def _argv(case: dict[str, Any], tmp_path: Path) -> tuple[list[str], str]:
    """The command line of a case, and the name of the file its message must name."""
    command = MANIFEST["commands"][case["command"]]
    named = case["file"]
    domain = tmp_path / "domain"
    if "{domain}" in command:
        replaced = case["command"].split()[-1]  # "plan --domain-dir ontology.json": the file replaced
        shutil.copytree(ROOT / "domains" / "teach", domain)
        (domain / replaced).unlink()
        if (CORPUS / named).is_dir():
            (domain / replaced).mkdir()
        else:
            shutil.copy(CORPUS / named, domain / replaced)
        named = replaced
    values = {"{file}": str(CORPUS / case["file"]), "{out}": str(tmp_path / "out"), "{domain}": str(domain)}
    argv = []
    for word in command:
        for key, value in values.items():
            word = word.replace(key, value)
        argv.append(word)
    return argv, named


@pytest.mark.parametrize("case", MANIFEST["cases"], ids=lambda c: f"{c['file']}-{c['command']}")
def test_a_bad_file_is_one_line_and_status_2(case: dict[str, Any], tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                             capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.chdir(ROOT)
    argv, named = _argv(case, tmp_path)
    assert main(argv) == 2
    [line] = capsys.readouterr().err.strip().splitlines()
    assert line.startswith("danli: error: ") and named in line and case["expect"] in line


@pytest.mark.parametrize(("name", "command"), [("binary.json", "plan"), ("deep.json", "teach import"),
                                               ("utf16.json", "eval"), ("domain.pddl", "plan --problem")])
def test_the_real_command_prints_no_traceback(name: str, command: str, tmp_path: Path) -> None:
    [case] = [c for c in MANIFEST["cases"] if c["file"] == name and c["command"] == command]
    argv, _ = _argv(case, tmp_path)
    result = danli(*argv)
    assert result.returncode == 2
    [line] = result.stderr.strip().splitlines()
    assert case["expect"] in line


@pytest.mark.skipif(os.geteuid() == 0, reason="root reads a file whatever its mode, so chmod 000 cannot make one unreadable")
@pytest.mark.parametrize(("command", "what"), [(["plan", "{file}", "--goal", "Mug isClean"], "world-state file"),
                                               (["run", "{file}"], "episode file"),
                                               (["teach", "import", "{file}", "--out", "{out}"], "EDH instance")])
def test_an_unreadable_file_is_one_line(command: list[str], what: str, tmp_path: Path,
                                        capsys: pytest.CaptureFixture[str]) -> None:
    locked = tmp_path / "locked.json"
    shutil.copy(CORPUS / "world.json", locked)
    locked.chmod(0)
    argv = [w.replace("{file}", str(locked)).replace("{out}", str(tmp_path / "out")) for w in command]
    assert main(argv) == 2
    [line] = capsys.readouterr().err.strip().splitlines()
    assert f"{locked}: cannot read the {what} (Permission denied)" in line
