"""Subgoal sources by name: `oracle` (the episode's gold DANLI subgoals), `rules` (a rule-based reader of
the dialog), `learned` (the neural predictor of `learned/`, imported only when asked for) and `next-steps`
and `next-steps-learned` (the run up to the driver's next turn of an instance that stops mid-task, from the
rules' or the learned model's plan and the history).

Each builds a `SubgoalPredictor` (danli_plan.subgoal_source) from the `--model` folder (or None); a user's
own is named as `package.module:Class` (called as `Class(model)`) or registered under `danli.subgoal_sources`.
"""

from __future__ import annotations

import importlib
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from danli_plan.errors import DanliError
from danli_plan.registry import Entry, Registry
from danli_plan.subgoal import Subgoal
from danli_plan.subgoal_source import SubgoalPrediction, SubgoalPredictor


class SubgoalSourceError(DanliError):
    """An unknown subgoal source, or one that cannot be built (no model, package missing)."""


def subgoals_from_triples(triples: Any, where: str) -> tuple[Subgoal, ...]:
    """`[[patient, predicate, destination | null], ...]` as subgoals; a SubgoalSourceError names the entry."""
    if not isinstance(triples, list):
        raise SubgoalSourceError(f"{where}: expected a list of [patient, predicate, destination] triples, found {type(triples).__name__}")
    result = []
    for n, triple in enumerate(triples):
        if not (isinstance(triple, list) and len(triple) in (2, 3) and all(isinstance(t, str) or t is None for t in triple)
                and isinstance(triple[0], str) and isinstance(triple[1], str)):
            raise SubgoalSourceError(f"{where}[{n}]: expected [patient, predicate, destination | null], found {triple!r}")
        result.append(Subgoal(triple[0], triple[1], triple[2] if len(triple) == 3 else None))
    return tuple(result)


class OracleSubgoals:
    """The gold subgoals an episode carries (`danli_subgoals.completed` and `.future`)."""

    def predict(self, instance: Mapping[str, Any]) -> SubgoalPrediction:
        gold = instance.get("danli_subgoals")
        name = instance.get("instance_id", "<episode>")
        if not isinstance(gold, Mapping):
            raise SubgoalSourceError(f"{name}: danli_subgoals: missing; the oracle subgoal source needs the episode's gold subgoals")
        return SubgoalPrediction(subgoals_from_triples(gold.get("completed", []), f"{name}: danli_subgoals.completed"),
                                 subgoals_from_triples(gold.get("future", []), f"{name}: danli_subgoals.future"))


def _rules(model: Path | None) -> SubgoalPredictor:
    from danli_plan.agent.dialog_rules import DialogRules

    return DialogRules()


def _learned(model: Path | None, source: str = "learned") -> SubgoalPredictor:
    """The learned predictor of `model`; `source` is the subgoal source the user asked for (named in errors)."""
    if model is None:
        raise SubgoalSourceError(f"subgoal source `{source}` needs a trained model: add --model DIR")
    try:
        module = importlib.import_module("learned.predictor")
    except ImportError as error:
        raise SubgoalSourceError(f"subgoal source `{source}` needs the learned predictor (learned/predictor.py with torch): {error}") from None
    predictor: SubgoalPredictor = module.load_predictor(model)
    return predictor


def _next_steps(model: Path | None) -> SubgoalPredictor:
    from danli_plan.agent.next_steps import NextStepReader

    return NextStepReader(whole_task=_learned(model) if model is not None else None)


def _next_steps_combined(model: Path | None) -> SubgoalPredictor:
    from danli_plan.agent.next_steps import NextStepReader

    learned = _learned(model, "next-steps-combined")
    return NextStepReader(whole_task=learned, second_plan=learned)


def _next_steps_learned(model: Path | None) -> SubgoalPredictor:
    from danli_plan.agent.next_steps import NextStepReader

    learned = _learned(model, "next-steps-learned")
    return NextStepReader(plan_source=learned, whole_task=learned)


SOURCES: Registry[SubgoalPredictor] = Registry(
    "subgoal source", "danli.subgoal_sources", SubgoalPredictor, "`predict(instance)` (the danli SubgoalPredictor protocol)", [
        Entry("oracle", "the episode's gold subgoals", lambda model: OracleSubgoals()),
        Entry("rules", "read from the dialog by rules", _rules),
        Entry("learned", "the trained predictor; needs --model", _learned),
        Entry("next-steps", "the steps up to the driver's next turn of an instance that stops mid-task (TEACh EDH): "
              "the plan of `rules` less what the history did; whole-task episodes from `learned` with --model", _next_steps),
        Entry("next-steps-learned", "next-steps with the plan of `learned` (its whole-task prediction); needs --model",
              _next_steps_learned),
        Entry("next-steps-combined", "next-steps with the plan of `rules` followed by `learned`'s next steps and "
              "whole-task steps that it lacks; needs --model", _next_steps_combined),
    ], SubgoalSourceError)
"""Subgoal sources by name; each factory takes the model folder (None when none is given)."""


def make_subgoal_source(name: str, model: Path | None = None) -> SubgoalPredictor:
    """A subgoal predictor by name or `package.module:Class`; `model` is the folder a learned predictor loads."""
    return SOURCES.create(name, model)
