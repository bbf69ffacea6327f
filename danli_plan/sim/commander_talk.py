"""The turns a real TEACh commander and driver add around one step: where things are (the receptacle and a
landmark), the driver's questions and their answers, hedges, a wrong place and its repair, a wrong object
and "no, the other one", directions, a step split over short turns, reports and off-task chat.

Counted in TEACh's train split (docs/subgoal-predictor.md, Round 6), real commanders spend as many turns on
locations as on steps; this module makes the generated interleaved dialog (danli_plan.sim.dialog) do the
same. Every place said is read from the world the step starts in: a `LOCATION` or `REPAIR` turn records the
instance it is about and the receptacle it names, so a test can check it; a `MISTAKE` (a wrong place) is
always followed by a `REPAIR` naming the true one. The phrasings are data (`commander_talk.json` in the
domain folder); everything is drawn from the caller's `random.Random`.
"""

from __future__ import annotations

import random
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from enum import Enum
from functools import lru_cache
from pathlib import Path
from typing import Any

from danli_plan.domain import DomainSpec
from danli_plan.errors import OntologyError
from danli_plan.files import read_json_object
from danli_plan.sim.gold_subgoals import PLACE, GoldStep
from danli_plan.sim.spoken_places import Heights, Place, destination_preposition, place_of, place_words
from danli_plan.world import Instance, WorldState

TALK_FILE = "commander_talk.json"
C, D = "Commander", "Driver"


class TurnKind(Enum):
    """What a generated turn does, in the kinds counted on the real dialogs."""

    GREETING = "greeting"
    TASK = "task"
    STEP = "step"
    LOCATION = "location"
    MISTAKE = "mistake"
    REPAIR = "repair"
    HEDGE = "hedge"
    DIRECTION = "direction"
    ANSWER = "answer"
    CHAT = "chat"
    QUESTION = "question"
    REPORT = "report"
    ASIDE = "aside"


@dataclass(frozen=True)
class Line:
    """One turn before the chat noise: who says it, what kind it is, and the place it claims (`about` is in or
    on `place`), if any."""

    role: str
    text: str
    kind: TurnKind
    about: str | None = None
    place: str | None = None
    hedged: bool = False


REQUIRED = frozenset({"spoken_names", "landmarks", "heights", "location", "location_hedged", "location_vague", "refine",
                      "refine_asked", "answer_moved", "answer_wait", "mistake", "repair_place", "identity_something", "identity_hedge",
                      "directions", "directions_at", "confirm", "confirm_yes", "confirm_no", "ask_where", "ask_in",
                      "answer_yes_in", "answer_no_in", "ask_dirty", "answer_dirty", "answer_clean", "ask_where_to",
                      "answer_where_to", "report", "ask_next", "driver_aside", "commander_chat", "step_tail", "step_head",
                      "states", "wrong_places"})


@lru_cache(maxsize=4)
def load_talk(folder: Path) -> dict[str, Any]:
    """The phrasings of `folder/commander_talk.json` (checked for the keys this module reads)."""
    path = folder / TALK_FILE
    data = read_json_object(path, OntologyError, "commander phrasings", "the teach domain ships one")
    missing = sorted(REQUIRED - data.keys())
    if missing:
        raise OntologyError(f"{path}: missing {', '.join(missing)}; expected every key of the teach domain's {TALK_FILE}")
    return data


class CommanderTalk:
    """The turns around the steps of one game, grounded in `world` (the scene when the game starts): an
    instance is only located while no earlier step can have moved it (its object, its tools, their contents)."""

    def __init__(self, domain: DomainSpec, world: WorldState, rng: random.Random, word: Callable[[str], str]) -> None:
        self.domain, self.world, self.rng, self.word = domain, world, rng, word
        self.talk = load_talk(domain.folder)
        self.touched: set[str] = set()
        self.used: set[str] = set()  # receptacles a step worked in (the sink, a burner): the driver may have emptied them

    # -- words --------------------------------------------------------------------------------------
    def pick(self, options: Sequence[str]) -> str:
        return self.rng.choice(list(options))

    def name(self, class_name: str) -> str:
        spoken = self.talk["spoken_names"].get(class_name)
        return self.pick(spoken) if spoken else self.word(class_name)

    def fill(self, template: str, **fields: str) -> str:
        obj = fields.get("obj", "")
        text = template.replace("{a obj}", ("an " if obj[:1] in "aeiou" else "a ") + obj if obj else "one")
        for key, value in fields.items():
            text = text.replace("{" + key + "}", value)
        return text

    def phrase(self, key: str, **fields: str) -> str:
        return self.fill(self.pick(self.talk[key]), **fields)

    def place_text(self, place: Place) -> str:
        text = place_words(place, self.name, self.pick, self.rng.random())
        return text.replace(" the ", " ", 1) if self.rng.random() < 0.2 else text  # "in cabinet above fridge"

    # -- what may be located ------------------------------------------------------------------------
    def place(self, instance: Instance) -> Place | None:
        if instance.id in self.touched or any(a in self.touched or a in self.used for a in self.world.ancestors(instance.id)):
            return None
        heights = self.talk["heights"]
        return place_of(self.world, instance.id, self.domain, self.talk["landmarks"],
                        Heights(float(heights["top"]), float(heights["bottom"]), tuple(heights["classes"])))

    def step_done(self, steps: Sequence[GoldStep]) -> None:
        """Forget where the objects of these steps and their tools are, and what was in the receptacles the steps
        used (a dish moved out of the sink to make room): the driver may have moved them."""
        ontology = self.domain.ontology
        for step in steps:
            classes: set[str] = set()
            for name in (step.subgoal.patient, step.oracle.patient, step.oracle.destination or ""):
                if name in self.world.by_id:
                    self.touched.add(name)
                    classes.add(self.world.by_id[name].class_name)
                elif name in ontology.classes or name in ontology.semantic_classes:
                    classes.update(ontology.members(name))
            spec = self.domain.predicates.get(step.subgoal.predicate)
            for patient in sorted(classes) or [step.subgoal.patient]:
                classes.update(spec.tools_of(patient) if spec else ())
            if step.subgoal.predicate == PLACE and step.subgoal.patient.endswith("Sliced"):
                classes.add(step.subgoal.patient[:-len("Sliced")])
            for i in self.world.instances:
                if i.class_name in classes:
                    movable = ontology.has_class(i.class_name) and ontology.affords(i.class_name, "pickupable")
                    (self.touched if movable else self.used).add(i.id)

    # -- the exchanges ------------------------------------------------------------------------------
    def step_lines(self, step: GoldStep, count: int, full: str) -> list[Line]:
        """The step told in one turn (`full`), in two short ones (what, then how or where to), or its head only."""
        s, draw = step.subgoal, self.rng.random()
        key = _phrasing_key(step)
        heads = self.talk["step_head"].get(key)
        if not heads or draw < 0.78:
            return [Line(C, full, TurnKind.STEP)]
        obj = self.word("Bread" if s.patient == "Toast" else s.patient)
        head = self.fill(self.pick(heads), obj=obj if count == 1 else self.word(s.patient))
        if draw < 0.88:
            tail = self.fill(self.pick(self.talk["step_tail"][key]), to=self.destination(step))
            return [Line(C, head, TurnKind.STEP), Line(C, tail, TurnKind.STEP)]
        return [Line(C, head, TurnKind.STEP)]

    def destination(self, step: GoldStep) -> str:
        dest = step.subgoal.destination or ""
        prep = destination_preposition(self.domain, dest)
        return f"{prep} the {self.name(dest) if dest in self.talk['spoken_names'] else self.word(dest)}" if dest else "there"

    def about(self, topics: Sequence[Instance], step: GoldStep) -> list[Line]:
        """Turns about the step's objects: where they are (asked or not), with hedges, repairs, directions."""
        lines: list[Line] = []
        for instance in topics[:3]:
            place = self.place(instance)
            draw = self.rng.random()
            if place is None:
                if draw < 0.25 and instance.id in self.touched:
                    lines += self.ask_unknown(instance)
                continue
            obj = self.word(instance.class_name)
            if draw < 0.36:
                lines += self.asked(instance, place, obj)
            elif draw < 0.7:
                lines += self.told(instance, place, obj)
            elif draw < 0.79:
                lines += self.mistaken(instance, place, obj)
            elif draw < 0.83:
                lines += self.identity(instance, place, obj)
            elif draw < 0.89:
                lines += self.vague(instance, place)
            elif draw < 0.94:
                lines += self.asked_in(instance, place, obj)
            elif draw < 0.98:
                lines += self.confirmed(instance, place, obj)
        lines += self.step_questions(step, topics)
        return lines

    def located(self, instance: Instance, place: Place, key: str = "location", kind: TurnKind = TurnKind.LOCATION,
                hedged: bool = False, obj: str = "") -> Line:
        text = self.phrase(key, obj=obj or self.word(instance.class_name), place=self.place_text(place))
        return Line(C, text, kind, instance.id, place.receptacle, hedged)

    def told(self, instance: Instance, place: Place, obj: str) -> list[Line]:
        """Where it is (maybe hedged), maybe said again in more words, maybe a direction."""
        hedged = self.rng.random() < 0.15
        lines = [self.located(instance, place, "location_hedged" if hedged else "location", hedged=hedged, obj=obj)]
        if self.rng.random() < 0.15:
            text = f"the {obj} is {place_words(place, self.name, self.pick, 1.0)}"
            lines.append(Line(C, text, TurnKind.LOCATION, instance.id, place.receptacle))
        return lines + self.directions(place)

    def asked(self, instance: Instance, place: Place, obj: str) -> list[Line]:
        lines = [Line(D, self.phrase("ask_where", obj=obj), TurnKind.QUESTION)]
        if self.rng.random() < 0.2:
            lines.append(Line(C, self.phrase("answer_wait", obj=obj), TurnKind.HEDGE, hedged=True))
        lines += self.told(instance, place, obj)
        if self.rng.random() < 0.15 and place.landmark is not None:
            lines += self.refined(instance, place, asked=True)
        return lines

    def ask_unknown(self, instance: Instance) -> list[Line]:
        """A question about something already moved: the commander does not say where (it may be anywhere now)."""
        obj = self.word(instance.class_name)
        answer = self.pick(self.talk["answer_moved"])
        return [Line(D, self.phrase("ask_where", obj=obj), TurnKind.QUESTION), Line(C, answer, TurnKind.ANSWER)]

    def mistaken(self, instance: Instance, place: Place, obj: str) -> list[Line]:
        wrong = [i for i in self.world.instances if i.class_name in self.talk["wrong_places"] and i.class_name != place.receptacle_class]
        if not wrong:
            return self.told(instance, place, obj)
        other = self.rng.choice(wrong)
        preposition = self.domain.ontology.placement.preposition(other.class_name)
        other_word, true_word = self.name(other.class_name), self.name(place.receptacle_class)
        mistake = self.phrase("mistake", obj=obj, place=f"{preposition} the {other_word}")
        repair = self.phrase("repair_place", place=self.place_text(place), rec=true_word, other=other_word)
        return [Line(C, mistake, TurnKind.MISTAKE, instance.id, other.id),
                Line(C, repair, TurnKind.REPAIR, instance.id, place.receptacle)]

    def identity(self, instance: Instance, place: Place, obj: str) -> list[Line]:
        hedge = self.phrase("identity_hedge", obj=obj)
        return [self.located(instance, place, "identity_something"), Line(C, hedge, TurnKind.HEDGE, instance.id, hedged=True)]

    def vague(self, instance: Instance, place: Place) -> list[Line]:
        vague = self.phrase("location_vague", rec=self.name(place.receptacle_class), prep=place.preposition)
        lines = [Line(C, vague, TurnKind.LOCATION, instance.id, place.receptacle)]
        return lines + self.refined(instance, place, asked=self.rng.random() < 0.6)

    def refined(self, instance: Instance, place: Place, asked: bool) -> list[Line]:
        """Which one of its kind the receptacle is: its height, the landmark next to it."""
        options = [t for t in self.talk["refine"] if ("{height}" not in t or place.height)
                   and ("{mark}" not in t or place.landmark is not None)]
        if not options:
            return []
        mark = place.landmark
        text = self.fill(self.pick(options), height=place.height or "", rec=self.name(place.receptacle_class),
                         relation=mark.relation.value if mark else "", mark=self.name(mark.class_name) if mark else "")
        lines = [Line(D, self.phrase("refine_asked", rec=self.name(place.receptacle_class)), TurnKind.QUESTION)] if asked else []
        return [*lines, Line(C, text, TurnKind.DIRECTION, instance.id, place.receptacle)]

    def directions(self, place: Place) -> list[Line]:
        draw = self.rng.random()
        at = self.talk["directions_at"]
        if draw < 0.12 and place.openable:
            return [Line(C, self.fill(self.pick(at["open"]), rec=self.name(place.receptacle_class)), TurnKind.DIRECTION)]
        if draw < 0.2 and place.height:
            return [Line(C, self.pick(at["up" if place.height == "top" else "down"]), TurnKind.DIRECTION)]
        if draw < 0.3 and place.landmark is not None:
            return [Line(C, self.phrase("directions", mark=self.name(place.landmark.class_name)), TurnKind.DIRECTION)]
        return []

    def asked_in(self, instance: Instance, place: Place, obj: str) -> list[Line]:
        """The driver guesses a receptacle; the answer says whether it is right (and where, when not)."""
        guesses = sorted({i.class_name for i in self.world.instances if i.class_name in self.talk["wrong_places"]})
        guess = place.receptacle_class if self.rng.random() < 0.4 or not guesses else self.rng.choice(guesses)
        prep = self.domain.ontology.placement.preposition(guess)
        question = Line(D, self.phrase("ask_in", obj=obj, rec=self.name(guess), prep=prep), TurnKind.QUESTION)
        key = "answer_yes_in" if guess == place.receptacle_class else "answer_no_in"
        answer = self.phrase(key, place=self.place_text(place))
        return [question, Line(C, answer, TurnKind.LOCATION, instance.id, place.receptacle)]

    def confirmed(self, instance: Instance, place: Place, obj: str) -> list[Line]:
        """The driver holds up one of several; "no, the other one" and where it is, or yes."""
        question = Line(D, self.phrase("confirm", obj=obj), TurnKind.QUESTION)
        siblings = [i for i in self.world.instances if i.class_name == instance.class_name and i.id != instance.id]
        if not siblings or self.rng.random() < 0.4:
            return [question, Line(C, self.pick(self.talk["confirm_yes"]), TurnKind.ANSWER)]
        no = Line(C, self.phrase("confirm_no", obj=obj), TurnKind.REPAIR)
        return [question, no, Line(C, f"the one {self.place_text(place)}", TurnKind.REPAIR, instance.id, place.receptacle)]

    def step_questions(self, step: GoldStep, topics: Sequence[Instance]) -> list[Line]:
        """A yes/no question about the step (is the dish dirty? on the plate?) answered from the scene."""
        s, draw = step.subgoal, self.rng.random()
        target = next((i for i in topics if i.id == step.oracle.patient), None)
        if draw < 0.1 and target is not None and self.place(target) is not None \
                and self.domain.ontology.has_class(target.class_name) and self.domain.ontology.affords(target.class_name, "dirtyable"):
            answer = self.pick(self.talk["answer_dirty" if target.state("isDirty") else "answer_clean"])
            return [Line(D, self.phrase("ask_dirty", obj=self.word(target.class_name)), TurnKind.QUESTION),
                    Line(C, answer, TurnKind.ANSWER)]
        if draw < 0.2 and s.predicate == PLACE and s.destination:
            question = self.phrase("ask_where_to", rec=self.word(s.destination))
            return [Line(D, question, TurnKind.QUESTION), Line(C, self.phrase("answer_where_to", to=self.destination(step)), TurnKind.ANSWER)]
        return []

    def report(self, step: GoldStep) -> list[Line]:
        """The driver says the step is done (and maybe asks for the next); the commander may answer."""
        s = step.subgoal
        states = self.talk["states"].get(_phrasing_key(step), ["done"])
        lines = [Line(D, self.phrase("report", obj=self.word("Bread" if s.patient == "Toast" else s.patient),
                                     state=self.pick(states)), TurnKind.REPORT)]
        if self.rng.random() < 0.3:
            lines.append(Line(D, self.pick(self.talk["ask_next"]), TurnKind.REPORT))
        return lines

    def chat(self, role: str) -> Line:
        return Line(role, self.pick(self.talk["commander_chat" if role == C else "driver_aside"]),
                    TurnKind.CHAT if role == C else TurnKind.ASIDE)


def _phrasing_key(step: GoldStep) -> str:
    """The key of a step's phrasings: its predicate, toasting apart from other cooking."""
    s = step.subgoal
    return "isCookedBreadSliced" if s.predicate == "isCooked" and s.patient in ("BreadSliced", "Toast") else s.predicate
