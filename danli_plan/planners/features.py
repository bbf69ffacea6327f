"""What a planner declares it reads (`Planner.supported_features()`), and the route danli picks from that.

In the spirit of unified-planning's `supported_kind`, but in danli's terms: a planner either reads the lifted
domain as it is (every ADL feature of a household domain), or reads danli's grounding, in which case danli
compiles away what the planner lacks (conditional effects, negative conditions, disjunctive goals, costs).
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum
from typing import Any


class Feature(Enum):
    """A problem feature a planner may or may not read."""

    LIFTED_ADL = "lifted ADL (types, quantifiers, forall/when effects)"
    CONDITIONAL_EFFECTS = "conditional effects"
    NEGATIVE_CONDITIONS = "negative conditions"
    DISJUNCTIVE_CONDITIONS = "disjunctive conditions"
    ACTION_COSTS = "action costs"


class RouteKind(Enum):
    SAS = "ground by danli, as SAS+ with conditional effects"
    """danli's own Fast Downward planners."""
    FD_TRANSLATOR = "lifted, grounded by Fast Downward's translator"
    LIFTED_UP = "lifted, compiled by unified-planning"
    GROUND = "ground by danli"


@dataclass(frozen=True)
class Route:
    """How a problem reaches a planner: the kind, and what danli compiles away on the way."""

    kind: RouteKind
    compiled: tuple[Feature, ...] = ()
    """Features danli compiles away (ground routes only); ACTION_COSTS here means the costs are dropped."""

    def describe(self) -> str:
        if self.kind is not RouteKind.GROUND:
            return self.kind.value
        done = [f"{f.value} {'dropped' if f is Feature.ACTION_COSTS else 'compiled'}" for f in self.compiled]
        return f"{self.kind.value}" + (f", {', '.join(done)} by danli" if done else ", nothing to compile")


GROUND_COMPILABLE = (Feature.CONDITIONAL_EFFECTS, Feature.NEGATIVE_CONDITIONS, Feature.ACTION_COSTS)
"""What the ground route compiles for a planner that lacks it (a disjunctive goal becomes goal actions for every
planner, and a disjunctive precondition is one ground action per disjunct already)."""


def ground_route(features: frozenset[Feature]) -> Route:
    """The ground route for a planner declaring `features`: danli compiles away every feature it lacks."""
    return Route(RouteKind.GROUND, tuple(f for f in GROUND_COMPILABLE if f not in features))


def features_of(planner: Any) -> frozenset[Feature] | None:
    """The planner's declaration, or None when it declares nothing (the method is optional: a custom planner
    that grounds for itself needs none)."""
    declare = getattr(planner, "supported_features", None)
    return frozenset(declare()) if callable(declare) else None


def route_of(planner: Any) -> Route | None:
    """The route the planner takes (its `route()`), or None when it does not say."""
    route = getattr(planner, "route", None)
    return route() if callable(route) else None
