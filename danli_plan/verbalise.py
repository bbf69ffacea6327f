"""Symbols to words and back, the way DANLI wrote its subgoal predictor's text.

Class names become the ontology's words (`CoffeeMachine` <-> `coffee machine`), the driver's manipulation
actions become a clause per action with per-class instance numbers in order of first mention (`pick up mug 0,
place mug 0 to sink 0`, preceded by `go for mug 0` when the driver navigated first), subgoals become short target
texts (`get cup`, `rinse mug`, `place toast to plate`), and `instance_text` joins the dialog (speaker prefixes)
and the action history by time, as DANLI's `process_edh_for_subgoal_prediction` did.
"""

from __future__ import annotations

import re
from collections.abc import Collection, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from danli_plan.domain import DomainSpec, load_domain
from danli_plan.environment import INTERACTION_ACTIONS
from danli_plan.errors import InstanceTextError, SubgoalError, did_you_mean
from danli_plan.subgoal import Subgoal, check_subgoal, instance_class


def plural(word: str) -> str:
    """The plural of an object's words as the commander writes it (`knife` -> `knives` is not made: `knifes`)."""
    if word.endswith(("sh", "ch", "o")) and not word.endswith("oo"):
        return word + "es"
    return word[:-1] + "ies" if word.endswith("y") and len(word) > 1 and word[-2] not in "aeiou" else word + "s"


PREDICATE_WORDS = {
    "isPickedUp": "get",
    "isClean": "rinse",
    "isCooked": "cook",
    "isSliced": "slice",
    "isFilledWithLiquid": "fill",
    "isEmptied": "empty",
    "simbotIsBoiled": "boil",
    "simbotIsFilledWithCoffee": "make coffee in",
    "parentReceptacles": "place",
    "isClear": "clear",
}
"""The verb phrase of each subgoal predicate; `parentReceptacles` adds `to <destination>`."""

ACTION_WORDS = {
    "Pickup": "pick up", "Place": "place", "Open": "open", "Close": "close", "ToggleOn": "toggle on",
    "ToggleOff": "toggle off", "Slice": "slice", "Pour": "pour",
}
"""TEACh's manipulation actions in words (after DANLI's `symbol_to_language` table)."""

GO_FOR = "go for"
SPEAKERS = {"Commander": "Commander", "Driver": "Follower", "Follower": "Follower"}
_QUESTION_WORDS = {"what", "where", "which", "who", "whom", "whose", "when", "why", "how", "is", "are", "do",
                   "does", "did", "can", "could", "should", "would", "will", "shall", "may", "am", "have", "has"}
_LEXICONS: dict[Path, Lexicon] = {}
_CAMEL = re.compile(r"(?<=[a-z0-9])(?=[A-Z])|(?<=[A-Z])(?=[A-Z][a-z])")


@dataclass(frozen=True)
class Lexicon:
    """The words of every name a subgoal or an action may mention in one domain, in both directions."""

    words_of: Mapping[str, str]
    symbol_of: Mapping[str, str]
    classes: frozenset[str]

    def words(self, symbol: str) -> str:
        """`CoffeeMachine` -> `coffee machine`; an instance id `SinkBasin_0` -> `sink basin 0`."""
        if symbol in self.words_of:
            return self.words_of[symbol]
        owner = instance_class(symbol)
        if owner in self.classes:
            return f"{self.words_of[owner]} {symbol[len(owner) + 1:]}"
        raise SubgoalError(f"name `{symbol}`: expected a class, semantic class or special patient of the domain"
                           f"{did_you_mean(symbol, self.words_of)}")

    def symbol(self, words: str) -> str:
        """`coffee machine` -> `CoffeeMachine`; `sink basin 0` -> `SinkBasin_0`."""
        text = " ".join(words.lower().split())
        if text in self.symbol_of:
            return self.symbol_of[text]
        head, _, suffix = text.rpartition(" ")
        if head in self.symbol_of and self.symbol_of[head] in self.classes and suffix.isalnum():
            return f"{self.symbol_of[head]}_{suffix}"
        raise SubgoalError(f"words `{words}`: expected the words of a class such as `coffee machine`"
                           f"{did_you_mean(text, self.symbol_of)}")


def camel_words(name: str) -> str:
    """`SmallHandheldObjects` -> `small handheld objects`, for names the ontology gives no words for."""
    return " ".join(_CAMEL.split(name)).lower()


def lexicon(domain: DomainSpec | None = None) -> Lexicon:
    """The lexicon of a domain (the built-in `teach` domain by default), made once per domain folder."""
    domain = domain or load_domain("teach")
    if domain.folder not in _LEXICONS:
        _LEXICONS[domain.folder] = _build_lexicon(domain)
    return _LEXICONS[domain.folder]


def _build_lexicon(domain: DomainSpec) -> Lexicon:
    """The ontology's class words, and the camel-case split of semantic classes and special patients
    (`PlateOfToast` -> `plate of toast`); two names with the same words are an error of the domain."""
    ontology = domain.ontology
    words = {name: cls.words for name, cls in ontology.classes.items()}
    for name in [*ontology.semantic_classes, *domain.special_patients]:
        words.setdefault(name, camel_words(name))
    symbols: dict[str, str] = {}
    for name, text in words.items():
        if text in symbols:
            raise SubgoalError(f"domain {domain.name}: `{name}` and `{symbols[text]}` are both written `{text}`; "
                               f"give one of them other words in ontology.json")
        symbols[text] = name
    return Lexicon(words, symbols, frozenset(ontology.classes))


def subgoal_text(subgoal: Subgoal, domain: DomainSpec | None = None) -> str:
    """`Mug isClean` -> `rinse mug`; `Toast parentReceptacles Plate` -> `place toast to plate`."""
    lex = lexicon(domain)
    verb = PREDICATE_WORDS.get(subgoal.predicate)
    if verb is None:
        raise SubgoalError(f"subgoal `{subgoal}`: no words for predicate `{subgoal.predicate}`; expected one of "
                           f"{', '.join(PREDICATE_WORDS)}{did_you_mean(subgoal.predicate, PREDICATE_WORDS)}")
    text = f"{verb} {lex.words(subgoal.patient)}"
    return f"{text} to {lex.words(subgoal.destination)}" if subgoal.destination else text


def parse_subgoal_text(text: str, domain: DomainSpec | None = None) -> Subgoal:
    """The subgoal that `subgoal_text` wrote as `text`, checked against the domain; a SubgoalError naming the
    words it could not read otherwise."""
    domain = domain or load_domain("teach")
    lex = lexicon(domain)
    words = " ".join(text.lower().split())
    verbs = sorted(PREDICATE_WORDS.items(), key=lambda item: -len(item[1]))
    predicate, verb = next(((p, v) for p, v in verbs if words == v or words.startswith(v + " ")), (None, ""))
    if predicate is None:
        raise SubgoalError(f"subgoal text `{text}`: expected a verb such as {', '.join(repr(v) for v in PREDICATE_WORDS.values())} first")
    rest = words[len(verb):].strip()
    if not rest:
        raise SubgoalError(f"subgoal text `{text}`: expected a patient after `{verb}`")
    if domain.predicates.get(predicate) is not None and domain.predicates[predicate].destination:
        patient, destination = _split_destination(rest, lex, text)
        return check_subgoal(Subgoal(patient, predicate, destination), domain)
    return check_subgoal(Subgoal(lex.symbol(rest), predicate), domain)


def _split_destination(rest: str, lex: Lexicon, text: str) -> tuple[str, str]:
    parts = rest.split(" ")
    for cut in range(1, len(parts) - 1):
        if parts[cut] == "to":
            head, tail = " ".join(parts[:cut]), " ".join(parts[cut + 1:])
            if head in lex.symbol_of and tail in lex.symbol_of:
                return lex.symbol_of[head], lex.symbol_of[tail]
    if "to" not in parts[1:-1]:
        raise SubgoalError(f"subgoal text `{text}`: expected `place <patient> to <destination>`, such as `place toast to plate`")
    cut = parts.index("to", 1)
    return lex.symbol(" ".join(parts[:cut])), lex.symbol(" ".join(parts[cut + 1:]))


def object_class(oid: str, classes: Collection[str]) -> str:
    """The class of an instance id: ours (`Mug_0`) or AI2-THOR's (`Mug|+01.2|...`, a slice
    `Bread|...|BreadSliced_6`, a basin `Sink|...|SinkBasin`)."""
    if "|" in oid:
        parts = oid.split("|")
        last = parts[-1].split("_")[0]
        return last if last in classes else parts[0]
    return instance_class(oid) or oid


@dataclass(frozen=True)
class ActionClause:
    """One manipulation action as the text mentions it: `place mug 0 to sink 0` is
    ActionClause("Place", "Mug_0", "Sink_0"); `go for mug 0` is ActionClause("Goto", "Mug_0")."""

    action: str
    instance: str
    target: str | None = None


def action_clauses(actions: Sequence[Mapping[str, Any]], domain: DomainSpec | None = None) -> list[ActionClause]:
    """The driver's manipulation actions (and a `Goto` where it navigated before one), with per-class instance
    numbers in order of first mention; navigation and dialog actions are not clauses of their own."""
    lex = lexicon(domain)
    numbers: dict[str, str] = {}
    counts: dict[str, int] = {}
    held: str | None = None
    navigated = False
    clauses: list[ActionClause] = []

    def name(oid: str) -> str:
        if oid not in numbers:
            cls = object_class(oid, lex.classes)
            numbers[oid] = f"{cls}_{counts.get(cls, 0)}"
            counts[cls] = counts.get(cls, 0) + 1
        return numbers[oid]

    for action in actions:
        kind, oid = action.get("action_name"), action.get("oid")
        if kind not in INTERACTION_ACTIONS or not oid:
            navigated = navigated or kind not in ("Text", None)
            continue
        instance = name(str(oid))
        if navigated:
            clauses.append(ActionClause("Goto", instance))
            navigated = False
        if kind in ("Place", "Pour") and held is not None:
            clauses.append(ActionClause(kind, held, instance))
            held = None if kind == "Place" else held
        else:
            clauses.append(ActionClause(kind, instance))
            held = instance if kind == "Pickup" else held
    return clauses


def clause_text(clause: ActionClause, domain: DomainSpec | None = None, symbolic: bool = False) -> str:
    """`pick up mug 0`, `place mug 0 to sink 0`, `go for mug 0`; with `symbolic`, `Pickup Mug_0`,
    `Place Mug_0 Sink_0` (the ablation with actions as symbols)."""
    if symbolic:
        return " ".join(p for p in (clause.action, clause.instance, clause.target) if p)
    lex = lexicon(domain)
    verb = GO_FOR if clause.action == "Goto" else ACTION_WORDS[clause.action]
    text = f"{verb} {lex.words(clause.instance)}"
    return f"{text} to {lex.words(clause.target)}" if clause.target else text


def parse_clause_text(text: str, domain: DomainSpec | None = None) -> ActionClause:
    """The action clause `clause_text` wrote as `text` (words, not symbols)."""
    lex = lexicon(domain)
    words = " ".join(text.lower().split())
    verbs = sorted([("Goto", GO_FOR), *ACTION_WORDS.items()], key=lambda item: -len(item[1]))
    action, verb = next(((a, v) for a, v in verbs if words.startswith(v + " ")), (None, ""))
    if action is None:
        raise SubgoalError(f"action text `{text}`: expected an action such as `pick up mug 0` or `place mug 0 to sink 0`")
    rest = words[len(verb):].strip()
    if " to " in rest and action in ("Place", "Pour"):
        instance, target = rest.split(" to ", 1)
        return ActionClause(action, lex.symbol(instance), lex.symbol(target))
    return ActionClause(action, lex.symbol(rest))


def utterance_text(utterance: str) -> str:
    """An utterance as DANLI wrote it: capitalised, ending in punctuation (`?` after a question word)."""
    text = " ".join(utterance.split())
    if not text:
        return ""
    text = text[0].upper() + text[1:]
    if text[-1] not in ".?!":
        text += "?" if text.split()[0].lower() in _QUESTION_WORDS else "."
    return text


def dialog_of(instance: Mapping[str, Any], where: str = "instance") -> list[tuple[str, str]]:
    """The instance's (speaker, utterance) turns, cleaned ones where TEACh has them; an InstanceTextError when
    there is no dialog, since no subgoal can be read from nothing."""
    turns = instance.get("dialog_history_cleaned") or instance.get("dialog_history")
    if not isinstance(turns, list) or not turns:
        found = "no key" if "dialog_history" not in instance else f"{turns!r}"[:40]
        raise InstanceTextError(f"{where}: dialog_history: expected a non-empty list of [speaker, utterance] "
                                f"pairs, found {found}; the subgoal predictor reads the dialog")
    pairs = []
    for n, turn in enumerate(turns):
        if not (isinstance(turn, (list, tuple)) and len(turn) >= 2 and all(isinstance(t, str) for t in turn[:2])):
            raise InstanceTextError(f"{where}: dialog_history[{n}]: expected [speaker, utterance], found {turn!r}"[:200])
        pairs.append((turn[0], turn[1]))
    return pairs


def instance_text(instance: Mapping[str, Any], domain: DomainSpec | None = None, history: bool = True,
                  symbolic_actions: bool = False, where: str = "instance") -> str:
    """The dialog (`Commander: ...`, `Follower: ...`) and the driver's manipulation actions (`Follower pick up
    mug 0, ...`) as one text in the order they happened: the k-th driver utterance is the driver's k-th `Text`
    action, and a commander turn follows the driver turn before it. Without `history`, the dialog alone."""
    turns = dialog_of(instance, where)
    actions = list(instance.get("driver_action_history") or []) if history else []
    segments = _interleave(turns, actions, domain)
    parts: list[str] = []
    last_speaker = None
    for segment in segments:
        if isinstance(segment, tuple):
            speaker, utterance = SPEAKERS.get(segment[0], segment[0]), utterance_text(segment[1])
            if not utterance:
                continue
            parts.append(utterance if speaker == last_speaker else f"{speaker}: {utterance}")
            last_speaker = speaker
        else:
            clauses = [clause_text(c, domain, symbolic_actions) for c in segment]
            if clauses:
                parts.append("Follower " + ", ".join(clauses) + ".")
                last_speaker = None
    return " ".join(parts)


def _interleave(turns: list[tuple[str, str]], actions: list[Mapping[str, Any]], domain: DomainSpec | None) -> list[Any]:
    """Dialog turns and runs of action clauses in time order. When the history's `Text` actions do not match
    the driver's turns one to one, the whole dialog comes first."""
    texts = [n for n, a in enumerate(actions) if a.get("action_name") == "Text"]
    driver_turns = sum(SPEAKERS.get(s) == "Follower" for s, _ in turns)
    clauses = action_clauses(actions, domain)
    if len(texts) != driver_turns or not texts:
        return [*turns, clauses]
    # Cut the action history at each driver utterance; the clauses of a cut keep their global numbering.
    cuts = [0, *texts, len(actions)]
    runs = [_clauses_between(actions, clauses, cuts[k], cuts[k + 1], domain) for k in range(len(cuts) - 1)]
    segments: list[Any] = []
    driver = 0
    for speaker, utterance in turns:
        if SPEAKERS.get(speaker) == "Follower":
            segments.append(runs[driver])
            driver += 1
        segments.append((speaker, utterance))
    segments.extend(runs[driver:])
    return segments


def _clauses_between(actions: list[Mapping[str, Any]], clauses: list[ActionClause], start: int, stop: int,
                     domain: DomainSpec | None) -> list[ActionClause]:
    """The clauses made from actions[start:stop]: counted by the manipulation actions before `start`."""
    def produced(upto: int) -> int:
        return len(action_clauses(actions[:upto], domain))
    return clauses[produced(start):produced(stop)]
