"""The agent's body: sends primitive actions to the environment, counts them against TEACh's limits, feeds
each observation to perception, and records everything in the trace."""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from danli_plan.agent.memory import WorldMemory
from danli_plan.agent.perception import FramePerception, Perception
from danli_plan.environment import Action, Environment, Observation, StepResult


@dataclass(frozen=True)
class Limits:
    """TEACh's episode limits and DANLI's per-subgoal ones."""

    subgoal_steps: int = 200
    subgoal_failures: int = 5
    episode_steps: int = 1000
    episode_failures: int = 30


class LimitReached(Exception):
    """A step or failed-action limit was reached: the subgoal (or the episode) ends here."""

    def __init__(self, scope: str, what: str) -> None:
        super().__init__(f"{scope} limit reached: {what}")
        self.scope = scope


@dataclass
class Trace:
    """What happened, in order: subgoals, plans, actions, exceptions, decisions, outcomes; each listener is
    told of every event as it is added (an action's after the observation it brought was perceived)."""

    events: list[dict[str, Any]] = field(default_factory=list)
    listeners: list[Callable[[dict[str, Any]], None]] = field(default_factory=list)

    def add(self, kind: str, **data: Any) -> None:
        event = {"event": kind, **data}
        self.events.append(event)
        for listener in self.listeners:
            listener(event)


class Actor:
    """Acts in an environment for the agent; `act` is the only place an action is sent."""

    def __init__(self, env: Environment, perception: Perception, limits: Limits, trace: Trace) -> None:
        self.env, self.perception, self.limits, self.trace = env, perception, limits, trace
        self.memory = WorldMemory()
        self.steps = self.failures = 0
        self.subgoal_steps = self.subgoal_failures = 0
        self.observation: Observation | None = None
        self.exceptions: Counter[str] = Counter()

    def start(self) -> None:
        self.perceive(self.env.reset())
        self.trace.add("start", step=0)

    def perceive(self, observation: Observation) -> None:
        self.observation = observation
        self.perception.update(self.memory, observation, self.steps)

    def begin_subgoal(self) -> None:
        self.subgoal_steps = self.subgoal_failures = 0

    def check_limits(self) -> None:
        """LimitReached when no further action may be sent in this subgoal or episode."""
        if self.steps >= self.limits.episode_steps or self.failures >= self.limits.episode_failures:
            raise LimitReached("episode", f"{self.steps} steps, {self.failures} failed actions")
        if self.subgoal_steps >= self.limits.subgoal_steps or self.subgoal_failures >= self.limits.subgoal_failures:
            raise LimitReached("subgoal", f"{self.subgoal_steps} steps, {self.subgoal_failures} failed actions")

    def act(self, action: Action, about: str | None = None) -> StepResult:
        """Send one action (`about` names the instance a click means, for the trace); LimitReached when a
        limit would be passed (the action is then not sent)."""
        self.check_limits()
        result = self.env.step(action)
        self.steps += 1
        self.subgoal_steps += 1
        if not result.success:
            self.failures += 1
            self.subgoal_failures += 1
        if isinstance(self.perception, FramePerception):
            self.perception.acted(action, result, about)  # before the frame: what it picked up is not lost
        self.perceive(result.observation)
        self.trace.add("action", step=self.steps, action=action.name, target=action.instance or about,
                       point=list(action.point) if action.point else None, success=result.success, reason=result.reason)
        return result

    def stop(self) -> None:
        """Stop ends the episode; it counts as an action (TEACh counts it in the path length)."""
        self.env.step(Action("Stop"))
        self.steps += 1
        self.trace.add("action", step=self.steps, action="Stop", target=None, point=None, success=True, reason=None)
