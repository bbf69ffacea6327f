"""Commander-Driver dialogs for generated episodes, in the loose style of TEACh's: greetings, the driver
asking what to do, the task said in one of many ways, step instructions (some missing, some out of order),
questions about where things are answered from the true scene, chit-chat, lowercase and typos.

Everything is drawn from a `random.Random`, so a seed gives the same dialog everywhere. The phrasings are
our own; words for objects come from the ontology (`CoffeeMachine` -> "coffee machine"). An episode's own
dialog (`make_dialog`) is this module's alone; the interleaved dialog of EDH segments (`interleaved_talk`,
`interleaved_dialog`) adds the talk real commanders have around each step (danli_plan.sim.commander_talk).
"""

from __future__ import annotations

import random
from collections.abc import Sequence
from dataclasses import dataclass

from danli_plan.domain import DomainSpec
from danli_plan.sim.commander_talk import CommanderTalk, Line, TurnKind
from danli_plan.sim.gold_subgoals import PLACE, GoldStep
from danli_plan.sim.spoken_places import destination_preposition
from danli_plan.tasks.families import Task
from danli_plan.verbalise import plural
from danli_plan.world import Instance, WorldState, horizontal_distance

Turn = tuple[str, str]
TaggedTurn = tuple[str, str, int]
"""A turn with the number of gold steps the driver has done when it is said."""
TaggedLine = tuple[Line, int]
"""A turn with its kind and the place it claims, and the number of gold steps done when it is said."""
C, D = "Commander", "Driver"

LANDMARKS = ("Sink", "Fridge", "StoveBurner", "CoffeeMachine", "Toaster", "Microwave", "DiningTable", "Window",
             "GarbageCan", "Shelf")
NUMBERS = {1: ("one", "a", "1"), 2: ("two", "2"), 3: ("three", "3"), 4: ("four", "4")}

DRIVER_OPENERS = ("hi", "hello", "Hello, what is my task?", "hi what do you need?", "what should I do?",
                  "Hi! What should I do today?", "hello how can i help", "whats first?", "ready", "hey",
                  "Hi. What is my first task?", "how can I help?", "what can i do for you", "hi there, task please")
COMMANDER_OPENERS = ("hi", "hello", "Hi there", "hey", "good morning", "hello!", "hi, thanks for helping today")
ASK_TASK = ("what should I do?", "what's the task?", "what can I do for you?", "what do you need?", "task?",
            "what shall i do today", "what is my task please", "how can I help?", "what do we do first?")
ACKS = ("ok", "okay", "sure", "on it", "got it", "will do", "ok!", "alright", "Sure thing", "okay, one moment", "k")
THANKS = ("thanks", "thank you", "thx", "great, thanks", "ty", "perfect")
COMMANDER_CHAT = ("great job", "good", "nice", "perfect", "awesome", "you're doing great", "thanks!", "cool")
PROGRESS = ("done", "that's done", "finished", "ok done", "done. next?", "what next?", "next?", "anything else?",
            "done, what's next")
SMALL_TALK = ((D, "how are you?"), (C, "good, you?"), (D, "fine thanks")), ((C, "how's it going?"), (D, "good!")), \
             ((D, "nice kitchen"), (C, "haha thanks")), ((C, "sorry for the wait"), (D, "no problem"))
# Tasks whose request already says every step of these kinds (the count included), so a commander may skip
# saying them again; any other step (a dirty dish, bread not yet sliced, a dish moved off the sink, the objects
# of "put all") depends on the scene, and a real commander tells it.
SAID_BY_TASK = frozenset({"Water Plant", "Coffee", "Plate Of Toast", "Boil X", "N Slices Of X In Y",
                          "N Cooked Slices Of X In Y"})
SAID_PREDICATES = frozenset({"isCooked", "simbotIsFilledWithCoffee", "isFilledWithLiquid", "simbotIsBoiled"})
DONT_KNOW = ("not sure, look around", "i can't see it, try the cabinets", "check the cabinets maybe", "let me look...",
             "hmm not sure. maybe the fridge?", "search around the kitchen")

TASK_PHRASES: dict[str, tuple[str, ...]] = {
    "Water Plant": ("water the plant", "please water the plant", "the plant needs some water", "can you water my plant?",
                    "the house plant is dry, give it some water", "we need to water the plant today", "plant needs watering"),
    "Coffee": ("make a coffee", "can you please make coffee?", "we need a cup of coffee", "i'd like coffee in a clean mug",
               "prepare coffee in a clean mug", "make me a mug of coffee please", "coffee please", "i need coffee"),
    "Plate Of Toast": ("make a plate of toast", "i'd like a slice of toast on a plate", "can you make toast and put it on a plate",
                       "we need toast on a clean plate", "please make me some toast", "toast one slice of bread and serve it on a plate"),
    "Boil X": ("boil a {x}", "please boil the {x}", "can you boil a {x} for me?", "we need a boiled {x}",
               "boil {a x} in water", "cook a {x} in boiling water"),
    "N Slices Of X In Y": ("put {n} slice(s) of {x} {prep} a {y}", "serve {n} {x} slices {prep} a clean {y}",
                           "i want {n} slice(s) of {x} {prep} a {y}", "slice {a x} and put {n} piece(s) {prep} a {y}",
                           "can you cut the {x} and serve {n} {prep} a {y}", "we need {n} sliced {x} {prep} a {y}"),
    "N Cooked Slices Of X In Y": ("cook {n} slice(s) of {x} and serve {prep} a {y}", "i'd like {n} cooked {x} slices {prep} a {y}",
                                  "slice a {x}, cook {n} piece(s) and put them {prep} a clean {y}",
                                  "make {n} cooked slice(s) of {x} {prep} a {y} please", "we need {n} cooked {x} slices {prep} a {y}"),
    "Clean All X": ("clean all the {xs}", "please rinse all {xs}", "wash every {x}", "all the {xs} are dirty, clean them",
                    "we need to clean the {xs} today", "can you rinse all the dirty {xs}?"),
    "Put All X On Y": ("put all the {xs} on {any y}", "place every {x} on {any y}", "move all {xs} onto {any y}",
                       "can you put the {xs} on {any y}", "all {xs} need to go on {any y}"),
    "Put All X In One Y": ("put all the {xs} {prep} one {y}", "place every {x} {prep} a single {y}",
                           "collect all {xs} {prep} one {y}", "all the {xs} should go {prep} the same {y}",
                           "can you gather the {xs} {prep} one {y}?"),
    "Sandwich": ("make a sandwich", "can you make a sandwich?", "we're making a sandwich today", "i'd like a sandwich please",
                 "make a sandwich on a plate", "let's make a sandwich"),
    "Salad": ("make a salad", "can you make a salad?", "we need a salad", "i'd like a salad on a plate",
              "please prepare a salad", "let's make salad"),
    "Breakfast": ("prepare breakfast", "we need to make breakfast", "today you are preparing breakfast",
                  "can you make breakfast?", "let's make breakfast", "breakfast time!"),
}


@dataclass(frozen=True)
class _Words:
    """Object words from the ontology, with plurals and articles."""

    domain: DomainSpec

    def of(self, name: str) -> str:
        cls = self.domain.ontology.classes.get(name)
        if cls is not None:
            return cls.words
        return {"Toast": "toast", "CookedPotatoSlice": "cooked potato slice", "Tableware": "tableware",
                "Dishware": "dishes", "Drinkware": "cups", "Silverware": "silverware", "Fruit": "fruit",
                "Tables": "table", "Cookware": "cookware"}.get(name, name.lower())

    def plural(self, name: str) -> str:
        word = self.of(name)
        if word.endswith(("ware", "fruit", "toast")) or word in ("dishes", "cups"):
            return word
        return plural(word)

    def a(self, name: str) -> str:
        word = self.of(name)
        return ("an " if word[0] in "aeiou" else "a ") + word


def _noisy(text: str, rng: random.Random) -> str:
    """Lowercase, dropped punctuation, a typo now and then, as people type in a chat."""
    if rng.random() < 0.55:
        text = text.lower()
    if rng.random() < 0.3:
        text = text.rstrip(".!")
    if rng.random() < 0.12:
        words = text.split()
        k = rng.randrange(len(words))
        w = words[k]
        if len(w) > 3:
            i = rng.randrange(1, len(w) - 1)
            words[k] = rng.choice((w[:i] + w[i + 1] + w[i] + w[i + 2:], w[:i] + w[i + 1:], w[:i] + w[i] + w[i:]))
        text = " ".join(words)
    if rng.random() < 0.08:
        text = text.replace("please", "pls").replace("you", "u")
    return text


class _Dialog:
    def __init__(self, task: Task, steps: Sequence[GoldStep], world: WorldState, domain: DomainSpec, rng: random.Random) -> None:
        self.task, self.steps, self.world, self.domain, self.rng = task, steps, world, domain, rng
        self.words = _Words(domain)
        self.turns: list[Turn] = []
        self.lines: list[Line] = []

    def say(self, role: str, text: str, kind: TurnKind = TurnKind.CHAT) -> None:
        self.speak(Line(role, text, kind))

    def speak(self, line: Line) -> None:
        """Say `line` with the chat noise; its kind and claim are kept beside the turn."""
        text = _noisy(line.text, self.rng)
        self.turns.append((line.role, text))
        self.lines.append(Line(line.role, text, line.kind, line.about, line.place, line.hedged))

    def pick(self, options: Sequence[str]) -> str:
        return self.rng.choice(list(options))

    def number(self, n: int) -> str:
        return self.pick(NUMBERS.get(n, (str(n),)))

    # -- what the task is -------------------------------------------------------------------------
    def task_text(self) -> str:
        p = {k: str(v) for k, v in self.task.params.items()}
        x, y = p.get("X", ""), p.get("Y", "")
        fields = {"x": self.words.of(x) if x else "", "xs": self.words.plural(x) if x else "",
                  "a x": self.words.a(x) if x else "", "y": self.words.of(y) if y else "",
                  "any y": ("any " + self.words.of(y)) if self.rng.random() < 0.5 else ("the " + self.words.of(y)) if y else "",
                  "prep": p.get("preposition", "on"), "n": self.number(int(p["N"])) if "N" in p else ""}
        text = self.pick(TASK_PHRASES[self.task.name])
        for key, value in fields.items():
            text = text.replace("{" + key + "}", value)
        return text.replace("(s)", "s" if int(p.get("N", 1)) > 1 else "")

    # -- one gold step (or a run of the same step) in words ---------------------------------------
    def step_text(self, step: GoldStep, count: int) -> str:
        s = step.subgoal
        x, n = self.words.of(s.patient), count
        many = self.words.plural(s.patient) if n > 1 else x
        amount = f"{self.number(n)} " if n > 1 else self.pick(("a ", "the ", "one "))
        if s.predicate == "isSliced":
            return self.pick((f"slice the {x}", f"cut the {x}", f"grab a knife and slice {self.words.a(s.patient)}",
                              f"cut {self.words.a(s.patient)} with the knife", f"the {x} needs to be sliced"))
        if s.predicate == "isCooked":
            if s.patient == "BreadSliced":
                return self.pick((f"toast {amount}{many}", f"toast {amount}slice{'s' if n > 1 else ''} of bread",
                                  f"make {self.number(n) if n > 1 else 'a'} toast{'s' if n > 1 else ''} in the toaster",
                                  "put the bread in the toaster" if n == 1 else f"toast {self.number(n)} pieces of bread"))
            food = x.replace(" slice", "")
            return self.pick((f"cook {amount}{many}", f"cook {amount}slice{'s' if n > 1 else ''} of {food}",
                              f"cook {self.number(n)} {food} slice{'s' if n > 1 else ''} on the stove or in the microwave"))
        if s.predicate == "isClean":
            if n > 1:
                return self.pick((f"rinse the {self.number(n)} dirty {many}", f"there are {self.number(n)} dirty {many}, wash them",
                                  f"{self.number(n)} {many} need to be cleaned", f"clean the {self.number(n)} {many} in the sink"))
            return self.pick((f"the {x} is dirty, rinse it", f"the {x} needs a rinse", f"clean the dirty {x}",
                              f"wash the {x} in the sink, it's dirty", f"the {x} is dirty so clean it first",
                              f"rinse the {x}, it's not clean"))
        if s.predicate == "simbotIsFilledWithCoffee":
            return self.pick(("fill the mug with coffee", "make coffee in the mug", "put the mug in the coffee machine and turn it on",
                              "use the coffee maker to fill the mug"))
        if s.predicate == "isFilledWithLiquid":
            return self.pick(("fill a cup with water and pour it on the plant", "water the plant", "pour some water into the plant"))
        if s.predicate == "simbotIsBoiled":
            return self.pick((f"boil the {x}", f"put the {x} in a pot of water on the stove", f"cook the {x} in boiling water"))
        y = self.words.of(s.destination or "")
        prep = destination_preposition(self.domain, s.destination or "")
        return self.pick((f"put {amount}{many} {prep} the {y}", f"place {amount}{many} {prep} the {y}",
                          f"move {amount}{many} to the {y}", f"{many} goes {prep} the {y}" if n == 1 else f"{many} go {prep} the {y}"))

    # -- where things are -------------------------------------------------------------------------
    def place_phrase(self, instance: Instance) -> str:
        """Where the instance is, as `in the fridge` or `on the countertop near the sink`; '' when unknown."""
        if not instance.parents:
            return self.landmark(instance)
        parent = self.world.by_id[instance.parents[0]]
        place = f"{self.domain.ontology.placement.preposition(parent.class_name)} the {self.words.of(parent.class_name)}"
        near = self.landmark(parent) if self.rng.random() < 0.5 else ""
        return f"{place} {near}" if near else place

    def where(self, instance: Instance) -> str:
        place = self.place_phrase(instance)
        if not place:
            return self.pick(("not sure, look around", "check near the counters"))
        if not instance.parents:
            return f"it's {place}"
        return self.pick((place, f"it's {place}", f"there is one {place}", f"{place} i think", f"check {place}", f"look {place}"))

    def landmark(self, parent: Instance) -> str:
        if parent.centroid is None:
            return ""
        marks = [i for i in self.world.instances if i.class_name in LANDMARKS and i.id != parent.id and i.centroid is not None]
        if not marks:
            return ""
        mark = min(marks, key=lambda i: horizontal_distance(parent.centroid, i.centroid))  # type: ignore[arg-type]
        if horizontal_distance(parent.centroid, mark.centroid) > 1.5:  # type: ignore[arg-type]
            return ""
        word = "stove" if mark.class_name == "StoveBurner" else self.words.of(mark.class_name)
        return self.pick((f"near the {word}", f"next to the {word}", f"by the {word}", f"close to the {word}"))

    def topics(self, steps: Sequence[GoldStep]) -> list[Instance]:
        """Instances the driver might ask about while doing `steps`: their objects, the knife."""
        wanted: list[str] = []
        for step in steps:
            for name in (step.oracle.patient, step.oracle.destination):
                if name and name not in wanted:
                    wanted.append(name)
            if step.subgoal.predicate == "isSliced" and "Knife" not in wanted:
                wanted.append("Knife")
        found = []
        for name in wanted:
            if name in self.world.by_id:
                found.append(self.world.by_id[name])
                continue
            ontology = self.domain.ontology
            members = set(ontology.members(name)) if name in ontology.classes or name in ontology.semantic_classes else set()
            options = [i for i in self.world.instances if i.class_name in members]
            if options:
                found.append(self.rng.choice(options))
        return found

    def hint(self, instance: Instance) -> None:
        """The commander says where something is before being asked."""
        word, place = self.words.of(instance.class_name), self.place_phrase(instance) or "somewhere around"
        self.say(C, self.pick((f"the {word} is {place}", f"there's {self.words.a(instance.class_name)} {place}",
                               f"you can find the {word} {place}", f"{word}: {place}")))

    def confirm(self, instance: Instance) -> None:
        """The driver checks that it has the right object."""
        word = self.words.of(instance.class_name)
        self.say(D, self.pick((f"this {word}?", f"should i use this {word}?", f"is this the right {word}?", f"found a {word}")))
        self.say(C, self.pick(("yes", "yes that one", "yep", "that works", "any one is fine", "yes!", "correct")))

    def ask_where(self, instance: Instance) -> None:
        word = self.words.of(instance.class_name)
        self.say(D, self.pick((f"where is the {word}?", f"where can i find {self.words.a(instance.class_name)}?",
                               f"where's the {word}", f"which {word}?", f"do you see a {word}?", f"{word}?")))
        self.say(C, self.where(instance) if self.rng.random() < 0.85 else self.pick(DONT_KNOW))

    # -- the whole conversation -------------------------------------------------------------------
    def said_by_task(self, step: GoldStep) -> bool:
        """Whether the task's request already tells this step, so the commander may leave it out."""
        s = step.subgoal
        return self.task.name in SAID_BY_TASK and (s.predicate in SAID_PREDICATES
                                                   or (s.predicate == PLACE and s.patient.endswith("Sliced")))

    def groups(self) -> list[tuple[GoldStep, int]]:
        result: list[tuple[GoldStep, int]] = []
        for step in self.steps:
            if result and result[-1][0].subgoal == step.subgoal:
                result[-1] = (result[-1][0], result[-1][1] + 1)
            else:
                result.append((step, 1))
        return result

    def opening(self) -> None:
        """Greetings, maybe small talk, the task, maybe an acknowledgement: how every dialog starts."""
        rng = self.rng
        greeting, task = TurnKind.GREETING, TurnKind.TASK
        if rng.random() < 0.6:
            self.say(D, self.pick(DRIVER_OPENERS), greeting)
            if rng.random() < 0.5:
                self.say(C, self.pick(COMMANDER_OPENERS), greeting)
        else:
            self.say(C, self.pick(COMMANDER_OPENERS), greeting)
            self.say(D, self.pick(DRIVER_OPENERS if rng.random() < 0.5 else ASK_TASK), greeting)
        if rng.random() < 0.15:
            for role, text in rng.choice(SMALL_TALK):
                self.say(role, text)
        if rng.random() < 0.15:
            self.say(C, f"{self.pick(COMMANDER_OPENERS).rstrip('!')}, {self.task_text()}", task)
        else:
            self.say(C, self.task_text(), task)
        if rng.random() < 0.5:
            self.say(D, self.pick(ACKS))

    def build(self, done: int) -> list[Turn]:
        rng = self.rng
        self.opening()
        groups = self.groups()
        order = list(range(len(groups)))
        style = rng.random()
        if style < 0.25:
            order = [k for k in order if not self.said_by_task(groups[k][0]) or rng.random() < 0.5]  # some said steps left out
        elif style < 0.45 and len(order) > 1:
            a = rng.randrange(len(order) - 1)
            order[a], order[a + 1] = order[a + 1], order[a]  # two steps said out of order
        topics = self.topics(self.steps)
        rng.shuffle(topics)
        asked = 0
        latest = -1
        for k in order:
            step, count = groups[k]
            text = self.step_text(step, count)
            if k < latest:
                text = self.pick(("oh and before that, ", "sorry, first ", "wait, ", "")) + text
            elif latest >= 0 and rng.random() < 0.35:
                text = self.pick(("then ", "next ", "after that ", "and ", "now ", "also ")) + text
            latest = max(latest, k)
            self.say(C, text)
            if rng.random() < 0.3:
                self.say(D, self.pick(ACKS))
            chance = rng.random()
            if topics and asked < 3 and chance < 0.35:
                self.ask_where(topics.pop())
                asked += 1
            elif topics and asked < 3 and chance < 0.5:
                self.hint(topics.pop())
                asked += 1
            elif topics and chance < 0.58:
                self.confirm(topics.pop())
            if done and sum(c for _, c in groups[:k + 1]) <= done and rng.random() < 0.7:
                self.say(D, self.pick(PROGRESS))
                if rng.random() < 0.5:
                    self.say(C, self.pick(COMMANDER_CHAT))
        while topics and asked < 1:
            self.ask_where(topics.pop())
            asked += 1
        if done:
            self.say(D, self.pick(PROGRESS))
        if rng.random() < 0.4:
            self.say(D, self.pick(THANKS) if rng.random() < 0.5 else self.pick(ACKS))
        return self.turns

    def build_interleaved(self) -> list[TaggedLine]:
        """The dialog of a driver told one group of steps at a time, with the talk real commanders add around
        each (danli_plan.sim.commander_talk): the group said just before the driver starts it (or left out when
        the request already tells it), where its objects are, questions and answers, repairs, a report when it
        is done; every turn tagged with the number of steps done when it is said."""
        rng, talk = self.rng, CommanderTalk(self.domain, self.world, self.rng, self.words.of)
        tagged: list[TaggedLine] = []

        def mark(done: int) -> None:
            tagged.extend((line, done) for line in self.lines[len(tagged):])

        self.opening()
        mark(0)
        done = 0
        for step, count in self.groups():
            group = self.steps[done:done + count]
            if not done or not self.said_by_task(step) or rng.random() < 0.35:
                text = self.step_text(step, count)
                if done and rng.random() < 0.35:
                    text = self.pick(("then ", "next ", "after that ", "and ", "now ", "also ")) + text
                for line in talk.step_lines(step, count, text):
                    self.speak(line)
            if rng.random() < 0.12:
                self.say(D, self.pick(ACKS))
            for line in talk.about(self.topics(group), step):
                self.speak(line)
            if rng.random() < 0.08:
                self.speak(talk.chat(D))
            mark(done)
            talk.step_done(group)
            done += count
            if rng.random() < 0.6:
                for line in talk.report(step):
                    self.speak(line)
                if rng.random() < 0.3:
                    self.speak(talk.chat(C))
            mark(done)
        if rng.random() < 0.4:
            self.say(D, self.pick(THANKS))
        mark(done)
        return tagged


def make_dialog(task: Task, steps: Sequence[GoldStep], world: WorldState, domain: DomainSpec, rng: random.Random,
                done: int = 0) -> tuple[Turn, ...]:
    """The dialog of an episode whose driver has already done the first `done` gold steps; locations in
    answers come from `world` (the scene at the start of the game)."""
    return tuple(_Dialog(task, steps, world, domain, rng).build(done))


def interleaved_talk(task: Task, steps: Sequence[GoldStep], world: WorldState, domain: DomainSpec,
                     rng: random.Random) -> tuple[TaggedLine, ...]:
    """The dialog of the whole game said step by step, as TEACh's commanders mostly do, with the talk around
    each step (where things are, questions, repairs): each turn with its kind, the place it claims and the
    number of gold steps done when it is said; places come from `world`, the scene when the game starts."""
    return tuple(_Dialog(task, steps, world, domain, rng).build_interleaved())


def interleaved_dialog(task: Task, steps: Sequence[GoldStep], world: WorldState, domain: DomainSpec,
                       rng: random.Random) -> tuple[TaggedTurn, ...]:
    """`interleaved_talk` as (role, text, steps done) turns (learned.segments cuts it where an EDH instance
    stops)."""
    return tuple((line.role, line.text, done) for line, done in interleaved_talk(task, steps, world, domain, rng))
