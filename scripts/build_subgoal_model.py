"""Build the chosen subgoal model (docs/subgoal-predictor.md, Round 9) and its generated judges from nothing.

Stages, each skipped when its output is complete (a record under WORK/.done names the stage's parameters, so a
WORK built with other ones is refused) and written atomically (episodes and segments file by file, models into
NAME.partial, renamed when trained; an interrupted run resumes where it stopped):

1. episodes-train (1,400 of seed 0, seen) and episodes-test (150 of seed 1, unseen): the default model's data;
2. model-scratch: the default (small) model trained from scratch on episodes-train, as
   benchmarks/subgoal_predictor.py trains its `scratch` variant;
3. episodes-seed7 (seed 7, seen, incidental 0.5) and episodes-seed11 (250 of seed 11), cut into seg-train7 and
   seg-train11 (`danli edh-segments --per-episode 2 --interleaved`);
4. model: model-scratch fine-tuned on episodes-train plus both segment sets (600 steps, learning rate 5e-4,
   seed 0, nothing held out), the model Round 9 chose;
5. the judges: seg-judge (150 unseen episodes of seed 53, incidental 0.5) and seg-check (seed 29, 0.3), and the
   same cuts with their scenes recorded as TEACh's diff (`--teach-diff`): seg-judge-diff and seg-check-diff.

Seed 7 gives 265 episodes: Round 9's run of `--n 500` stopped there on a generator error mended since, so its
model saw the 352 segments of episodes 0 to 264 (each episode depends on its index alone).

Run: python scripts/build_subgoal_model.py --work DIR [--workers 2] [--threads 1] [--no-judges] [--tiny]
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Any

from cli.exits import run_reporting
from danli_plan.errors import DanliError
from danli_plan.files import atomic_write


@dataclass(frozen=True)
class Generate:
    """`danli sim generate --n N --seed SEED --split SPLIT --incidental P` into WORK/NAME."""

    name: str
    n: int
    seed: int
    split: str
    incidental: float = 0.0


@dataclass(frozen=True)
class Cut:
    """`danli edh-segments WORK/EPISODES --per-episode 2 --interleaved [--teach-diff]` into WORK/NAME."""

    name: str
    episodes: str
    diff: bool = False


@dataclass(frozen=True)
class Train:
    """`danli train subgoals` into WORK/NAME: on WORK/DATA plus the UPSAMPLE folders once each, from WORK/INIT
    when given (fine-tuning), else from scratch with the config."""

    name: str
    data: str
    config: str
    steps: int | None
    upsample: tuple[str, ...] = ()
    init_from: str | None = None
    learning_rate: float | None = None
    held_out: int = 10


Stage = Generate | Cut | Train


def recipe(tiny: bool = False) -> list[Stage]:
    """The stages of the chosen model and its judges in the order they run; `tiny`: a few episodes and steps of
    the tiny config, for a test of the whole chain."""
    scratch = Train("model-scratch", "episodes-train", "small", None)
    tune = Train("model", "episodes-train", "small", 600, ("seg-train7", "seg-train11"), "model-scratch", 5e-4, 0)
    stages: list[Stage] = [
        Generate("episodes-train", 1400, 0, "seen"), Generate("episodes-test", 150, 1, "unseen"), scratch,
        Generate("episodes-seed7", 265, 7, "seen", 0.5), Cut("seg-train7", "episodes-seed7"),
        Generate("episodes-seed11", 250, 11, "seen", 0.5), Cut("seg-train11", "episodes-seed11"), tune,
        Generate("episodes-judge", 150, 53, "unseen", 0.5), Cut("seg-judge", "episodes-judge"),
        Generate("episodes-check", 150, 29, "unseen", 0.3), Cut("seg-check", "episodes-check"),
        Cut("seg-judge-diff", "episodes-judge", diff=True), Cut("seg-check-diff", "episodes-check", diff=True)]
    if not tiny:
        return stages
    return [replace(s, n=2) if isinstance(s, Generate) else replace(s, config="tiny", steps=4) if isinstance(s, Train)
            else s for s in stages]


JUDGES = ("episodes-judge", "seg-judge", "episodes-check", "seg-check", "seg-judge-diff", "seg-check-diff")


def build(work: Path, stages: Sequence[Stage], workers: int = 2, threads: int = 1,
          say: Callable[[str], None] = print) -> None:
    """Run every stage whose output in `work` is not complete yet, with a line per stage."""
    if work.exists() and not work.is_dir():
        raise DanliError(f"{work}: --work must be a folder (it is a file)")
    if workers < 1 or threads < 1:
        raise DanliError(f"--workers {workers} --threads {threads}: expected whole numbers of at least 1")
    for number, stage in enumerate(stages, 1):
        head = f"[{number}/{len(stages)}] {stage.name}"
        record = work / ".done" / f"{stage.name}.json"
        wanted = json.loads(json.dumps({"stage": type(stage).__name__, **asdict(stage)}))
        if record.is_file():
            _check_record(record, wanted)
            say(f"{head}: complete, skipped")
            continue
        start = time.perf_counter()
        detail = _run(stage, work, workers, threads)
        atomic_write(record, json.dumps(wanted) + "\n")
        say(f"{head}: {detail} in {time.perf_counter() - start:.0f} s")


def _check_record(record: Path, wanted: dict[str, Any]) -> None:
    """Refuse a stage whose output was built with other parameters (a WORK of another recipe)."""
    found = json.loads(record.read_text())
    if found != wanted:
        raise DanliError(f"{record}: {wanted['name']} was built with {found}, not {wanted}; choose another --work")


def _run(stage: Stage, work: Path, workers: int, threads: int) -> str:
    """Do one stage; what it made, in words."""
    if isinstance(stage, Generate):
        return _generate(stage, work, workers)
    if isinstance(stage, Cut):
        return _cut(stage, work)
    return _train(stage, work, threads)


def _generate(stage: Generate, work: Path, workers: int) -> str:
    """Write the episodes (the generator keeps those already written)."""
    from danli_plan.sim.episode_generation import generate_episodes

    made = generate_episodes(work / stage.name, stage.n, seed=stage.seed, split=stage.split, progress=False,
                             workers=workers, incidental=stage.incidental)
    return f"{stage.n} episodes ({made.written} written, {made.resumed} kept)"


def _cut(stage: Cut, work: Path) -> str:
    """Cut interleaved segments, two an episode, their scenes as TEACh's diff with `diff` (the cutter keeps the
    episodes already cut)."""
    from danli_plan.domain import load_domain
    from learned.segments import write_segments

    written = write_segments([work / stage.episodes], work / stage.name, load_domain("teach"), 2, progress=False,
                             interleaved=True, diff=stage.diff)
    return f"{len(list((work / stage.name).glob('*.json')))} segments ({written} written)"


def _train(stage: Train, work: Path, threads: int) -> str:
    """Train into NAME.partial (resuming its last checkpoint) and rename it to NAME when done."""
    from learned.config import PRESETS
    from learned.examples import mixed_horizons
    from learned.model_folder import CONFIG, ModelOptions
    from learned.training import TrainRequest, train_subgoal_model

    out, partial = work / stage.name, work / f"{stage.name}.partial"
    if (out / CONFIG).is_file():
        return "trained before"
    data = (work / stage.data,)
    upsample = tuple((work / name, 1) for name in stage.upsample)
    options = ModelOptions(horizon_words=mixed_horizons([*data, *(path for path, _ in upsample)]))
    request = TrainRequest(data, partial, PRESETS[stage.config], stage.steps, options, held_out_percent=stage.held_out,
                           resume=(partial / CONFIG).is_file(), progress=False, threads=threads, upsample=upsample,
                           init_from=work / stage.init_from if stage.init_from else None,
                           learning_rate=stage.learning_rate)
    report = train_subgoal_model(request)
    if out.exists():
        shutil.rmtree(out)
    os.replace(partial, out)
    held_out = f", held out {report.scores.line()}" if report.scores else ""
    return f"{report.steps} steps on {report.examples} examples{held_out}"


def main(argv: Sequence[str] | None = None) -> int:
    """Parse the arguments and build."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--work", type=Path, required=True, help="the folder every stage writes into")
    parser.add_argument("--workers", type=int, default=2, help="episode-generation processes (default 2)")
    parser.add_argument("--threads", type=int, default=1, help="torch CPU threads for training (default 1)")
    parser.add_argument("--no-judges", action="store_true", help="build the model only, not seg-judge and seg-check")
    parser.add_argument("--tiny", action="store_true", help="two episodes a set and four steps of the tiny config (tests)")
    args = parser.parse_args(argv)
    stages = [s for s in recipe(args.tiny) if not (args.no_judges and s.name in JUDGES)]
    build(args.work, stages, args.workers, args.threads, lambda line: print(line, flush=True))
    return 0


if __name__ == "__main__":
    sys.exit(run_reporting(main, prog="build_subgoal_model"))
