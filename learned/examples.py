"""Training and evaluation examples from episodes in the EDH layout: the text and the gold subgoals.

An episode file holds `dialog_history`, `driver_action_history` and `danli_subgoals` {completed, future} as
[patient, predicate, destination | null] triples (docs/subgoal-predictor.md). The text is made by
`danli_plan.verbalise.instance_text` with the model's options (with or without the history, actions in words or
as symbols).
"""

from __future__ import annotations

import zlib
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from danli_plan.domain import DomainSpec
from danli_plan.errors import DanliError, InstanceTextError
from danli_plan.files import json_files, read_json
from danli_plan.subgoal import Subgoal, check_subgoal
from danli_plan.subgoal_source import Horizon, horizon_of
from danli_plan.verbalise import instance_text
from learned.vocabulary import SubgoalVocabulary

HORIZON_WORDS = {Horizon.TASK: "Goal: the whole task.", Horizon.SEGMENT: "Goal: the next steps."}


@dataclass(frozen=True)
class TextOptions:
    """How an instance becomes text, fixed when a model is trained (the paper's ablations and ours)."""

    history: bool = True
    symbolic_actions: bool = False
    horizon_words: bool = False
    dialog_first: bool = False


@dataclass(frozen=True)
class Example:
    source: str
    text: str
    completed: tuple[Subgoal, ...]
    future: tuple[Subgoal, ...]


def example_text(instance: Mapping[str, Any], domain: DomainSpec, options: TextOptions, horizon: Horizon | None = None,
                 where: str = "instance") -> str:
    """The encoder's input for an instance: the horizon's words (when the model reads them), then the dialog
    and the history as `danli_plan.verbalise.instance_text` writes them."""
    if options.dialog_first and options.history:
        actions = instance.get("driver_action_history") or []
        if isinstance(actions, list):
            instance = {**instance, "driver_action_history": [a for a in actions if not (isinstance(a, Mapping) and a.get("action_name") == "Text")]}
    text = instance_text(instance, domain, options.history, options.symbolic_actions, where=where)
    if not options.horizon_words:
        return text
    return f"{HORIZON_WORDS[horizon or horizon_of(instance, where)]} {text}"


def episode_files(paths: Iterable[Path]) -> list[Path]:
    """Every `*.json` file named or under a named folder, sorted, so the order is the same everywhere."""
    return json_files(paths, InstanceTextError, "episodes in the EDH layout (*.json)", recursive=True)


def mixed_horizons(paths: Iterable[Path]) -> bool:
    """Whether the episodes under `paths` reach more than one horizon (whole-task danli episodes and next-step
    instances together), the case where the text must say which one it asks for."""
    return len({horizon_of(read_instance(f), str(f)) for f in episode_files(paths)}) > 1


def read_instance(path: Path) -> dict[str, Any]:
    """The JSON object of one episode file; an InstanceTextError naming the file otherwise."""
    data = read_json(path, InstanceTextError, "episode file")
    if not isinstance(data, dict):
        raise InstanceTextError(f"{path}: expected an EDH-layout instance (a JSON object), found {type(data).__name__}")
    return data


def gold_subgoals(instance: Mapping[str, Any], domain: DomainSpec, vocabulary: SubgoalVocabulary,
                  where: str) -> tuple[tuple[Subgoal, ...], tuple[Subgoal, ...]]:
    """The instance's `danli_subgoals` (completed, future), checked against the domain and the vocabulary; a
    TEACh EDH instance without them is annotated from its `state_changes` (danli_plan.teach.annotate)."""
    block = instance.get("danli_subgoals")
    if block is None and "state_changes" in instance:
        block = _annotate(instance, domain, where)
    if not isinstance(block, dict):
        raise InstanceTextError(f"{where}: danli_subgoals: expected {{\"completed\": [...], \"future\": [...]}} "
                                f"with [patient, predicate, destination] triples, found {'no key' if block is None else type(block).__name__}")
    lists = []
    for key in ("completed", "future"):
        triples = block.get(key, [])
        if not isinstance(triples, list):
            raise InstanceTextError(f"{where}: danli_subgoals.{key}: expected a list of triples, found {type(triples).__name__}")
        lists.append(tuple(_subgoal(t, domain, vocabulary, f"{where}: danli_subgoals.{key}[{n}]") for n, t in enumerate(triples)))
    return lists[0], lists[1]


def _annotate(instance: Mapping[str, Any], domain: DomainSpec, where: str) -> dict[str, Any]:
    from danli_plan.teach.annotate import annotate_edh
    from danli_plan.teach.edh import edh_from_dict

    try:
        return annotate_edh(edh_from_dict(dict(instance), domain.ontology, where, skip_unknown=True), domain).to_dict()
    except DanliError as error:
        raise InstanceTextError(f"{error} (while annotating the subgoals of a TEACh instance)") from None


def _subgoal(triple: Any, domain: DomainSpec, vocabulary: SubgoalVocabulary, where: str) -> Subgoal:
    if not (isinstance(triple, list) and len(triple) in (2, 3) and all(isinstance(x, str) or x is None for x in triple)):
        raise InstanceTextError(f"{where}: expected [patient, predicate, destination | null], found {triple!r}"[:200])
    patient, predicate, destination = [*triple, None][:3]
    try:
        subgoal = check_subgoal(Subgoal(str(patient), str(predicate), destination), domain)
    except DanliError as error:
        raise InstanceTextError(f"{where}: {error}") from None
    if not vocabulary.knows(subgoal):
        raise InstanceTextError(f"{where}: `{subgoal}` is not a subgoal the predictor can name (instance ids and "
                                f"recovery-only predicates are not predicted)")
    return subgoal


def read_examples(paths: Iterable[Path], domain: DomainSpec, vocabulary: SubgoalVocabulary,
                  options: TextOptions) -> list[Example]:
    """One example per episode file; a bad file is an InstanceTextError naming the file and the field."""
    examples = []
    for path in episode_files(paths):
        instance = read_instance(path)
        completed, future = gold_subgoals(instance, domain, vocabulary, str(path))
        text = example_text(instance, domain, options, where=str(path))
        examples.append(Example(str(path), text, completed, future))
    return examples


def split_held_out(examples: list[Example], percent: int) -> tuple[list[Example], list[Example]]:
    """(training, held-out): an example is held out by a hash of its file name, so adding episodes does not
    move the others; at least one example stays on each side when there are two or more."""
    flags = [zlib.crc32(Path(e.source).name.encode()) % 100 < percent for e in examples]
    held = [e for e, out in zip(examples, flags, strict=False) if out]
    train = [e for e, out in zip(examples, flags, strict=False) if not out]
    if not train and held:
        train, held = held[1:], held[:1]
    if not held and len(train) > 1 and percent > 0:
        train, held = train[1:], train[:1]
    return train, held
