"""The learned predictor's commands end to end, and the one-line errors for bad model folders and instances."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip("torch")

from cli.main import main
from tests.helpers.edh_toy import write_toy_episodes
from tests.helpers.teach_edh import kitchen

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def model(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    data = write_toy_episodes(tmp_path_factory.mktemp("toy"), 30, seed=2)
    out = tmp_path_factory.mktemp("model") / "m"
    assert main(["train", "subgoals", "--data", str(data), "--out", str(out), "--config", "tiny", "--steps", "30",
                 "--no-progress"]) == 0
    return data, out


def error_line(capsys: pytest.CaptureFixture[str], argv: list[str]) -> str:
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and err.startswith("danli: error: ")
    return err


def test_train_predict_and_eval_as_a_user_would(model: tuple[Path, Path], capsys: pytest.CaptureFixture[str]) -> None:
    data, out = model
    assert {p.name for p in out.iterdir()} == {"config.json", "tokenizer.json", "model.safetensors", "optimizer.safetensors"}
    capsys.readouterr()
    episode = min(data.glob("*.json"))
    assert main(["predict-subgoals", str(episode), "--model", str(out), "--json"]) == 0
    printed = json.loads(capsys.readouterr().out)
    assert set(printed) == {"instance", "completed", "future"}
    assert main(["eval-subgoals", str(data), "--model", str(out), "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["scores"]["instances"] == 30 and 0.0 <= report["scores"]["patient"] <= 1.0
    # One kind of episode (whole-task danli episodes): no horizon words, the text the README's figures read.
    assert report["options"] == {"history": True, "symbolic_actions": False, "future_only": False, "horizon_words": False,
                                 "dialog_first": False}


def test_eval_subgoals_scores_another_source_on_real_shaped_instances(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    real = tmp_path / "real"
    real.mkdir()
    (real / "kitchen.edh0.json").write_text(json.dumps(kitchen()))
    assert main(["eval-subgoals", str(real), "--source", "next-steps", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["source"] == "next-steps" and report["scores"]["positions"] == 6
    assert report["scores"]["patient"] > 0 and report["without_incidental"]["positions"] < 6
    assert main(["eval-subgoals", str(real), "--source", "next-steps"]) == 0
    assert capsys.readouterr().out.splitlines()[1].startswith("without incidental subgoals: patient")
    assert "--source learned needs a trained model folder" in error_line(capsys, ["eval-subgoals", str(real)])


def test_training_into_a_model_folder_needs_resume(model: tuple[Path, Path], capsys: pytest.CaptureFixture[str]) -> None:
    data, out = model
    assert "already holds a model; continue it with --resume" in error_line(
        capsys, ["train", "subgoals", "--data", str(data), "--out", str(out), "--config", "tiny"])


def test_fine_tuning_from_a_model_folder_with_its_own_learning_rate(model: tuple[Path, Path], tmp_path: Path,
                                                                    capsys: pytest.CaptureFixture[str]) -> None:
    data, out = model
    capsys.readouterr()
    assert main(["train", "subgoals", "--data", str(data), "--out", str(tmp_path / "tuned"), "--init-from", str(out),
                 "--steps", "4", "--learning-rate", "1e-4", "--no-progress", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["steps"] == 4
    config = json.loads((tmp_path / "tuned" / "config.json").read_text())
    assert config["model"]["learning_rate"] == 1e-4 and config["training"]["data"][0] == f"init {out}"
    assert "no such model folder" in error_line(capsys, ["train", "subgoals", "--data", str(data), "--out",
                                                         str(tmp_path / "other"), "--init-from", str(tmp_path / "none")])


def test_bad_model_folders_are_one_line_errors(model: tuple[Path, Path], tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    data, out = model
    episode = str(min(data.glob("*.json")))
    assert "no such model folder" in error_line(capsys, ["predict-subgoals", episode, "--model", str(tmp_path / "none")])
    (tmp_path / "empty").mkdir()
    assert "config.json: missing" in error_line(capsys, ["predict-subgoals", episode, "--model", str(tmp_path / "empty")])

    def broken(name: str, change: dict[str, object], drop: str | None = None) -> str:
        folder = tmp_path / name
        folder.mkdir()
        for path in out.iterdir():
            if path.name != drop:
                (folder / path.name).write_bytes(path.read_bytes())
        config = json.loads((out / "config.json").read_text())
        for key, value in change.items():
            section, _, field = key.partition(".")
            if field:
                config[section][field] = value
            else:
                config[section] = value
        (folder / "config.json").write_text(json.dumps(config))
        return str(folder)

    assert "trained on another ontology" in error_line(
        capsys, ["predict-subgoals", episode, "--model", broken("other", {"ontology_fingerprint": "0123"})])
    assert "format: expected `danli-subgoal-model`" in error_line(
        capsys, ["predict-subgoals", episode, "--model", broken("format", {"format": "bart"})])
    assert "model.safetensors: missing" in error_line(
        capsys, ["predict-subgoals", episode, "--model", broken("noweights", {}, drop="model.safetensors")])
    assert "does not fit the model in config.json" in error_line(
        capsys, ["predict-subgoals", episode, "--model", broken("sizes", {"model.d_model": 64})])
    assert "the save was interrupted" in error_line(
        capsys, ["predict-subgoals", episode, "--model", broken("step", {"training.step": 3})])
    truncated = broken("truncated", {})
    weights = Path(truncated) / "model.safetensors"
    weights.write_bytes(weights.read_bytes()[:1000])
    assert "model.safetensors: not a complete safetensors file" in error_line(capsys, ["predict-subgoals", episode, "--model", truncated])
    assert "tokenizer.json: missing" in error_line(
        capsys, ["predict-subgoals", episode, "--model", broken("notokenizer", {}, drop="tokenizer.json")])


def test_an_instance_without_dialog_is_one_line(model: tuple[Path, Path], tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    _, out = model
    silent = tmp_path / "silent.json"
    silent.write_text(json.dumps({"dialog_history": [], "driver_action_history": []}))
    assert "silent.json: dialog_history: expected a non-empty list" in error_line(
        capsys, ["predict-subgoals", str(silent), "--model", str(out)])
    odd = tmp_path / "odd.json"
    odd.write_text(json.dumps({"dialog_history": [["Commander", "hi"], {"speaker": "Driver"}]}))
    assert "odd.json: dialog_history[1]: expected [speaker, utterance]" in error_line(
        capsys, ["predict-subgoals", str(odd), "--model", str(out)])
    unlabelled = tmp_path / "unlabelled" / "a.json"
    unlabelled.parent.mkdir()
    unlabelled.write_text(json.dumps({"dialog_history": [["Commander", "hi"]]}))
    assert "a.json: danli_subgoals: expected" in error_line(capsys, ["eval-subgoals", str(unlabelled.parent), "--model", str(out)])


def test_without_torch_help_works_and_commands_say_how_to_install(tmp_path: Path) -> None:
    block = "import sys; sys.modules['torch'] = None; from cli.main import main; sys.exit(main(sys.argv[1:]))"
    env = {"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin"}
    shown = subprocess.run([sys.executable, "-c", block, "--help"], capture_output=True, text=True, env=env, cwd=ROOT, check=False)
    assert shown.returncode == 0 and "predict-subgoals" in shown.stdout
    failed = subprocess.run([sys.executable, "-c", block, "predict-subgoals", "x.json", "--model", "m"],
                            capture_output=True, text=True, env=env, cwd=ROOT, check=False)
    assert failed.returncode == 2
    assert "torch not installed" in failed.stderr and "pip install torch==2.13.0 && pip install -e '.[learned]'" in failed.stderr


def test_the_core_install_does_not_pull_torch() -> None:
    import tomllib

    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    assert not any(d.startswith(("torch", "transformers")) for d in project["dependencies"])
    extra = {d.split(">=")[0]: d for d in project["optional-dependencies"]["learned"]}
    assert set(extra) == {"torch", "transformers", "tokenizers", "safetensors"} and all(">=" in d for d in extra.values())


def test_the_agent_plans_the_learned_predictor_s_subgoals(model: tuple[Path, Path], tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from danli_plan.sim.episode_generation import generate_episodes

    _, out = model
    generate_episodes(tmp_path / "episodes", 1, seed=3, split="unseen", families=("Coffee",), progress=False)
    results = tmp_path / "learned.jsonl"
    assert main(["eval", str(tmp_path / "episodes"), "--subgoals", "learned", "--model", str(out), "--out", str(results),
                 "--no-progress", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["settings"] == f"danli/oracle/learned/model={out}"
    [record] = [json.loads(line) for line in results.read_text().splitlines()]
    assert "error" not in record and record["subgoals"], record
    assert record["failure"] in (None, "subgoal prediction", "no plan", "object not found", "interaction failure", "grounding", "other")


def test_learned_subgoals_with_two_workers_finish(model: tuple[Path, Path], tmp_path: Path) -> None:
    """The command loads the model before it starts workers; workers forked then would wait forever on torch's
    thread pool (issue 20), so this runs as the user would, under a time-out that only a hang reaches."""
    from danli_plan.sim.episode_generation import generate_episodes

    _, out = model
    generate_episodes(tmp_path / "episodes", 2, seed=3, split="unseen", families=("Coffee",), progress=False)
    results = tmp_path / "learned.jsonl"
    # The model here is too small for loading it to start torch's threads; a larger one does, so start them.
    block = ("import sys, torch; torch.set_num_threads(2); torch.rand(4_000_000).exp().sum(); "
             "from cli.main import main; sys.exit(main(sys.argv[1:]))")
    run = subprocess.run([sys.executable, "-c", block, "eval", str(tmp_path / "episodes"), "--subgoals", "learned",
                          "--model", str(out), "--out", str(results), "--workers", "2", "--no-progress"],
                         capture_output=True, text=True, cwd=ROOT, env={**os.environ, "PYTHONPATH": str(ROOT)},
                         timeout=600, check=False)
    assert run.returncode == 0, run.stderr
    assert len(results.read_text().splitlines()) == 2
