"""Subgoals: `(Patient, Predicate, Destination)` as DANLI predicts them, parsed and checked against a domain.

A patient or destination names a class (`Mug`), a semantic class (`Tableware`), a special patient of the
domain (`Coffee`, `Sandwich`) or one instance (`SinkBasin_0`, as recovery uses it).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from danli_plan.domain import DomainSpec
from danli_plan.errors import SubgoalError, did_you_mean

_INSTANCE_ID = re.compile(r"^([A-Za-z][A-Za-z0-9]*)_[A-Za-z0-9_]+$")
_NONE = {"", "none", "null", "-"}


@dataclass(frozen=True)
class Subgoal:
    patient: str
    predicate: str
    destination: str | None = None

    def __str__(self) -> str:
        return " ".join(p for p in (self.patient, self.predicate, self.destination) if p)


def parse_subgoal(text: str) -> list[Subgoal]:
    """`Mug isClean`, `BreadSliced parentReceptacles Plate`, `(BreadSliced, parentReceptacles, Plate)`;
    a leading count (`2 BreadSliced isCooked`) repeats the subgoal. Names are checked by `check_subgoal`."""
    body = text.strip()
    if body.startswith("(") and body.endswith(")"):
        body = body[1:-1]
    words = [w for w in re.split(r"[\s,]+", body) if w]
    count = 1
    if words and words[0].isdigit():
        count = int(words.pop(0))
    if len(words) == 3 and words[2].lower() in _NONE:
        words = words[:2]
    if len(words) not in (2, 3) or count < 1:
        raise SubgoalError(f"subgoal `{text}`: expected `Patient predicate [Destination]` such as `Mug isClean` "
                           f"or `BreadSliced parentReceptacles Plate`, found {len(words)} word(s)")
    return [Subgoal(words[0], words[1], words[2] if len(words) == 3 else None)] * count


def check_subgoal(subgoal: Subgoal, domain: DomainSpec) -> Subgoal:
    """The subgoal with its predicate's canonical name (`isFilledWithCoffee` is an alias of
    `simbotIsFilledWithCoffee`); a SubgoalError unless every name is known and the destination fits."""
    where = f"subgoal `{subgoal}`"
    canonical = domain.predicate_aliases.get(subgoal.predicate, subgoal.predicate)
    subgoal = Subgoal(subgoal.patient, canonical, subgoal.destination)
    spec = domain.predicates.get(subgoal.predicate)
    if spec is None:
        known = [*domain.predicates, *domain.predicate_aliases]
        raise SubgoalError(f"{where}: unknown predicate `{subgoal.predicate}`; expected one of "
                           f"{', '.join(domain.predicates)}{did_you_mean(subgoal.predicate, known)}")
    _check_name(subgoal.patient, domain, where, "patient", special_allowed=True)
    if spec.destination and subgoal.destination is None:
        raise SubgoalError(f"{where}: `{subgoal.predicate}` needs a destination, e.g. `{subgoal.patient} {subgoal.predicate} CounterTop`")
    if not spec.destination and subgoal.destination is not None:
        raise SubgoalError(f"{where}: `{subgoal.predicate}` takes no destination, found `{subgoal.destination}`; "
                           f"write `{subgoal.patient} {subgoal.predicate}`")
    if subgoal.destination is not None:
        classes = _check_name(subgoal.destination, domain, where, "destination", special_allowed=False)
        if not any(domain.ontology.affords(c, "receptacle") for c in classes):
            raise SubgoalError(f"{where}: destination `{subgoal.destination}` is not a receptacle; nothing can be placed there")
    return subgoal


def _check_name(name: str, domain: DomainSpec, where: str, role: str, special_allowed: bool) -> tuple[str, ...]:
    ontology = domain.ontology
    if name in ontology.classes or name in ontology.semantic_classes:
        return ontology.members(name)
    if special_allowed and name in domain.special_patients:
        return (domain.special_patients[name][0].class_name,)
    match = _INSTANCE_ID.match(name)
    if match and match.group(1) in ontology.classes:
        return (match.group(1),)
    known = [*ontology.classes, *ontology.semantic_classes, *(domain.special_patients if special_allowed else ())]
    raise SubgoalError(f"{where}: unknown {role} `{name}`; expected a class, a semantic class"
                       f"{', a special patient' if special_allowed else ''} or an instance id{did_you_mean(name, known)}")


def instance_class(name: str) -> str | None:
    """The class of an instance id such as `SinkBasin_0`, or None when `name` is not an id."""
    match = _INSTANCE_ID.match(name)
    return match.group(1) if match else None
