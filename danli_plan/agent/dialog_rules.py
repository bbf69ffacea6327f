"""A rule-based subgoal reader: keywords and patterns over the Commander's words, no learning and no peeking
at the episode's gold subgoals or task. It finds the task family from the task sentence (`make a plate of
toast`, `put all the forks in one drawer`), the objects from the ontology's words, and writes the family's
subgoals; step instructions (`rinse the plate`) add the optional steps they name. A dialog whose family it
cannot tell (breakfast) is read step by step, in the order the steps are said.
"""

from __future__ import annotations

import difflib
import itertools
import re
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from danli_plan.domain import DomainSpec, load_domain
from danli_plan.errors import OntologyError
from danli_plan.files import read_json_object
from danli_plan.subgoal import Subgoal
from danli_plan.subgoal_source import SubgoalPrediction, dialog_turns
from danli_plan.verbalise import plural

NUMBERS = {"a": 1, "an": 1, "one": 1, "two": 2, "three": 3, "four": 4, "five": 5}
WORDS_FILE = "dialog_words.json"
"""The commander's words for classes and groups besides the ontology's (in the domain folder; optional)."""
FOODS = ("Bread", "Potato", "Apple", "Tomato", "Lettuce", "Egg")
PUT_ALL_COPIES = 3
"""Subgoals written for "all the X": the dialog does not say how many there are."""
PLACE = "parentReceptacles"
TYPO_CUTOFF = 0.84
"""difflib's similarity from which a word is read as a typo of an object word."""
LETTERS = "abcdefghijklmnopqrstuvwxyz0123456789'"
"""What the dialog's words are made of (`_clean`)."""
LANDMARK_PREPOSITIONS = ("near", "by", "next to", "beside", "behind", "left of", "right of", "left to", "right to",
                         "in front of", "above", "below", "under", "underneath", "beneath", "around", "close to",
                         "across from", "opposite", "between")
"""Words that put an object beside another, never into it: what follows them is a landmark of a location
(`the tomato in front of the toaster`, `the mug near the plant`), not something to act on."""
PLACE_WORDS = r"^(?: (?:no|sorry|oops|actually|it's|it|is|are|they're|'s|should|be|was|sits|you|can|find|look|check|try|there|maybe|i|think|"\
              r"somewhere|top|bottom|upper|lower|the|a|an|one|that|this|other|of|left|right))* (?:in|on|inside|at|from|atop) "
"""The words of a turn that says where something is, up to the place (`it's in the drawer`, `on the table`, a repair:
`no the upper cupboard`)."""
PLACING_WORDS = ("put", "place", "move", "goes", "set", "bring", "take it", "drop", "serve")
"""Words of a turn that tells a placement rather than where something is."""
COFFEE = re.compile(r" coffee(?! maker| machine)| (?:put|place|move) .*coffee (?:maker|machine)")
"""Coffee to make, or a mug put in the machine; the machine alone (`use the coffee maker`) names a tool."""
TOAST = re.compile(r" toast(?!er)| toaster .*bread| bread .*toaster")
"""Toast to make: the word, or the toaster with bread (`using a toaster` alone names a tool)."""


class DialogRules:
    """The `rules` subgoal source (a SubgoalPredictor)."""

    def __init__(self, domain: DomainSpec | None = None) -> None:
        self.domain = domain or load_domain("teach")
        self.words = object_words(self.domain)
        self.words.update(dialog_words(self.domain))
        self.single = {w for w in self.words if " " not in w and len(w) >= 5}
        self._candidates = sorted(self.single)
        self._lengths = np.array([len(w) for w in self._candidates])
        self._letters = np.array([[w.count(c) for c in LETTERS] for w in self._candidates]).reshape(len(self._candidates), len(LETTERS))
        self.longest_first = sorted(self.words, key=len, reverse=True)
        names = "|".join(re.escape(w) for w in self.longest_first)
        self._landmark = re.compile(rf" (?:{'|'.join(LANDMARK_PREPOSITIONS)})(?: [a-z0-9']+){{0,3}}? (?:{names})(?= )")
        self.mended: dict[str, str] = {}
        """Each word seen so far, mended (a typo's closest object word is sought once)."""

    def predict(self, instance: Mapping[str, Any]) -> SubgoalPrediction:
        return SubgoalPrediction((), tuple(self.read([text for role, text in dialog_turns(instance) if role == "Commander"])))

    def read(self, utterances: Sequence[str]) -> list[Subgoal]:
        """The subgoals of what the commander said: the task's family from its sentence (and a step said after
        `then` in it), else step by step."""
        said = [self._clean(text) for text in utterances]
        for n, text in enumerate(said):
            task, _, then = text.partition(" then ")
            subgoals = self._family(task + " ", said[n + 1:])
            if subgoals is not None:
                return subgoals + [s for s in self._step(" " + then) if s not in subgoals] if then else subgoals
        return [s for text in said for s in self._step(text)]

    def named(self, utterances: Sequence[str]) -> list[str]:
        """The classes the utterances name, in order of mention (typos mended, landmarks left out)."""
        return [name for text in utterances for name in self._objects(self._clean(text))]

    # -- words ------------------------------------------------------------------------------------
    def _clean(self, text: str) -> str:
        """Lowercase words, typos mended toward the object words the ontology knows, landmarks of locations left
        out (`by the coffee maker` names no coffee to make)."""
        words = re.findall(r"[a-z0-9']+", text.lower())
        return self._landmark.sub("", " " + " ".join(self._mend(word) for word in words) + " ")

    def _mend(self, word: str) -> str:
        if len(word) < 5 or word in self.single:
            return word
        if word not in self.mended:
            close = difflib.get_close_matches(word, self._near(word), n=1, cutoff=TYPO_CUTOFF)
            self.mended[word] = close[0] if close else word
        return self.mended[word]

    def _near(self, word: str) -> list[str]:
        """The object words that pass get_close_matches' two quick bounds for `word` (lengths, shared letters),
        computed at once: difflib then gives the answer it gives over all of them, for a fraction of the work."""
        total = self._lengths + len(word)
        shared = np.minimum(self._letters, [word.count(c) for c in LETTERS]).sum(1)
        keep = (2.0 * np.minimum(self._lengths, len(word)) / total >= TYPO_CUTOFF) & (2.0 * shared / total >= TYPO_CUTOFF)
        return [self._candidates[n] for n in np.flatnonzero(keep)]

    def _objects(self, text: str) -> list[str]:
        """Classes named in the text, in order of mention (longest words first where they overlap)."""
        return [name for _, _, name in self._mentions(text)]

    def _mentions(self, text: str) -> list[tuple[int, int, str]]:
        """(start, end, class) of each object word in the text, in order of mention."""
        found: list[tuple[int, int, str]] = []
        taken: list[range] = []
        for word in self.longest_first:
            if f" {word} " not in text:
                continue
            for match in re.finditer(rf" {re.escape(word)} ", text):
                span = range(match.start(), match.end())
                if not any(set(span) & set(t) for t in taken):
                    taken.append(span)
                    found.append((match.start(), match.end(), self.words[word]))
        return sorted(found)

    def places(self, turns: Sequence[tuple[str, str]]) -> dict[str, str]:
        """Where the commander says things are, each class's latest place: `the plate is on the dining table`,
        `you can find a plate in the cabinet`, or a bare place (`on the table`) answering the driver's question
        about the object it names last. Turns that tell a placement (`put the mug in the sink`) say none."""
        found: dict[str, str] = {}
        asked: str | None = None
        for role, utterance in turns:
            text = self._clean(utterance)
            mentions = self._mentions(text)
            if role != "Commander":
                asked = mentions[-1][2] if mentions else asked
                continue
            if self._has(text, *PLACING_WORDS):
                continue
            if asked is not None and len(mentions) == 1 and re.match(PLACE_WORDS, text[:mentions[0][0] + 1]):
                found[asked] = mentions[0][2]
            for (_, end, what), (start, _, where) in itertools.pairwise(mentions):
                if re.search(PLACE_WORDS, text[end - 1:start + 1]):
                    found[what] = where
        return found

    @staticmethod
    def _number(text: str) -> int:
        for word in re.findall(r"[a-z0-9]+", text):
            if word.isdigit():
                return int(word)
            if word in NUMBERS and word not in ("a", "an"):
                return NUMBERS[word]
        return 1

    @staticmethod
    def _count_of(text: str, food: str) -> int:
        """How many slices of a food the text asks for (`2 slices of cooked potato`, `two tomato slices`), 1 if unsaid."""
        name = food.lower()
        match = re.search(rf" (\w+) (?:slices? |pieces? )of (?:\w+ )?{name}| (\w+) {name} (?:slices|pieces)", text)
        word = next((w for w in match.groups() if w), "") if match else ""
        return int(word) if word.isdigit() else NUMBERS.get(word, 1)

    def _affords(self, name: str, affordance: str) -> bool:
        ontology = self.domain.ontology
        return ontology.has_class(name) and ontology.affords(name, affordance)

    def _whole(self, name: str) -> str:
        """The whole a slice class is cut from (`potato slices` name the potato to cut), else the class itself."""
        spec = self.domain.whole_of(name)
        return spec.whole if spec else name

    @staticmethod
    def _has(text: str, *words: str) -> bool:
        return any(f" {w}" in text for w in words)

    def _cooks(self, text: str) -> bool:
        """Whether the text asks for food cooked or toasted (a later turn of the slicing family: `we need a cooked
        potato slice`, `toast a slice of bread`, cooks the slices the task sentence cuts)."""
        return self._has(text, "cook") or bool(TOAST.search(text))

    # -- the task sentence ------------------------------------------------------------------------
    def _family(self, text: str, later: list[str]) -> list[Subgoal] | None:
        has = self._has
        objects = self._objects(text)
        later_text = " ".join(later)
        if has(text, "breakfast"):
            return None if not later else [s for t in later for s in self._step(t)]
        if has(text, "sandwich"):
            lettuce, tomato = has(later_text, "lettuce") or not has(later_text, "tomato"), has(later_text, "tomato")
            parts = [("Bread", 2, True)] + ([("Lettuce", 1, False)] if lettuce else []) + ([("Tomato", 1, False)] if tomato else [])
            return self._plate(parts, "Plate", later_text)
        if has(text, "salad"):
            parts = [(food, self._count_of(text + later_text, food), food == "Potato")
                     for food in ("Lettuce", "Tomato", "Potato") if has(text + later_text, food.lower())]
            return self._plate(parts or [("Lettuce", 1, False), ("Tomato", 1, False)], "Plate", later_text)
        if has(text, "plant"):
            return [Subgoal("HousePlant", "isFilledWithLiquid")]
        if has(text, "boil"):
            food = next((o for o in objects if o in ("Potato", "Egg")), "Potato")
            return [Subgoal(food, "simbotIsBoiled")]
        if COFFEE.search(text):
            rinsed = any(has(t, "rinse", "clean", "wash", "dirty") and set(self._objects(t)) <= {"Mug"} for t in later)
            return [Subgoal("Mug", "isClean")] * rinsed + [Subgoal("Mug", "simbotIsFilledWithCoffee")]
        if TOAST.search(text) and not has(text, "slices of", "slice of"):
            return self._plate([("Bread", 1, True)], "Plate", later_text)
        if has(text, "all ", "every "):
            if len(objects) < 1:
                return None
            what = objects[0]
            if has(text, "clean", "rinse", "wash", "dirty"):
                return [Subgoal(what, "isClean")] * PUT_ALL_COPIES
            where = objects[1] if len(objects) > 1 else "CounterTop"
            return [Subgoal(what, PLACE, where)] * PUT_ALL_COPIES
        if has(text, "slice", "sliced", "cut", "piece"):
            sliced = next((w for o in objects for w in [self._whole(o)] if w in FOODS), None)
            dish = next((o for o in objects if o in ("Plate", "Bowl")), "Plate")
            if sliced is None:
                return None
            cooked = self._cooks(text) or any(self._cooks(t) and sliced in map(self._whole, self._objects(t)) for t in later)
            return self._plate([(sliced, self._number(text), cooked)], dish, later_text)
        return None

    def _plate(self, parts: list[tuple[str, int, bool]], dish: str, later: str) -> list[Subgoal]:
        """Foods on a dish: cook what must be cooked, rinse the dish when the dialog says so, serve every slice."""
        steps = [Subgoal(f"{food}Sliced", "isCooked") for food, count, cooked in parts if cooked for _ in range(count)]
        if self._has(later, "rinse", "clean", "wash", "dirty"):
            steps.append(Subgoal(dish, "isClean"))
        steps += [Subgoal(f"{food}Sliced", PLACE, dish) for food, count, _ in parts for _ in range(count)]
        return steps

    # -- one step instruction ---------------------------------------------------------------------
    def _step(self, text: str) -> list[Subgoal]:
        has = self._has
        objects = self._objects(text)
        count = self._number(text)
        if COFFEE.search(text):
            return [Subgoal("Mug", "simbotIsFilledWithCoffee")]
        if has(text, "plant"):
            return [Subgoal("HousePlant", "isFilledWithLiquid")]
        if not objects:
            return []
        first = objects[0]
        # What is cut, boiled or cooked is the food named (or a named slice's whole), not the knife, pot or pan.
        food = next((o for o in objects if o in FOODS), first)
        cooked = next((w for o in objects for w in [self._whole(o)] if w in FOODS), first)
        if TOAST.search(text):
            return [Subgoal("BreadSliced", "isCooked")] * count
        if has(text, "boil"):
            return [Subgoal(food, "simbotIsBoiled")]
        if has(text, "cook") and cooked in FOODS:
            return [Subgoal(f"{cooked}Sliced", "isCooked")] * count
        if has(text, "rinse", "clean", "wash", "dirty"):
            dirty = self.domain.ontology.state_affordances.get("isDirty", "")
            return [Subgoal(next((o for o in objects if self._affords(o, dirty)), first), "isClean")]
        if has(text, "slice", "cut") and food in FOODS:
            return [Subgoal(food, "isSliced")]
        if has(text, "put", "place", "move", "goes", "go ") and len(objects) > 1:
            patient = f"{first}Sliced" if first in FOODS and first != "Egg" else first
            return [Subgoal(patient, PLACE, objects[-1])] * count
        return []


def object_words(domain: DomainSpec) -> dict[str, str]:
    """Each class's words and their plural -> the class (classes without words, and structural ones, have none);
    the first class to claim a form keeps it."""
    words: dict[str, str] = {}
    for name, cls in domain.ontology.classes.items():
        if not cls.structural and cls.words:
            words.setdefault(cls.words, name)
            words.setdefault(plural(cls.words), name)
    return words


def dialog_words(domain: DomainSpec) -> dict[str, str]:
    """The commander's words for classes and groups (`counter`, `cupboard`, `dishes`) from the domain folder's
    `dialog_words.json`, each checked to name a class or a semantic class; none when the file is absent."""
    path = domain.folder / WORDS_FILE
    if not path.is_file():
        return {}
    data = read_json_object(path, OntologyError, "commander's words", "see docs/subgoal-predictor.md")
    words: dict[str, str] = {}
    for key in ("synonyms", "groups"):
        table = data.get(key, {})
        if not isinstance(table, dict):
            raise OntologyError(f"{path}: {key}: expected an object of word -> class, found {type(table).__name__}")
        for word, name in table.items():
            known = domain.ontology.has_class(name) or name in domain.ontology.semantic_classes
            if not isinstance(name, str) or not known:
                raise OntologyError(f"{path}: {key}.{word}: {name!r} is neither a class nor a semantic class of the domain; "
                                    "use a name from ontology.json")
            words[word] = name
    return words
