"""DANLI-PaP, the paper's procedures-as-programs baseline: a hand-written procedure per subgoal predicate
(isClean = put it in the sink basin, turn the faucet on and off) instead of planning, on the same perception,
navigation and recovery. Each procedure picks the nearest instance that fits; when something it needs was
never seen, the procedure is a Search for it, and the procedure is written again once it is found.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable

from danli_plan.agent.memory import WorldMemory
from danli_plan.agent.plan_source import PlanAttempt
from danli_plan.agent.subgoal_status import achieved_by
from danli_plan.domain import DomainSpec
from danli_plan.plan import PlanStep
from danli_plan.subgoal import Subgoal, instance_class
from danli_plan.world import horizontal_distance

SINKS = ("SinkBasin", "Sink")
CONTAINERS_FOR_WATER = ("WateringCan", "Cup", "Mug", "Bowl", "Pot", "Bottle")


class _Unseen(Exception):
    """The procedure needs an instance of a class nobody has seen."""

    def __init__(self, class_name: str) -> None:
        super().__init__(class_name)
        self.class_name = class_name


class _NoProcedure(Exception):
    """No hand-written procedure covers this subgoal."""


class _Program:
    """Writes a procedure's steps while tracking the hand and open receptacles as they will be."""

    def __init__(self, domain: DomainSpec, memory: WorldMemory) -> None:
        self.domain, self.memory = domain, memory
        self.steps: list[PlanStep] = []
        self.holding = memory.holding
        self.opened: set[str] = set()
        self.used: set[str] = set()

    def nearest(self, classes: tuple[str, ...], avoid: frozenset[str] = frozenset()) -> str:
        pose = self.memory.pose
        options = [i for i in self.memory.of_class(classes) if i.id not in avoid]
        if not options:
            raise _Unseen(classes[0])
        return min(options, key=lambda i: horizontal_distance((pose.x, 0, pose.z), i.centroid) if i.centroid else math.inf).id

    def add(self, action: str, *args: str) -> None:
        self.steps.append(PlanStep(action, args))

    def goto(self, target: str) -> None:
        self.add(self.domain.goto_action, "start", target)

    def closed(self, ident: str) -> bool:
        instance = self.memory.instances.get(ident)
        return instance is not None and instance.states.get("isOpen") is False and ident not in self.opened

    def open_if_closed(self, ident: str) -> None:
        if self.closed(ident):
            self.goto(ident)
            self.add("Open", ident)
            self.opened.add(ident)

    def free_hand(self) -> None:
        if self.holding is not None:
            surface = self.nearest(self.domain.free_surfaces)
            self.goto(surface)
            self.add("Place", self.holding, surface)
            self.holding = None

    def obtain(self, ident: str) -> None:
        if self.holding == ident:
            return
        self.free_hand()
        for parent in self.memory.instances[ident].parents:
            self.open_if_closed(parent)
        self.goto(ident)
        self.add("Pickup", ident)
        self.holding = ident

    def put(self, ident: str, receptacle: str) -> None:
        self.open_if_closed(receptacle)
        self.obtain(ident)
        self.goto(receptacle)
        self.add("Place", ident, receptacle)
        self.holding = None

    def rinse(self, ident: str) -> str:
        """Put it in the sink basin and run the faucet: cleans it, fills it with water."""
        basin = self.nearest(SINKS)
        faucet = self.nearest(("Faucet",))
        self.put(ident, basin)
        self.goto(faucet)
        self.add("ToggleOn", faucet)
        self.add("ToggleOff", faucet)
        return basin

    def toggle(self, ident: str) -> None:
        self.goto(ident)
        self.add("ToggleOn", ident)


def _patient(program: _Program, subgoal: Subgoal, classes: tuple[str, ...]) -> str:
    """The nearest instance of the patient's classes that does not satisfy the subgoal yet."""
    if instance_class(subgoal.patient):
        return subgoal.patient
    done = achieved_by(program.domain, program.memory.world_state(program.domain.name), subgoal)
    return program.nearest(classes, frozenset(done))


def _clean(p: _Program, target: str) -> None:
    p.rinse(target)


def _fill(p: _Program, target: str) -> None:
    if p.memory.instances[target].class_name != "HousePlant":
        p.rinse(target)
        return
    container = p.nearest(CONTAINERS_FOR_WATER)
    basin = p.rinse(container)
    p.goto(basin)
    p.add("Pickup", container)
    p.holding = container
    p.goto(target)
    p.add("PourToFillable", container, target)


def _empty(p: _Program, target: str) -> None:
    sink = p.nearest(SINKS)
    p.obtain(target)
    p.goto(sink)
    p.add("PourToSink", target, sink)


def _slice(p: _Program, target: str) -> None:
    knife = p.nearest(("Knife", "ButterKnife"))
    p.obtain(knife)
    p.goto(target)
    p.add("Slice", target, knife)


def _cook(p: _Program, target: str) -> None:
    if p.memory.instances[target].class_name == "BreadSliced":
        toaster = p.nearest(("Toaster",))
        p.put(target, toaster)
        p.toggle(toaster)
        p.add("ToggleOff", toaster)
        return
    microwave = p.nearest(("Microwave",))
    p.put(target, microwave)
    p.add("Close", microwave)
    p.add("ToggleOn", microwave)
    p.add("ToggleOff", microwave)


def _boil(p: _Program, target: str) -> None:
    pot = p.nearest(("Pot",))
    burner = p.nearest(("StoveBurner",))
    basin = p.rinse(pot)
    p.goto(basin)
    p.add("Pickup", pot)
    p.holding = pot
    p.goto(burner)
    p.add("Place", pot, burner)
    p.holding = None
    p.toggle(_knob_of(p, burner))
    p.put(target, pot)


def _knob_of(p: _Program, burner: str) -> str:
    centre = p.memory.instances[burner].centroid
    knobs = p.memory.of_class(("StoveKnob",))
    if not knobs:
        raise _Unseen("StoveKnob")
    return min(knobs, key=lambda k: horizontal_distance(centre, k.centroid) if centre and k.centroid else math.inf).id


def _coffee(p: _Program, target: str) -> None:
    if p.memory.instances[target].states.get("isDirty"):
        basin = p.rinse(target)
        p.goto(basin)
        p.add("Pickup", target)
        p.holding = target
    machine = p.nearest(("CoffeeMachine",))
    p.put(target, machine)
    p.toggle(machine)


def _clear(p: _Program, target: str) -> None:
    p.free_hand()
    for child in p.memory.children(target):
        surface = p.nearest(p.domain.free_surfaces, frozenset({target}))
        p.put(child, surface)


PROCEDURES: dict[str, Callable[[_Program, str], None]] = {
    "isClean": _clean, "isFilledWithLiquid": _fill, "isEmptied": _empty, "isSliced": _slice, "isCooked": _cook,
    "simbotIsBoiled": _boil, "simbotIsFilledWithCoffee": _coffee, "isClear": _clear,
    "isPickedUp": lambda p, target: p.obtain(target),
}


class ProcedurePlanner:
    """The PaP plan source: the procedure of the subgoal's predicate, written for the current memory."""

    name = "pap"

    def __init__(self, domain: DomainSpec) -> None:
        self.domain = domain

    def plan(self, memory: WorldMemory, subgoal: Subgoal) -> PlanAttempt:
        start = time.perf_counter()
        program = _Program(self.domain, memory)
        predicate = self.domain.predicate_aliases.get(subgoal.predicate, subgoal.predicate)
        try:
            patient, predicate = self._resolve(program, subgoal, predicate)
            if predicate == "parentReceptacles":
                destination = subgoal.destination or ""
                receptacle = destination if instance_class(destination) else program.nearest(self.domain.ontology.members(destination))
                program.put(patient, receptacle)
            else:
                PROCEDURES[predicate](program, patient)
        except _Unseen as unseen:
            return PlanAttempt("solved", (PlanStep(self.domain.search_action, ("start", f"{unseen.class_name}_dummy")),),
                               time_s=time.perf_counter() - start)
        except _Sliced as sliced:
            return PlanAttempt("solved", tuple(sliced.program.steps), time_s=time.perf_counter() - start)
        except (_NoProcedure, KeyError) as error:
            return PlanAttempt("no_plan", message=f"no procedure for `{subgoal}` ({error})", time_s=time.perf_counter() - start)
        return PlanAttempt("solved", tuple(program.steps), time_s=time.perf_counter() - start)

    def _resolve(self, program: _Program, subgoal: Subgoal, predicate: str) -> tuple[str, str]:
        """The patient instance, and the procedure to run on it first when a special patient is not ready yet."""
        special = self.domain.special_patients.get(subgoal.patient)
        if special is None:
            classes = self.domain.ontology.members(subgoal.patient) if not instance_class(subgoal.patient) else ()
            return self._existing(program, subgoal, classes), predicate
        if len(special) > 1:
            raise _NoProcedure("a dish of several parts")
        part = special[0]
        ready = Subgoal(part.class_name, part.predicate or predicate)
        done = achieved_by(self.domain, program.memory.world_state(self.domain.name), ready) if part.predicate else frozenset()
        if predicate != "parentReceptacles" or not done:
            return self._existing(program, ready, (part.class_name,)), part.predicate or predicate
        return program.nearest((part.class_name,), frozenset(i for i in program.memory.instances if i not in done)), predicate

    def _existing(self, program: _Program, subgoal: Subgoal, classes: tuple[str, ...]) -> str:
        """The patient; a slice that does not exist yet is made by slicing its whole first."""
        try:
            return _patient(program, subgoal, classes)
        except _Unseen:
            whole = self.domain.whole_of(classes[0]) if classes else None
            if whole is None:
                raise
            target = program.nearest((whole.whole,))
            _slice(program, target)
            raise _Sliced(program) from None


class _Sliced(Exception):
    """The procedure's patient is a slice: the procedure ends with the Slice and is written again after it."""

    def __init__(self, program: _Program) -> None:
        super().__init__("slice first")
        self.program = program
