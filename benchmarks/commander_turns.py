"""How often commanders and drivers say what: real TEACh dialogs (hand labels) next to generated interleaved
segments (the kinds the generator records), as shares of each role's turns.

The real side: the turns of `dialog_history_cleaned` in TEACh's train split, labelled by hand (LABELS below:
one entry per instance, one `|`-separated group per turn, kinds separated by spaces). The generated side:
interleaved segments written by `danli edh-segments --interleaved` from --episodes; each segment's dialog is
said again with the same seed (`danli-segments-SEED-FILE`, as learned.segments draws it) and its turns'
recorded kinds are counted (a segment whose text does not match is reported and skipped).
Run: python benchmarks/commander_turns.py --real teach_edh/train [--episodes DIR --segments DIR] [--seed 0] [--json]
"""

from __future__ import annotations

import argparse
import json
import random
from collections import Counter
from collections.abc import Iterable
from pathlib import Path

from danli_plan.domain import load_domain
from danli_plan.episode import load_episode
from danli_plan.sim.commander_talk import Line, TurnKind
from danli_plan.sim.dialog import interleaved_talk
from danli_plan.sim.gold_subgoals import GoldStep
from danli_plan.subgoal import Subgoal
from danli_plan.world_io import world_from_dict

LABELS = {
    "0a57fe74": "ask | task loc",
    "0a733338": "greet ask | task | ack | where | chat | other | chat | where | loc | loc hedge",
    "0b2e762f": "greet ask | greet task | step | report | loc | chat | repair loc | hedge | hedge | repair loc | loc | other | "
                "step loc | repair loc | direction | ack | step | loc | hedge | chat loc | thanks | repair | loc | ack | "
                "direction | chat",
    "0b8ded42": "greet ask | step | where | chat | loc | direction | direction | chat | chat | report | next | step",
    "0bdf5b6f": "greet ask | greet task | ack | where | loc | loc",
    "0e137379": "greet ask | task | loc | thanks",
    "0f15eb3a": "greet ask | greet | step | loc",
    "1a48f0db": "ask | task | where | loc | loc | other",
    "1ad6faa0": "greet | greet | ask | step | where | loc | loc",
    "1c70e34d": "greet ask | task | step",
    "1e31c0c9": "greet ask | greet task | other | step | report | next | step | step",
    "1e647508": "ask | greet | greet | step | loc | where | hedge | loc | loc",
    "1f8c3301": "greet | greet ask | task | other | loc | loc | thanks | where | loc | thanks",
    "2e0921fb": "greet ask | greet task | step | report | chat | step | chat step | report | where | loc | direction | chat | "
                "direction | direction | direction loc | chat",
    "2ede20d0": "ask | task | where | loc | repair loc | where | loc",
    "4de84f3a": "ask | greet | task | step | loc | where | loc | where | loc | report | step | next | step | step | report | "
                "chat | other | step | other | chat | step | loc | report | step | report | next | step | where | loc | "
                "empty | empty | step | report | other | step | step",
    "4e751ee7": "greet ask | chat | chat | task | where | loc",
    "4f9bbffd": "greet ask | greet | step loc | loc | report | next | next",
}
"""Commander: greet, task, step, loc (names where something is), hedge, repair, direction, chat; driver: greet,
ask (for the task), where (asks where something is), other (another question), report, next, ack, thanks,
chat; empty: an empty turn."""
COMMANDER = ("opening", "step", "location", "hedge", "repair", "direction", "chat or answer", "fragment")
DRIVER = ("opening", "question", "report or next", "ack or aside", "fragment")


def real_counts(folder: Path) -> dict[str, Counter[str]]:
    """The hand labels of the real instances under `folder`, in the coarse kinds both sides share."""
    counts: dict[str, Counter[str]] = {"Commander": Counter(), "Driver": Counter()}
    for path in sorted(folder.glob("*.json")):
        turns = json.loads(path.read_text())["dialog_history_cleaned"]
        labels = [set(group.split()) for group in LABELS[path.name[:8]].split("|")]
        if len(labels) != len(turns):
            raise SystemExit(f"{path}: {len(turns)} turns, {len(labels)} label groups in LABELS")
        for (role, text), kinds in zip(turns, labels, strict=True):
            counts[role].update(_real_kinds(role, kinds, text))
    return counts


def _real_kinds(role: str, kinds: set[str], text: str) -> set[str]:
    found = {"fragment"} if 0 < len(text.split()) <= 3 else set()
    if role == "Commander":
        coarse = {"greet": "opening", "task": "opening", "step": "step", "loc": "location", "hedge": "hedge",
                  "repair": "repair", "direction": "direction", "chat": "chat or answer"}
    else:
        coarse = {"greet": "opening", "ask": "opening", "where": "question", "other": "question", "report": "report or next",
                  "next": "report or next", "ack": "ack or aside", "thanks": "ack or aside", "chat": "ack or aside"}
    return found | {coarse[k] for k in kinds if k in coarse} | {"turns"}


def generated_counts(episodes: Path, segments: Path, seed: int) -> tuple[dict[str, Counter[str]], int]:
    """The recorded kinds of the turns of every interleaved segment under `segments`; and how many did not match."""
    domain = load_domain("teach")
    counts: dict[str, Counter[str]] = {"Commander": Counter(), "Driver": Counter()}
    talks: dict[str, tuple[tuple[Line, int], ...]] = {}
    mismatched = 0
    for path in sorted(segments.glob("*.json")):
        segment = json.loads(path.read_text())
        name = segment["danli_segment"]["episode"]
        if name not in talks:
            episode = load_episode(episodes / f"{name}.json")
            oracle = episode.extras.get("oracle_subgoals") or {}
            triples = [*oracle.get("completed", []), *oracle.get("future", [])]
            steps = [GoldStep(s, Subgoal(*t)) for s, t in zip((*episode.completed_subgoals, *episode.future_subgoals), triples, strict=True)]
            initial = episode.extras.get("initial_world")
            world = world_from_dict(initial, domain.ontology, episode.instance_id) if initial else episode.world
            talks[name] = interleaved_talk(episode.task, steps, world, domain, random.Random(f"danli-segments-{seed}-{name}.json"))
        dialog = [tuple(t) for t in segment["dialog_history"]]
        said = [line for line, _ in talks[name][:len(dialog)]]
        if [(line.role, line.text) for line in said] != dialog:
            mismatched += 1
            continue
        for line in said:
            counts[line.role].update(_generated_kinds(line))
    return counts, mismatched


def _generated_kinds(line: Line) -> set[str]:
    found = {"fragment", "turns"} if 0 < len(line.text.split()) <= 3 else {"turns"}
    kind = line.kind
    if line.role == "Commander":
        coarse = {TurnKind.GREETING: "opening", TurnKind.TASK: "opening", TurnKind.STEP: "step", TurnKind.LOCATION: "location",
                  TurnKind.MISTAKE: "location", TurnKind.REPAIR: "repair", TurnKind.HEDGE: "hedge", TurnKind.DIRECTION: "direction",
                  TurnKind.ANSWER: "chat or answer", TurnKind.CHAT: "chat or answer"}
        found |= {coarse[kind]} if kind in coarse else set()
        found |= {"location"} if line.place else set()
        found |= {"hedge"} if line.hedged else set()
    else:
        coarse = {TurnKind.GREETING: "opening", TurnKind.QUESTION: "question", TurnKind.REPORT: "report or next",
                  TurnKind.CHAT: "ack or aside", TurnKind.ASIDE: "ack or aside"}
        found |= {coarse[kind]} if kind in coarse else set()
    return found


def _shares(counts: Counter[str], kinds: Iterable[str]) -> dict[str, float]:
    return {k: round(100 * counts[k] / max(1, counts["turns"]), 1) for k in kinds}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--real", type=Path, required=True, help="TEACh's train split (the instances LABELS labels)")
    parser.add_argument("--episodes", type=Path, help="the generated episodes the segments were cut from")
    parser.add_argument("--segments", type=Path, help="interleaved segments (danli edh-segments --interleaved)")
    parser.add_argument("--seed", type=int, default=0, help="the seed the segments were cut with")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    sides = {"real": real_counts(args.real)}
    report: dict[str, object] = {}
    if args.episodes and args.segments:
        sides["generated"], report["mismatched_segments"] = generated_counts(args.episodes, args.segments, args.seed)
    for side, counts in sides.items():
        report[side] = {role: {"turns": counts[role]["turns"], **_shares(counts[role], kinds)}
                        for role, kinds in (("Commander", COMMANDER), ("Driver", DRIVER))}
    if args.json:
        print(json.dumps(report, indent=1))
        return
    for role, kinds in (("Commander", COMMANDER), ("Driver", DRIVER)):
        print(f"{role} (% of its turns) | " + " | ".join(sides))
        for kind in ("turns", *kinds):
            cells = [str(report[side][role][kind]) for side in sides]  # type: ignore[index]
            print(f"  {kind:<16} | " + " | ".join(cells))
    if "mismatched_segments" in report:
        print(f"segments whose dialog did not match: {report['mismatched_segments']}")


if __name__ == "__main__":
    main()
