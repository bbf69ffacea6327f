"""The agent's world representation: what it has seen of the scene, built from observations and from the
effects of its own actions, handed to the compiler as a WorldState.

A state set by one of the agent's own actions is certain (ToggleOn sets `isToggled`) and perception does
not overwrite it until a later action changes it; a state an action changed on a condition the agent only
believed (the slice in the microwave it switched on is cooked) is expected: believed until perception reports
the state with confidence. A perceived state is known to the agent once perception has reported it with
confidence BELIEVED (ASSURED for a state a goal depends on), and stays known while perception reports the same
value (a perception from frames is less sure of what stands near the agent's last action, grounding.states);
one that was never reported so surely is treated as unknown where a goal depends on it
(danli_plan.agent.unknown_states). Instances the agent excluded
(recovery) are left out of the world state the planner sees.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

from danli_plan.environment import Pose
from danli_plan.world import Agent, Instance, WorldState, horizontal_distance

HELD_Y = 0.9
BELIEVED = 0.9
"""Confidence at which a perceived state is known: it overrides what the agent expected its action to do, and a
goal condition it satisfies counts as met (from frames: one of an estimator right 90% of the time or more, else
frames that agree, grounding.states). A perception that gives no confidence (the simulator's lists) is sure of
every state it reports."""
ASSURED = 0.95
"""Confidence at which a perceived state a goal depends on is known (`knows(..., goal=True)`): what a subgoal is
counted achieved on, or a dish is served on without a rinse, rests on more than two frames that agree of an
estimator right 80% of the time (one wrong pair in 25); one frame of an estimator right 95% of the time is enough.
Conditions of effects (the faucet is on) need only BELIEVED."""


@dataclass
class WorldMemory:
    """The instance table the agent believes in, its pose and what it holds."""

    instances: dict[str, Instance] = field(default_factory=dict)
    pose: Pose = Pose(0.0, 0.0)
    holding: str | None = None
    certain: dict[tuple[str, str], bool] = field(default_factory=dict)
    excluded: set[str] = field(default_factory=set)
    expected: dict[tuple[str, str], bool] = field(default_factory=dict)
    seen_steps: dict[str, int] = field(default_factory=dict)
    """Instance id -> the step at which perception last reported it."""
    confirmed: dict[tuple[str, str], bool] = field(default_factory=dict)
    """(id, state) -> the value perception last reported with confidence BELIEVED."""
    assured: dict[tuple[str, str], bool] = field(default_factory=dict)
    """(id, state) -> the value perception last reported with confidence ASSURED."""
    doubted: dict[tuple[str, str], bool] = field(default_factory=dict)
    """(id, state) -> a perceived value an interaction's failure put in doubt (`doubt`)."""
    looked_into: set[str] = field(default_factory=set)
    """Containers a search opened or walked up to and looked into (danli_plan.agent.search)."""

    def observe(self, instance: Instance, step: int) -> None:
        """Merge what perception reports of an instance; certain states keep their value, expected ones keep
        theirs unless perception is confident of the state."""
        states = instance.states
        for state, confidence in instance.confidence.items():
            if confidence >= BELIEVED and state in states:
                self.confirmed[(instance.id, state)] = states[state]
                if confidence >= ASSURED:
                    self.assured[(instance.id, state)] = states[state]
                if self.doubted.get((instance.id, state), states[state]) != states[state]:
                    del self.doubted[(instance.id, state)]
        kept = {state: value for (ident, state), value in self.expected.items()
                if ident == instance.id and instance.confidence.get(state, 1.0 if state in states else 0.0) < BELIEVED}
        kept.update((state, value) for (ident, state), value in self.certain.items() if ident == instance.id)
        parents = () if self.holding == instance.id else instance.parents
        if kept or parents != instance.parents or not instance.observed:  # else the report is the record as it is
            instance = replace(instance, observed=True, states={**states, **kept}, parents=parents)
        self.instances[instance.id] = instance
        self.seen_steps[instance.id] = step

    def forget(self, ident: str) -> None:
        """The instance is not where the agent believed it: it is no longer in the table."""
        self.instances.pop(ident, None)
        for table in (self.certain, self.expected, self.confirmed, self.assured, self.doubted):
            for key in [k for k in table if k[0] == ident]:
                del table[key]
        self.looked_into.discard(ident)
        for other, instance in list(self.instances.items()):
            if ident in instance.parents:
                self.instances[other] = replace(instance, parents=tuple(p for p in instance.parents if p != ident))

    def knows(self, ident: str, state: str, goal: bool = False) -> bool:
        """Whether the agent knows the state: set or expected by its own action, or reported by perception without
        a confidence (the simulator's lists) or with the value it last reported with confidence BELIEVED (ASSURED
        for a state a `goal` depends on)."""
        if (ident, state) in self.certain or (ident, state) in self.expected:
            return True
        instance = self.instances.get(ident)
        if instance is None or state not in instance.states or (ident, state) in self.doubted:
            return False
        reported = self.assured if goal else self.confirmed
        return state not in instance.confidence or reported.get((ident, state)) == instance.states[state]

    def doubt(self, ident: str) -> None:
        """An interaction with the instance in hand failed: the states perception reported of it with a confidence
        may be what failed it (a bowl seen filled that has nothing to pour), so they are unknown, and closed-world
        false to the planner, until perception reports one confidently the other way or an action of the agent's
        sets it. States a perception reports without a confidence (the simulator's) are facts."""
        instance = self.instances.get(ident)
        if instance is None:
            return
        for state in instance.confidence:
            if state in instance.states and (ident, state) not in self.certain and (ident, state) not in self.expected:
                self.doubted[(ident, state)] = instance.states[state]
                self.confirmed.pop((ident, state), None)
                self.assured.pop((ident, state), None)

    def set_state(self, ident: str, state: str, value: bool) -> None:
        """An effect of the agent's own action: certain until another action changes it."""
        self._believe(ident, state, value, self.certain, self.expected)

    def expect(self, ident: str, state: str, value: bool) -> None:
        """An effect of the agent's own action on a condition it believed: held until perception is confident."""
        self._believe(ident, state, value, self.expected, self.certain)

    def _believe(self, ident: str, state: str, value: bool, kept: dict[tuple[str, str], bool],
                 dropped: dict[tuple[str, str], bool]) -> None:
        """Set the state of a known instance, recorded in `kept` (and no longer in `dropped`)."""
        instance = self.instances.get(ident)
        if instance is None:
            return
        kept[(ident, state)] = value
        dropped.pop((ident, state), None)
        self.doubted.pop((ident, state), None)
        self.instances[ident] = replace(instance, states={**instance.states, state: value})

    def touch(self, ident: str) -> None:
        """A new action on the instance: what earlier actions made certain about it may change now."""
        self.certain = {k: v for k, v in self.certain.items() if k[0] != ident}

    def picked_up(self, ident: str) -> None:
        self.holding = ident
        instance = self.instances.get(ident)
        if instance is not None:
            self.instances[ident] = replace(instance, parents=())

    def placed(self, ident: str, receptacle: str) -> None:
        self.holding = None
        instance = self.instances.get(ident)
        target = self.instances.get(receptacle)
        if instance is not None:
            centroid = target.centroid if target is not None else instance.centroid
            self.instances[ident] = replace(instance, parents=(receptacle,), centroid=centroid)

    def children(self, receptacle: str) -> list[str]:
        return [i.id for i in self.instances.values() if receptacle in i.parents]

    def of_class(self, classes: tuple[str, ...] | frozenset[str]) -> list[Instance]:
        return [i for i in self.instances.values() if i.class_name in classes and i.id not in self.excluded]

    def nearest(self, instances: list[Instance]) -> Instance:
        """The instance nearest the agent on the floor (those without a position last)."""
        here = (self.pose.x, HELD_Y, self.pose.z)
        return min(instances, key=lambda i: horizontal_distance(here, i.centroid) if i.centroid else math.inf)

    def world_state(self, domain: str = "teach", known_only: bool = False) -> WorldState:
        """The table as the compiler reads it; the held instance travels with the agent. With `known_only`, the
        states the agent does not know (`knows`) are left out (closed-world false), else only the doubted ones."""
        position = (self.pose.x, HELD_Y, self.pose.z)
        instances = []
        doubted: dict[str, set[str]] = {}
        for ident, state in self.doubted:
            doubted.setdefault(ident, set()).add(state)
        for instance in self.instances.values():
            if instance.id in self.excluded:
                continue
            if known_only:
                instance = replace(instance, states={k: v for k, v in instance.states.items() if self.knows(instance.id, k)})
            elif instance.id in doubted:
                instance = replace(instance, states={k: v for k, v in instance.states.items() if k not in doubted[instance.id]})
            parents = tuple(p for p in instance.parents if p in self.instances and p not in self.excluded)
            if instance.id == self.holding:
                instance = replace(instance, parents=(), centroid=position, states={**instance.states, "isPickedUp": True})
            elif instance.states.get("isPickedUp"):
                instance = replace(instance, states={**instance.states, "isPickedUp": False})
            instances.append(replace(instance, parents=parents) if parents != instance.parents else instance)
        holding = self.holding if self.holding in self.instances and self.holding not in self.excluded else None
        return WorldState(tuple(instances), Agent(position, float(self.pose.heading), holding), domain)
