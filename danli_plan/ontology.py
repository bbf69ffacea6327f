"""The object world of a domain: classes, their affordances, semantic classes and receptacle compatibility."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from danli_plan.errors import OntologyError, did_you_mean
from danli_plan.files import read_json

SCHEMA_VERSION = 1


@dataclass(frozen=True)
class ObjectClass:
    """An interactive (or structural) class such as `Mug`: what it affords and where it may be placed."""

    name: str
    affordances: frozenset[str]
    receptacles: frozenset[str]
    semantic_classes: tuple[str, ...]
    words: str
    structural: bool = False


@dataclass(frozen=True)
class Placement:
    """How receptacles hold things and which fixed objects stand where (the ontology's `placement`)."""

    holds_inside: frozenset[str] = frozenset()
    """Receptacle classes whose contents rest inside their box (a cabinet, a pot)."""
    holds_on_top: frozenset[str] = frozenset()
    """Receptacle classes whose contents stand on top (a counter, a plate)."""
    holds_hanging: frozenset[str] = frozenset()
    """Receptacle classes things hang from (a towel holder)."""
    described_on: frozenset[str] = frozenset()
    """Receptacle classes a dialog says things are "on" (others "in")."""
    mounts: frozenset[tuple[str, str]] = frozenset()
    """(class, receptacle class) pairs where an object that cannot be picked up stands."""
    set_into: frozenset[tuple[str, str]] = frozenset()
    """(fixture, fixture) pairs whose boxes may intersect: the first is set into the second."""
    homes: Mapping[str, tuple[str, ...]] = field(default_factory=dict)
    """Class -> the receptacle classes the scene generator puts it in, in order of preference."""

    def preposition(self, receptacle: str) -> str:
        """How a dialog says a thing is at a receptacle class: "on" (`described_on`) or "in"."""
        return "on" if receptacle in self.described_on else "in"


@dataclass(frozen=True)
class Ontology:
    """Read from a domain's `ontology.json`; answers class questions for validation and the compiler."""

    classes: dict[str, ObjectClass]
    semantic_classes: dict[str, tuple[str, ...]]
    states: dict[str, str]
    affordances: tuple[str, ...]
    placement: Placement = Placement()
    state_affordances: dict[str, str] = field(default_factory=dict)
    """State -> the affordance a class needs for the state to be meaningful."""
    listed_states: tuple[str, ...] = ()
    """The states an instance lists, false unless set, when its class affords them."""

    def default_states(self, class_name: str) -> dict[str, bool]:
        """The listed states the class affords, all false (in `listed_states` order)."""
        affordances = self.classes[class_name].affordances
        return {state: False for state in self.listed_states if self.state_affordances[state] in affordances}

    def has_class(self, name: str) -> bool:
        return name in self.classes

    def affords(self, class_name: str, affordance: str) -> bool:
        return affordance in self.classes[class_name].affordances

    def members(self, name: str) -> tuple[str, ...]:
        """The concrete classes a name stands for: itself for a class, its members for a semantic class."""
        if name in self.classes:
            return (name,)
        return self.semantic_classes[name]


def load_ontology(path: Path) -> Ontology:
    """Read and check an ontology file; a malformed one is an OntologyError naming the field."""
    data = _read_json(path)
    version = data.get("schema_version")
    if version != SCHEMA_VERSION:
        raise OntologyError(f"{path}: schema_version: expected {SCHEMA_VERSION}, found {version!r}")
    classes: dict[str, ObjectClass] = {}
    for name, entry in _field(data, "classes", dict, path).items():
        classes[name] = ObjectClass(
            name=name,
            affordances=frozenset(entry.get("affordances", [])),
            receptacles=frozenset(entry.get("receptacles", [])),
            semantic_classes=tuple(entry.get("semantic_classes", [])),
            words=entry.get("words", name.lower()),
        )
    for name, entry in data.get("structural_classes", {}).items():
        classes[name] = ObjectClass(name, frozenset(), frozenset(), (), entry.get("words", name.lower()), structural=True)
    semantic = {name: tuple(members) for name, members in data.get("semantic_classes", {}).items()}
    for name, cls in classes.items():
        for receptacle in cls.receptacles:
            if receptacle not in classes:
                raise OntologyError(f"{path}: classes.{name}.receptacles: unknown class `{receptacle}`{did_you_mean(receptacle, classes)}")
    for group, members in semantic.items():
        for member in members:
            if member not in classes:
                raise OntologyError(f"{path}: semantic_classes.{group}: unknown class `{member}`{did_you_mean(member, classes)}")
    placement = _placement(data.get("placement", {}), classes, path)
    affordances = tuple(data.get("affordances", []))
    state_affordances = dict(data.get("state_affordances", {}))
    for state, affordance in state_affordances.items():
        if affordance not in affordances:
            raise OntologyError(f"{path}: state_affordances.{state}: unknown affordance `{affordance}`"
                                f"{did_you_mean(str(affordance), affordances)}")
    listed = tuple(data.get("listed_states", []))
    for state in listed:
        if state not in state_affordances:
            raise OntologyError(f"{path}: listed_states: `{state}` has no entry in state_affordances")
    return Ontology(classes, semantic, dict(data.get("states", {})), affordances, placement, state_affordances, listed)


def _placement(data: Any, classes: dict[str, ObjectClass], path: Path) -> Placement:
    if not isinstance(data, dict):
        raise OntologyError(f"{path}: placement: expected an object, found {type(data).__name__}")

    def known(where: str, names: Any) -> frozenset[str]:
        if not isinstance(names, list):
            raise OntologyError(f"{path}: placement.{where}: expected a list of class names, found {names!r}")
        for name in names:
            if name not in classes:
                raise OntologyError(f"{path}: placement.{where}: unknown class `{name}`{did_you_mean(str(name), classes)}")
        return frozenset(names)

    def table(where: str) -> dict[str, tuple[str, ...]]:
        found = data.get(where, {})
        if not isinstance(found, dict):
            raise OntologyError(f"{path}: placement.{where}: expected an object of class -> classes, found {found!r}")
        known(where, list(found))
        result: dict[str, tuple[str, ...]] = {}
        for cls, others in found.items():
            known(f"{where}.{cls}", others)
            result[cls] = tuple(others)
        return result

    def pairs(where: str) -> frozenset[tuple[str, str]]:
        return frozenset((cls, other) for cls, others in table(where).items() for other in others)

    holds = data.get("holds", {})
    if not isinstance(holds, dict):
        raise OntologyError(f"{path}: placement.holds: expected an object with inside, on_top, hanging, found {holds!r}")
    return Placement(known("holds.inside", holds.get("inside", [])), known("holds.on_top", holds.get("on_top", [])),
                     known("holds.hanging", holds.get("hanging", [])), known("described_on", data.get("described_on", [])),
                     pairs("mounts"), pairs("set_into"), table("homes"))


def _read_json(path: Path) -> dict[str, Any]:
    data = read_json(path, OntologyError, "ontology", "a domain folder needs this file")
    if not isinstance(data, dict):
        raise OntologyError(f"{path}: expected a JSON object at the top level, found {type(data).__name__}")
    return data


def _field(data: dict[str, Any], key: str, kind: type, path: Path) -> Any:
    if key not in data:
        raise OntologyError(f"{path}: missing field `{key}`")
    if not isinstance(data[key], kind):
        raise OntologyError(f"{path}: {key}: expected {kind.__name__}, found {type(data[key]).__name__}")
    return data[key]
