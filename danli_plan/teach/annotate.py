"""DANLI subgoals of an EDH instance, derived from the state changes it records.

Future subgoals come from `state_changes` (what the rest of the session changes), completed ones from
`init_state_diff` (what the history changed since the game began), counting only the objects the driver's
history touches (interacts with, carries, or cut them from a whole it sliced). Each changed property of an object gives
at most one subgoal:

| change | subgoal |
|---|---|
| a whole object sliced (`isSliced`, or its slices appear with `objectType`) | `(Tomato, isSliced)` once per whole |
| `isDirty` false | `(Plate, isClean)` |
| `isFilledWithLiquid` false | `(Mug, isEmptied)` |
| `isFilledWithLiquid` / `simbotIsFilledWithWater` true | `(HousePlant, isFilledWithLiquid)`, unless it holds coffee |
| `simbotIsFilledWithCoffee` true | `(Mug, simbotIsFilledWithCoffee)` |
| `isCooked` / `simbotIsCooked` true | `(PotatoSliced, isCooked)`, unless boiled |
| `simbotIsBoiled` true | `(Potato, simbotIsBoiled)` |
| `simbotLastParentReceptacle` = R | `(TomatoSliced, parentReceptacles, Plate)` with R's class (a sink's basin for a sink, which TEACh counts alike) |
| `simbotLastParentReceptacle` null and picked up | `(Knife, isPickedUp)` |

A slice's new parent counts only when the actions pick the slice up: slices inherit the whole's
TEACh properties when it is cut, so a tomato cut on the counter gives slices whose last parent is the counter.
Other changes (`isToggled`, `isOpen`, getting dirty, ...) have no DANLI predicate and are reported as skipped.
Order: placing a whole that is then sliced, slicing, then cleaning and emptying, then filling, coffee, cooking and boiling, then placements
(a receptacle that is itself moved before what goes into it), then what is held at the end; within a step,
objects in the order the driver first touches them in the actions (history or future), then the others.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from danli_plan.domain import DomainSpec
from danli_plan.errors import SubgoalError
from danli_plan.subgoal import Subgoal, check_subgoal
from danli_plan.teach.edh import ActionRecord, EdhInstance, is_true, parse_object_id
from danli_plan.teach.goals import BASINS

PREDICATE_RANK: dict[str, float] = {"isSliced": 0, "isClean": 1, "isEmptied": 1, "isFilledWithLiquid": 2, "simbotIsFilledWithCoffee": 2,
         "isCooked": 2, "simbotIsBoiled": 2, "parentReceptacles": 3, "isPickedUp": 4}
_NO_PREDICATE = {"isToggled": "switching on or off", "isOpen": "opening or closing", "isBroken": "breaking",
                 "isUsedUp": "using up"}


@dataclass(frozen=True)
class Annotation:
    """Completed and future subgoals in order, and the changes that gave no subgoal (with the reason)."""

    completed: tuple[Subgoal, ...]
    future: tuple[Subgoal, ...]
    skipped: tuple[str, ...] = ()

    def to_dict(self) -> dict[str, list[list[str | None]]]:
        """The `danli_subgoals` layout: triples [patient, predicate, destination | null]."""
        return {"completed": [triple(s) for s in self.completed], "future": [triple(s) for s in self.future]}


def triple(subgoal: Subgoal) -> list[str | None]:
    return [subgoal.patient, subgoal.predicate, subgoal.destination]


def annotate_edh(edh: EdhInstance, domain: DomainSpec) -> Annotation:
    """Completed subgoals from the history's changes, future ones from `state_changes`."""
    completed, _ = subgoals_from_changes(edh.objects, edh.classes, edh.history, domain, only_touched=True)
    held = next((oid for oid, r in edh.objects.items() if is_true(r.get("isPickedUp"))), None)
    changes = {**_wholes_placed(edh.state_changes, edh.future), **edh.state_changes}
    future, skipped = subgoals_from_changes(changes, edh.classes, edh.future, domain, held)
    return Annotation(tuple(completed), tuple(future), tuple(skipped))


def _wholes_placed(changes: Mapping[str, Mapping[str, Any]], actions: Sequence[ActionRecord]) -> dict[str, dict[str, Any]]:
    """The placement of a whole that the actions pick up and that is then sliced, read from its new slices
    (TEACh gives them the whole's last parent and drops the whole from `state_changes`)."""
    picked = {a.oid for a in actions if a.name == "Pickup"}
    placed: dict[str, dict[str, Any]] = {}
    for oid, props in changes.items():
        parsed = parse_object_id(oid)
        parent = props.get("simbotLastParentReceptacle")
        if (parsed is not None and parsed.is_part and "objectType" in props and isinstance(parent, str)
                and parsed.base in picked and parsed.base not in changes):
            placed.setdefault(parsed.base, {"simbotLastParentReceptacle": parent})
    return placed


def subgoals_from_changes(changes: Mapping[str, Mapping[str, Any]], classes: Mapping[str, str],
                          actions: Sequence[ActionRecord], domain: DomainSpec,
                          held: str | None = None, only_touched: bool = False) -> tuple[list[Subgoal], list[str]]:
    """Ordered subgoals for the changed properties of objects (objectId -> {property: new value}), given the
    driver's actions over the same span and the object held when it begins. With `only_touched`, only objects
    the actions touch (or the wholes they were cut from) count."""
    touched = _first_touch(actions, held)
    picked = {a.oid for a in actions if a.name == "Pickup"} | ({held} if held else set())
    found: list[tuple[float, int, int, Subgoal]] = []
    skipped: list[str] = []
    sliced: set[str] = set()
    placed_into = {v for c in changes.values() for v in [c.get("simbotLastParentReceptacle")] if isinstance(v, str)}
    wholes_sliced = {p.base for oid, c in changes.items() for p in [parse_object_id(oid)] if p and p.is_part and "objectType" in c}
    wholes_sliced.update(oid for oid, c in changes.items() if is_true(c.get("isSliced")))
    for order, (oid, props) in enumerate(changes.items()):
        parsed = parse_object_id(oid)
        if parsed is None:
            continue
        class_name = classes.get(oid, parsed.class_name)
        if only_touched and oid not in touched and parsed.base not in touched:
            continue
        for subgoal, why in _object_subgoals(oid, class_name, props, parsed.base if parsed.is_part else None, sliced, domain):
            if subgoal is None:
                skipped.append(f"{oid}: {why}")
                continue
            try:
                subgoal = check_subgoal(subgoal, domain)
            except SubgoalError as error:
                skipped.append(f"{oid}: {error}")
                continue
            rank = PREDICATE_RANK[subgoal.predicate]
            if subgoal.predicate == "parentReceptacles":
                rank = -1.0 if oid in wholes_sliced else rank + (0.0 if oid in placed_into else 0.5)
            if subgoal.predicate == "parentReceptacles" and parsed.is_part and touched and oid not in picked:
                skipped.append(f"{oid}: placement inherited from the whole it was sliced from (the slice is never picked up)")
                continue
            key_oid = parsed.base if subgoal.predicate == "isSliced" else oid
            found.append((rank, touched.get(key_oid, touched.get(parsed.base, len(actions) + order)), order, subgoal))
    found.sort(key=lambda f: (f[0], f[1], f[2]))
    return [f[3] for f in found], skipped


def _object_subgoals(oid: str, class_name: str, props: Mapping[str, Any], whole: str | None, sliced: set[str],
                     domain: DomainSpec) -> list[tuple[Subgoal | None, str]]:
    """The subgoals one object's changes give, and a reason for each change that gives none."""
    result: list[tuple[Subgoal | None, str]] = []
    slice_spec = domain.whole_of(class_name)
    if whole is not None and slice_spec is not None and "objectType" in props and whole not in sliced:
        sliced.add(whole)
        result.append((Subgoal(slice_spec.whole, "isSliced"), ""))
    if is_true(props.get("isSliced")) and oid not in sliced:
        sliced.add(oid)
        result.append((Subgoal(class_name, "isSliced"), ""))
    if props.get("isDirty") is False:
        result.append((Subgoal(class_name, "isClean"), ""))
    coffee = is_true(props.get("simbotIsFilledWithCoffee"))
    if props.get("isFilledWithLiquid") is False:
        result.append((Subgoal(class_name, "isEmptied"), ""))
    elif not coffee and (is_true(props.get("isFilledWithLiquid")) or is_true(props.get("simbotIsFilledWithWater"))):
        result.append((Subgoal(class_name, "isFilledWithLiquid"), ""))
    if coffee:
        result.append((Subgoal(class_name, "simbotIsFilledWithCoffee"), ""))
    if is_true(props.get("simbotIsBoiled")):
        result.append((Subgoal(class_name, "simbotIsBoiled"), ""))
    elif is_true(props.get("isCooked")) or is_true(props.get("simbotIsCooked")):
        result.append((Subgoal(class_name, "isCooked"), ""))
    if "simbotLastParentReceptacle" in props:
        parent = props["simbotLastParentReceptacle"]
        parsed = parse_object_id(parent) if isinstance(parent, str) else None
        if parent is None:
            if is_true(props.get("isPickedUp")) or is_true(props.get("simbotPickedUp")):
                result.append((Subgoal(class_name, "isPickedUp"), ""))
        elif parent == oid:
            result.append((None, "simbotLastParentReceptacle names the object itself; no placement subgoal"))
        elif parsed is None:
            result.append((None, f"simbotLastParentReceptacle `{parent}` is not an objectId"))
        else:
            result.append((Subgoal(class_name, "parentReceptacles", BASINS.get(parsed.class_name, parsed.class_name)), ""))
    for prop, words in _NO_PREDICATE.items():
        if prop in props:
            result.append((None, f"{prop} -> {props[prop]}: DANLI has no subgoal predicate for {words}"))
    if props.get("isDirty") is True:
        result.append((None, "isDirty -> true: getting dirty is not a subgoal"))
    return result


def _first_touch(actions: Sequence[ActionRecord], held: str | None) -> dict[str, int]:
    """objectId -> index of the first action that touches it (interacts with it, or places it while held)."""
    first: dict[str, int] = {}
    for n, action in enumerate(actions):
        if action.oid is None:
            continue
        first.setdefault(action.oid, n)
        if action.name == "Pickup":
            held = action.oid
        elif action.name == "Place" and held is not None:
            first.setdefault(held, n)
            held = None
    return first
