"""`danli sim scene|step|play` run as a user would."""

from __future__ import annotations

import io
import json
from pathlib import Path

import pytest

from cli.main import main
from cli.sim_cmd import play
from danli_plan.sim import Simulator, generate_scene


def test_scene_writes_json_and_map(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out, png = tmp_path / "scene.json", tmp_path / "map.png"
    assert main(["sim", "scene", "4", "--split", "unseen", "--out", str(out), "--map", str(png), "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["split"] == "unseen" and 60 <= summary["instances"] <= 130
    assert json.loads(out.read_text())["floor_plan"]["name"] == summary["floor_plan"]
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_step_runs_actions_and_reports_failures(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    frame = tmp_path / "frame.png"
    status = main(["sim", "step", "0", "Turn Left", "Look Up", "Look Up", "Pickup Nothing_0", "--json",
                   "--frames", "30x40", "--frame-png", str(frame)])
    report = json.loads(capsys.readouterr().out)
    assert status == 1 and report["failed_actions"] == 2
    assert [s["reason"] for s in report["steps"]] == [None, None, "pitch limit", "no such instance"]
    assert frame.read_bytes()[:4] == b"\x89PNG"


def test_step_rejects_bad_input_in_one_line(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["sim", "step", "0", "Jump"]) == 2
    assert "not a TEACh action" in capsys.readouterr().err
    assert main(["sim", "step", "0", "--frames", "150"]) == 2
    assert "HEIGHTxWIDTH" in capsys.readouterr().err


def test_play_reads_commands_until_quit(tmp_path: Path) -> None:
    sim = Simulator(generate_scene(1), frame_size=None)
    out = io.StringIO()
    png = tmp_path / "map.png"
    play(sim, io.StringIO(f"look\nTurn Right\nfly\nstate Fridge_0\nmap {png}\nquit\nForward\n"), out)
    text = out.getvalue()
    assert "ok" in text and "not a TEACh action" in text and "Fridge_0 (Fridge)" in text
    assert sim.steps == 1 and png.exists()
