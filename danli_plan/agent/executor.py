"""DANLI's Algorithm 1: for each subgoal, plan on the agent's world representation, execute the plan step by
step (each high-level step becomes primitive actions), update the representation from every observation,
detect exceptions before and after each action, and handle them with the recovery trees or by replanning.

A subgoal that cannot be achieved is logged with its reason and the agent goes on with the next one; the
episode ends with Stop, or earlier at TEACh's step and failed-action limits.

(Over 500 lines: the loop, its exception handling and its recovery share one executor's state, the memory, the
trace, the coreference and the carried joint plan; split apart they would pass all of it around.)
"""

from __future__ import annotations

import logging
import random
from collections import Counter
from dataclasses import dataclass, field, replace
from typing import Any, Protocol

from danli_plan.agent.action_effects import KnownEffects, known_effects
from danli_plan.agent.actor import Actor, LimitReached, Limits, Trace
from danli_plan.agent.alternatives import serving
from danli_plan.agent.coreference import Coreference
from danli_plan.agent.joint_planning import JointConfig, JointPlan, claimed, joint_horizon, try_joint
from danli_plan.agent.landmarks import Landmarks
from danli_plan.agent.memory import WorldMemory
from danli_plan.agent.motion import Motion
from danli_plan.agent.perception import ClassEvidence, FramePerception, Perception
from danli_plan.agent.plan_source import PlanAttempt, PlanSource
from danli_plan.agent.recovery import Decision, ErrorContext, decide
from danli_plan.agent.search import explore, search
from danli_plan.agent.shared_destinations import Shared
from danli_plan.agent.standing_effects import expect_standing
from danli_plan.agent.subgoal_status import achieved_by
from danli_plan.agent.unknown_states import Assumed, assumed, contradicted, planning_world, settled
from danli_plan.agent.verify import COMMITMENTS, changed_class, doubts, look_at_look_alikes, reclassed, take_fresh_frames
from danli_plan.domain import DomainSpec
from danli_plan.environment import Environment
from danli_plan.plan import PlanStep
from danli_plan.plan_actions import interaction
from danli_plan.subgoal import Subgoal, instance_class
from danli_plan.world import WorldState

log = logging.getLogger(__name__)

MAX_PLANS = 12
"""Plans made for one subgoal at most (new information from a search or a slice counts too)."""
EXPLORATIONS = 3
"""With frames, explorations toward different far instances when no plan can be made for a subgoal of the task,
before that counts as a replan."""

FAILURE_CATEGORIES = ("subgoal prediction", "no plan", "object not found", "interaction failure", "grounding", "other")
"""The failure reasons of DANLI's error analysis, in its order."""
CATEGORY_OF_ERROR = {"no_plan": "no plan", "planner_error": "no plan", "not_found": "object not found",
                     "target_missing": "object not found", "no_effect": "interaction failure",
                     "hand_full": "interaction failure", "receptacle_occupied": "interaction failure",
                     "target_closed": "interaction failure", "collision": "other", "unverified": "other", "limits": "other"}


@dataclass(frozen=True)
class AgentConfig:
    """What the agent does differently in the ablations: replanning, all or only the last subgoal, and joint or
    per-subgoal planning."""

    replan: bool = True
    last_subgoal_only: bool = False
    joint: JointConfig = JointConfig()
    limits: Limits = Limits()
    seed: int = 0


@dataclass
class SubgoalOutcome:
    subgoal: Subgoal
    achieved: bool
    reason: str = ""
    category: str = ""
    plans: int = 0
    instances: frozenset[str] = frozenset()
    bound: Subgoal | None = None
    """The subgoal as executed, with instances bound by coreference."""

    def to_dict(self) -> dict[str, Any]:
        return {"subgoal": str(self.subgoal), "executed": str(self.bound or self.subgoal), "achieved": self.achieved,
                "reason": self.reason, "category": self.category, "plans": self.plans, "instances": sorted(self.instances)}


@dataclass
class EpisodeRun:
    """The agent's side of an episode: outcomes per subgoal, action counts, exceptions met and handled."""

    outcomes: list[SubgoalOutcome]
    steps: int
    failed_actions: int
    exceptions: Counter[str]
    handled: Counter[str]
    trace: Trace
    memory_world: WorldState | None = None
    """What the agent believed at the end (compared with the truth for the grounding failure category)."""
    ended_by: str = "stop"
    perception: Any = None
    """The perception the agent used (for figures of the perception itself)."""


class Observer(Protocol):
    """Watches a run as it happens (the viewer's recorder, danli_plan.viewer): told of every trace event with
    the executor, whose actor holds the memory, the latest observation and the environment at that moment."""

    def notice(self, event: dict[str, Any], executor: Executor) -> None: ...


class _Interrupt(Exception):
    """An exception met while executing a step: its context goes down a recovery tree."""

    def __init__(self, context: ErrorContext, detail: str) -> None:
        super().__init__(detail)
        self.context, self.detail = context, detail


class _NewInformation(Exception):
    """A search or a slice revealed instances the plan only assumed: plan again (or bind them, without replanning)."""

    def __init__(self, bindings: dict[str, str], found: bool = False) -> None:
        super().__init__("new information")
        self.bindings = bindings
        self.found = found
        """Whether a search found them (a slice's pieces are the agent's own doing)."""


@dataclass
class _SubgoalState:
    """What recovery needs to know about the attempts at one subgoal."""

    subgoal: Subgoal
    replans: Counter[str] = field(default_factory=Counter)
    failures: Counter[tuple[str, str]] = field(default_factory=Counter)
    target_replans: Counter[tuple[str, str]] = field(default_factory=Counter)
    collisions: Counter[str] = field(default_factory=Counter)
    cleared: set[str] = field(default_factory=set)
    exceptions: Counter[str] = field(default_factory=Counter)
    explored: set[str] = field(default_factory=set)
    """The instances explored toward when no plan could be made (with frames)."""
    verified: set[str] = field(default_factory=set)
    """The instances the agent took fresh frames of before acting on them (with class evidence: verify.py)."""
    unseen: set[str] = field(default_factory=set)
    """The targets no viewpoint showed for an interaction in this subgoal (Executor.unseen counts them per subgoal)."""
    joint: bool = True
    """Whether the next plan may be a joint one: not after an exception, which per-subgoal recovery handles."""


class Executor:
    """Runs subgoals in an environment with a plan source, a perception and a motion layer."""

    def __init__(self, env: Environment, domain: DomainSpec, planner: PlanSource, perception: Perception, motion: Motion,
                 config: AgentConfig = AgentConfig(), landmarks: Landmarks | None = None, observer: Observer | None = None,
                 shared: Shared | None = None) -> None:
        self.domain, self.planner, self.motion, self.config = domain, planner, motion, config
        self.trace = Trace()
        if observer is not None:
            self.trace.listeners.append(lambda event: observer.notice(event, self))
        self.actor = Actor(env, perception, config.limits, self.trace)
        self.landmarks: Landmarks = landmarks or {}
        self.rng = random.Random(config.seed)
        self.single_slot = domain.classes_of("single_slot")
        self.handled: Counter[str] = Counter()
        self.coreference = Coreference(domain, shared or {})
        self.plan_known: dict[str, dict[str, bool]] = {}
        """Id -> its states when the current plan was made: a search looks for a new instance or new states."""
        self.carry: JointPlan | None = None
        """What the last joint plan left for the next subgoal."""
        self.plan_assumed: Assumed = frozenset()
        """The unknown states the current plan took against its goal: a frame that shows one the other way replans."""
        self.alike = perception.look_alike_classes() if isinstance(perception, ClassEvidence) else None
        """Class -> its look-alike classes, for a perception whose classes are evidence (verify.py); None: no verifying."""
        self.moved: set[str] = set()
        """The instances the agent picked up, put down or sliced into being: what satisfies a placement without them is
        not its doing."""
        self.unseen: Counter[str] = Counter()
        """Per target, the subgoals in which no viewpoint showed it for an interaction: one the search finds again in a
        later subgoal (the grounding keeps a mug low in a cabinet that it sees from afar only) is given up at once."""
        self.spare: tuple[Subgoal, frozenset[str]] | None = None
        """The last subgoal achieved and the instances its actions achieved beyond the one it claims (the running faucet
        rinsed the cup already in the sink too; a slice cut on the plate put every slice there): the same subgoal next
        ("clean all the cups") is achieved by them."""

    def run(self, subgoals: tuple[Subgoal, ...], completed: tuple[Subgoal, ...] = (), touched: tuple[str, ...] = (),
            start: WorldState | None = None) -> EpisodeRun:
        """Execute the subgoals in order and Stop; `completed` subgoals and the instances the driver `touched`
        in the action history seed the coreference. `start`: the environment's world at the start, through which
        a perception with ids of its own (frames) has the touched ids matched to its instances."""
        frames = isinstance(self.actor.perception, FramePerception)
        at = {i.id: i for i in start.instances} if frames and start is not None else None
        self.coreference.seed(completed, touched, at)
        todo = subgoals[-1:] if self.config.last_subgoal_only else subgoals
        outcomes: list[SubgoalOutcome] = []
        ended_by = "stop"
        try:
            self.actor.start()
            self.motion.look_around(self.actor)
            for index, subgoal in enumerate(todo):
                upcoming = todo[index + 1:]
                self._prepare(subgoal, upcoming)
                bound = self.coreference.bind(subgoal, self.actor.memory, lambda s: bool(self._holds(s, frozenset(), believed=True)))
                if bound != subgoal:
                    self.trace.add("bound", subgoal=str(subgoal), bound=str(bound))
                outcome = self.achieve(bound, upcoming=upcoming, predicted=subgoal)
                if not outcome.achieved and bound != subgoal:  # the instances meant did not work out: any will do
                    self.trace.add("unbound", subgoal=str(subgoal), reason=outcome.reason)
                    bound = self.coreference.loose(subgoal)
                    outcome = self.achieve(bound, upcoming=upcoming, predicted=subgoal)
                outcome.subgoal, outcome.bound = subgoal, bound
                self.spare = (subgoal, outcome.instances - claimed(bound, outcome.instances)) if outcome.achieved else None
                if outcome.achieved:
                    self.coreference.record(subgoal, outcome.instances, self.actor.memory)
                outcomes.append(outcome)
        except LimitReached as limit:
            ended_by = str(limit)
            self.trace.add("limit", scope=limit.scope, message=str(limit))
            for subgoal in todo[len(outcomes):]:
                outcomes.append(SubgoalOutcome(subgoal, False, str(limit), "other"))
        if ended_by == "stop":
            self.actor.stop()
        return EpisodeRun(outcomes, self.actor.steps, self.actor.failures, self.actor.exceptions, self.handled,
                          self.trace, self.actor.memory.world_state(self.domain.name), ended_by, self.actor.perception)

    def _prepare(self, subgoal: Subgoal, upcoming: tuple[Subgoal, ...]) -> None:
        """Gets an instance of a placement's patient into the state a later placement needs of it (a clean plate
        carried to the table for the salad), unless the agent knows one in it; coreference then binds to it."""
        need = self.coreference.needed_state(subgoal, upcoming)
        if need is None or self.coreference.ready(need, self.actor.memory):
            return
        self.trace.add("prepare", subgoal=str(subgoal), needs=str(need))
        outcome = self.achieve(need, nested=True)
        if outcome.achieved:
            self.coreference.record(need, outcome.instances, self.actor.memory)

    def achieve(self, subgoal: Subgoal, nested: bool = False, upcoming: tuple[Subgoal, ...] = (),
                predicted: Subgoal | None = None) -> SubgoalOutcome:
        """Plan and execute one subgoal until it is achieved or given up (the outcome says why). With the
        `upcoming` subgoals, plan them together when the joint problem plans within the budget, and carry what
        the plan leaves over to the next subgoal; `predicted` is the subgoal before coreference bound it."""
        self.trace.add("subgoal", subgoal=str(subgoal), nested=nested)
        key = predicted or subgoal
        carry = None
        if not nested:
            self.actor.begin_subgoal()
            carry, self.carry = self.carry, None
        joint = carry if carry is not None and carry.continues(key) else None
        state = _SubgoalState(subgoal, joint=not nested)
        expect_standing(self.actor.memory, self.domain)
        before = joint.baseline() if joint else self._before(subgoal)
        unknown = assumed(self.domain, self.actor.memory, (subgoal,))
        outcome = SubgoalOutcome(subgoal, False)
        planned: list[PlanStep] = []
        pending: list[PlanStep] = list(joint.steps) if joint and joint.planned and key == subgoal else []
        if subgoal.predicate == "isPickedUp" and self.actor.memory.holding in before:
            return self._succeed(outcome, state, frozenset({self.actor.memory.holding}), joint, pending)  # one hand: holding one is done
        if joint is not None and (done := self._holds(subgoal, before)):
            return self._succeed(outcome, state, done, joint, pending)
        if joint is None and not nested and (done := self._spare(key, subgoal, before)):
            self.trace.add("spare", subgoal=str(subgoal), instances=sorted(done), detail="an earlier subgoal's actions achieved it already")
            return self._succeed(outcome, state, done)
        try:
            while outcome.plans < MAX_PLANS:
                self.actor.check_limits()
                if not pending:
                    if isinstance(self.actor.perception, FramePerception):
                        self.actor.perception.refresh()  # a plan is a decision: on the latest frame, grounded or not
                    if standing := expect_standing(self.actor.memory, self.domain):  # what lies there so is not the agent's doing
                        before |= self._holds(subgoal, before) & {ident for ident, _ in standing}
                    self.plan_known = {i: dict(v.states) for i, v in self.actor.memory.instances.items()}
                    attempt, together = self._plan(subgoal, upcoming if state.joint else (), joint)
                    self.plan_assumed = assumed(self.domain, self.actor.memory, together or (subgoal,))
                    if together and (joint is None or joint.subgoals[1:] != upcoming):
                        joint = self._context(key, before, upcoming)
                    if joint is not None:
                        joint = joint.planning(len(together))
                    outcome.plans += 1
                    self.trace.add("plan", subgoal=str(subgoal), status=attempt.status, steps=[str(s) for s in attempt.steps],
                                   message=attempt.message, time_s=round(attempt.time_s, 4), joint=bool(together))
                    if not attempt.solved:
                        decision = self._decide(state, ErrorContext(attempt.status, replans=state.replans[attempt.status]), attempt.message)
                        if decision.strategy == "give_up":
                            return self._give_up(outcome, state, decision.reason, attempt.status)
                        if (attempt.status == "no_plan" and isinstance(self.actor.perception, FramePerception)
                                and not self._lost(subgoal)):
                            # what the plan lacks may be out of view (a faucet too small to detect from across the
                            # room): explore elsewhere each time, and only then count the replan (once for a nested
                            # subgoal: clearing a receptacle of what cannot be taken out explores in vain)
                            goal = explore(self.actor, self.motion, self.rng, state.explored)
                            if goal is not None:
                                state.explored.add(goal)
                            if goal is not None and len(state.explored) < (1 if nested else EXPLORATIONS):
                                continue
                        state.replans[attempt.status] += 1
                        continue
                    pending = list(attempt.steps)
                    planned = list(attempt.steps)
                try:
                    while pending:
                        step = pending[0]
                        self._execute(step, state)
                        if len(pending) > 1 and (wrong := contradicted(self.actor.memory, self.plan_assumed)):
                            self.trace.add("assumption", instances=sorted(wrong), detail="a state the plan assumed is seen the other way")
                            raise _NewInformation({})
                        held, unknown = self._still_held(subgoal, before, unknown)
                        seen = (held - before) & _arguments(pending[1:]) if len(pending) > 1 else frozenset()
                        before = held
                        if seen:
                            self.trace.add("in_place", instances=sorted(seen), detail="what the plan acts on satisfies the subgoal already")
                            raise _NewInformation({})
                        pending.pop(0)
                        if joint is not None and joint.hands_on() and interaction(step) is not None and (done := self._holds(subgoal, before)):
                            return self._succeed(outcome, state, done, joint, pending)
                except _NewInformation as info:
                    pending.pop(0)
                    if info.found:  # what the frames first show of a found instance is not the agent's doing
                        unknown |= frozenset(a for a in assumed(self.domain, self.actor.memory, (subgoal,)) if a[0] in info.bindings.values())
                    before, unknown = self._still_held(subgoal, before, unknown)
                    if (done := self._holds(subgoal, before)) and not self._reclassed(done, state):
                        return self._succeed(outcome, state, done, joint, [_bind(s, info.bindings) for s in pending])
                    pending = [_bind(s, info.bindings) for s in pending] if not self.config.replan else []
                    if pending or self.config.replan:
                        continue
                except _Interrupt as interrupt:
                    state.joint = False
                    reason = self._recover(interrupt, state)
                    if reason is not None:
                        return self._give_up(outcome, state, reason, interrupt.context.kind)
                    pending = []
                    continue
                done = self._holds(subgoal, before)
                if not done and self._look_inside(planned, state):
                    done = self._holds(subgoal, before)
                if done and self._reclassed(done, state):
                    continue
                if done:
                    return self._succeed(outcome, state, done, joint, [])
                state.joint = False
                decision = self._decide(state, ErrorContext("unverified", replans=state.replans["unverified"]),
                                        "the plan ran but the subgoal does not hold in the world representation")
                if decision.strategy == "give_up":
                    if done := self._holds(subgoal, before, assured=False):  # rather than give up, what perception believes less surely
                        return self._succeed(outcome, state, done, joint, [])
                    return self._give_up(outcome, state, "the plan ran but the subgoal does not hold", "unverified")
                state.replans["unverified"] += 1
            return self._give_up(outcome, state, f"{MAX_PLANS} plans made without achieving it", "limits")
        except LimitReached as limit:
            if limit.scope == "episode":
                raise
            return self._give_up(outcome, state, str(limit), "limits")

    def _spare(self, key: Subgoal, subgoal: Subgoal, before: frozenset[str]) -> frozenset[str]:
        """The instances the last subgoal's actions achieved beyond its own, when it was this (predicted) subgoal too,
        that still satisfy it: they count as this subgoal's achievement, not as satisfied before it."""
        if self.spare is None or self.spare[0] != key or not self.spare[1]:
            return frozenset()
        spare = self.spare[1]
        return self._holds(subgoal, before - spare) & spare

    def _lost(self, subgoal: Subgoal) -> bool:
        """Whether the subgoal names an instance the agent's table no longer holds (coreference bound it to a slice
        the grounding lost): exploring finds no plan for it, the fallback to any instance does."""
        named = [n for n in (subgoal.patient, subgoal.destination) if n and instance_class(n)]
        return any(n not in self.actor.memory.instances for n in named)

    def _holds(self, subgoal: Subgoal, before: frozenset[str], believed: bool = False, assured: bool = True) -> frozenset[str]:
        """The instances for which the subgoal now holds and did not when the agent began (for an instance
        patient, that instance when it holds; for isClear, the receptacle when it is empty and the hand free);
        `believed`: as the agent believes the world, unknown states as they are (else taken against the goal);
        without `assured`, the goal's states known as other states are (memory.BELIEVED, not ASSURED)."""
        memory = self.actor.memory
        if subgoal.predicate == "isClear":
            return frozenset({subgoal.patient}) if not memory.children(subgoal.patient) and memory.holding is None else frozenset()
        world = memory.world_state(self.domain.name) if believed else self._world(subgoal, assured)
        cls = instance_class(subgoal.patient)
        if cls:
            general = achieved_by(self.domain, world, Subgoal(cls, subgoal.predicate, subgoal.destination))
            return frozenset({subgoal.patient}) & general
        return achieved_by(self.domain, world, subgoal) - before

    def _still_held(self, subgoal: Subgoal, before: frozenset[str], unknown: Assumed) -> tuple[frozenset[str], Assumed]:
        """The instances for which the subgoal held before the agent acted. For a state subgoal: those of `before` it
        still holds for (a mug believed clean, then seen dirty, leaves), and those satisfying it when frames first show
        all their `unknown` states (these leave `unknown`). For a placement: `before` stays (a cup already on the shelf
        that the agent moves away and back is not the agent's doing), and every instance the agent never moved that
        satisfies it as the agent believes the world (unsure states as they are, as `_before` takes them) joins (a key
        chain first seen on the shelf from afar, its shelf one sliver, is seen on it from near; a search walks past a
        pencil already on the table)."""
        if subgoal.predicate == "isClear" or instance_class(subgoal.patient):
            return before, unknown
        if subgoal.destination:
            moved = self.moved | ({self.actor.memory.holding} if self.actor.memory.holding else set())
            return before | (achieved_by(self.domain, self.actor.memory.world_state(self.domain.name), subgoal) - moved), unknown
        now = achieved_by(self.domain, self._world(subgoal), subgoal)
        seen = settled(self.actor.memory, unknown)
        return (before & now) | (now & seen), frozenset(a for a in unknown if a[0] not in seen)

    def _before(self, subgoal: Subgoal) -> frozenset[str]:
        """The instances for which the subgoal holds before the agent acts, with the unknown states it depends on
        taken against it; for a placement also those for which it holds as the agent believes the world (food
        believed on a plate whose cleanliness is unsure is not the agent's doing once a frame shows the plate clean)."""
        before = achieved_by(self.domain, self._world(subgoal), subgoal)
        return before | self._holds(subgoal, before, believed=True) if subgoal.destination else before

    def _world(self, subgoal: Subgoal, assured: bool = True) -> WorldState:
        """The world representation in which the subgoal is checked: unknown states it depends on do not satisfy it."""
        return planning_world(self.domain, self.actor.memory, (subgoal,), assured)

    def _plan(self, subgoal: Subgoal, upcoming: tuple[Subgoal, ...], joint: JointPlan | None) -> tuple[PlanAttempt, tuple[Subgoal, ...]]:
        """A plan for the subgoal and those of the upcoming ones that do not refer back to it, together, when the
        joint problem plans within the budget, else for the subgoal alone (the choice is traced); and the
        subgoals planned together (none for a plan of the subgoal alone). Upcoming subgoals that the agent has
        achieved since an earlier joint plan are left out (the compiler would ask for another one)."""
        subgoals = joint_horizon((subgoal, *upcoming), self.coreference.earlier, self.coreference.classes, self.config.joint.horizon)
        if joint is not None and joint.subgoals[1:] == upcoming:
            kept, used = [subgoal], frozenset[str]()
            for later, baseline in zip(subgoals[1:], joint.baselines[1:], strict=False):
                if done := self._holds(later, baseline | used):
                    used |= claimed(later, done)
                else:
                    kept.append(later)
            subgoals = tuple(kept)
        if len(subgoals) > 1 and self.config.joint.enabled:
            decision = try_joint(self.planner, self.actor.memory, subgoals, self.config.joint)
            self.trace.add("joint", subgoals=[str(s) for s in subgoals], **decision.to_dict())
            if decision.attempt is not None:
                return decision.attempt, subgoals if decision.attempt.solved else ()
        return self.planner.plan(self.actor.memory, subgoal), ()

    def _context(self, key: Subgoal, before: frozenset[str], upcoming: tuple[Subgoal, ...]) -> JointPlan:
        """A joint plan's record of what already satisfies each subgoal still to do (those it plans and those after
        them: what the agent achieves on the way counts for them); its steps come as they are left."""
        return JointPlan((key, *upcoming), (), (before, *(achieved_by(self.domain, self._world(s), s) for s in upcoming)))

    def _succeed(self, outcome: SubgoalOutcome, state: _SubgoalState, instances: frozenset[str],
                 joint: JointPlan | None = None, left: list[PlanStep] | None = None) -> SubgoalOutcome:
        outcome.achieved, outcome.instances = True, instances
        if joint is not None:
            self.carry = joint.after(claimed(outcome.subgoal, instances), left or [])
        self.handled.update(state.exceptions)
        self.trace.add("outcome", subgoal=str(outcome.subgoal), achieved=True, plans=outcome.plans, instances=sorted(instances))
        return outcome

    def _give_up(self, outcome: SubgoalOutcome, state: _SubgoalState, reason: str, kind: str) -> SubgoalOutcome:
        outcome.reason, outcome.category = reason, CATEGORY_OF_ERROR.get(kind, "other")
        self.trace.add("outcome", subgoal=str(outcome.subgoal), achieved=False, reason=reason, category=outcome.category, plans=outcome.plans)
        log.info("gave up `%s`: %s", outcome.subgoal, reason)
        return outcome

    def _decide(self, state: _SubgoalState, context: ErrorContext, detail: str) -> Decision:
        self.actor.exceptions[context.kind] += 1
        state.exceptions[context.kind] += 1
        self.trace.add("exception", error=context.kind, action=context.action, target=context.target, detail=detail)
        decision = decide(context)
        if not self.config.replan and decision.strategy in ("replan", "exclude_and_replan", "clear_receptacle"):
            decision = replace(decision, strategy="give_up", reason=f"{decision.reason} (replanning is off)")
        self.trace.add("decision", **decision.to_dict())
        return decision

    def _look_inside(self, planned: list[PlanStep], state: _SubgoalState) -> bool:
        """Open what the plan closed or switched on with something in it, to see what it did there (a closed
        microwave cooks unseen); whether anything was opened."""
        memory = self.actor.memory
        acted_on = [known[1] for step in planned if (known := interaction(step)) is not None and known[0] in ("Close", "ToggleOn")]
        opened = False
        for target in sorted({t for t in acted_on if _closed(memory, t) and memory.children(t)}):
            self.trace.add("look_inside", receptacle=target)
            try:
                self._interact(PlanStep("Open", (target,)), ("Open", target), state)
                opened = True
            except (_Interrupt, _NewInformation):
                continue
        return opened

    def _recover(self, interrupt: _Interrupt, state: _SubgoalState) -> str | None:
        """Apply the tree's strategy; the reason when the subgoal is given up, else None (plan again)."""
        context = interrupt.context
        decision = self._decide(state, context, interrupt.detail)
        key = (context.action, context.target or "")
        if decision.strategy == "give_up":
            return decision.reason
        if decision.strategy == "replan":
            state.replans[context.kind] += 1
            state.target_replans[key] += 1
            if context.kind == "target_missing" and context.target:
                self.actor.memory.forget(context.target)
        elif decision.strategy == "exclude_and_replan" and context.target:
            state.replans[context.kind] += 1
            self.actor.memory.excluded.add(context.target)
        elif decision.strategy == "clear_receptacle" and context.target:
            state.cleared.add(context.target)
            cleared = self.achieve(Subgoal(context.target, "isClear"), nested=True)
            if not cleared.achieved:
                self.actor.memory.excluded.add(context.target)
        elif decision.strategy == "step_closer" and context.target:
            self.motion.step_closer(self.actor, context.target)
        return None

    def _execute(self, step: PlanStep, state: _SubgoalState) -> None:
        """Carry out one plan step with primitive actions; raises _Interrupt or _NewInformation."""
        self.trace.add("execute", step=str(step), action=step.action, args=list(step.args))
        if step.action == self.domain.goto_action:
            self._goto(step.args[-1], state)
        elif step.action == self.domain.search_action:
            self._search(step.args[-1], state)
        elif (known := interaction(step)) is not None:
            self._interact(step, known, state)
        else:
            raise _Interrupt(ErrorContext("no_plan", step.action), f"no way to execute `{step}`")

    def _goto(self, target: str, state: _SubgoalState) -> None:
        memory = self.actor.memory
        while True:
            instance = memory.instances.get(target)
            if instance is None or target in memory.excluded:
                raise _Interrupt(ErrorContext("target_missing", "Goto", target, replans=state.replans["target_missing"],
                                              target_replans=state.target_replans[("Goto", target)]),
                                 f"`{target}` is not in the world representation")
            error = self.motion.goto(self.actor, instance)
            if error is None:
                return
            state.collisions[target] += 1
            context = ErrorContext(error, "Goto", target, collisions=state.collisions[target], replans=state.replans[error])
            if error != "collision":
                raise _Interrupt(context, f"cannot reach `{target}`: {error}")
            decision = self._decide(state, context, f"a step toward `{target}` collided")
            if decision.strategy != "recompute_path":
                raise _Interrupt(replace(context, kind="no_path"), "the target cannot be reached")

    def _search(self, target: str, state: _SubgoalState) -> None:
        cls = instance_class(target) or target
        classes = serving(self.domain, state.subgoal, cls)
        alike = look_at_look_alikes(self.actor, self.motion, cls, self.alike, state.verified, self.plan_known) if self.alike else None
        found = alike or search(self.actor, self.motion, classes, self.plan_known, self.landmarks, self.rng, self.domain)
        if found is None:
            raise _Interrupt(ErrorContext("not_found", "Search", target), f"no {cls} found by searching")
        self.trace.add("found", searched=target, instance=found)
        raise _NewInformation({target: found}, found=True)

    def _interact(self, step: PlanStep, action: tuple[str, str], state: _SubgoalState) -> None:
        memory = self.actor.memory
        name, target = action
        key = (name, target)
        context = ErrorContext("", name, target, failures=state.failures[key], replans=0,
                               target_replans=state.target_replans[key], cleared=target in state.cleared)
        self._check_before(step, name, target, context, state)
        instance = memory.instances[target]
        if not self.motion.face(self.actor, instance) or (self._verify(name, target, state)
                                                          and not self.motion.face(self.actor, memory.instances[target])):
            earlier = self.unseen[target] - (target in state.unseen)
            if target not in state.unseen:
                state.unseen.add(target)
                self.unseen[target] += 1
            raise _Interrupt(replace(context, kind="target_missing", replans=state.replans["target_missing"], unseen=earlier),
                             f"`{target}` is not visible from here")
        known, held = set(memory.instances), memory.holding
        believed = memory.world_state(self.domain.name, known_only=True)  # what an effect's conditions rest on must be known
        result = self.actor.act(self.motion.click(self.actor, name, target), about=target)
        if not result.success:
            state.failures[key] += 1
            occupied = name == "Place" and instance.class_name in self.single_slot and bool(self._occupants(target, step.args[0]))
            if not occupied and memory.holding is not None:  # what perception said of the thing in hand may be why
                memory.doubt(memory.holding)
            raise _Interrupt(replace(context, kind="no_effect", failures=state.failures[key], occupied=occupied,
                                     replans=state.replans["no_effect"]), f"{name} on `{target}` failed: {result.reason}")
        _apply_effects(memory, step, name, target, known_effects(self.domain, believed, step))
        self.moved.update(h for h in (held, memory.holding) if h is not None)  # what the hand took or put down
        if name == "Slice":
            self.moved.update(set(memory.instances) - known)
            raise _NewInformation(_slice_bindings(memory, target, known))

    def _verify(self, name: str, target: str, state: _SubgoalState) -> bool:
        """Before committing to the target (verify.py): when its class or a state the plan took against the goal is
        thin, fresh frames from here, once per subgoal; _NewInformation when they changed what the plan rests on (the
        class, an assumed state seen the other way). Whether it looked."""
        if self.alike is None or name not in COMMITMENTS or target in state.verified:
            return False
        doubt = doubts(self.actor.perception, self.actor.memory, target, self._doubted_states(target, state.subgoal), self.alike)
        if not doubt:
            return False
        state.verified.add(target)
        memory = self.actor.memory
        looks = take_fresh_frames(self.actor, doubt, self.alike)
        if changed_class(memory, doubt) or contradicted(memory, self.plan_assumed):
            self.trace.add("verified", target=target, looks=looks, detail="fresh frames changed what the plan rests on")
            raise _NewInformation({})
        return True

    def _reclassed(self, done: frozenset[str], state: _SubgoalState) -> bool:
        """Whether fresh frames of the achieving instances whose class is thin re-classed one (verify.py): then the
        subgoal is not achieved on it, and the agent plans again."""
        return self.alike is not None and reclassed(self.actor, done, self.alike, state.verified)

    def _doubted_states(self, target: str, subgoal: Subgoal) -> Assumed:
        """The states the plan took against the goal of the target that a look may change the plan on: of a destination
        (a plate food goes on is rinsed, and moved, if it is taken for dirty), or of a patient the agent may choose
        another instance for (with a single plant to water, what a look shows changes nothing; a bowl, the only one seen
        so far, may not be the only one: a look that shows it clean sends the agent to find the dirty one)."""
        memory = self.actor.memory
        cls = memory.instances[target].class_name
        if (cls == (instance_class(subgoal.patient) or subgoal.patient) and len(memory.of_class(frozenset({cls}))) < 2
                and not self.domain.ontology.affords(cls, "pickupable")):
            return frozenset()
        return frozenset(a for a in self.plan_assumed if a[0] == target)

    def _check_before(self, step: PlanStep, name: str, target: str, context: ErrorContext, state: _SubgoalState) -> None:
        """Pre-execution errors: what the world representation says makes the action fail."""
        memory = self.actor.memory
        instance = memory.instances.get(target)
        if instance is None or target in memory.excluded:
            raise _Interrupt(replace(context, kind="target_missing", replans=state.replans["target_missing"]),
                             f"`{target}` vanished from the world representation")
        if name == "Pickup" and memory.holding not in (None, target):
            raise _Interrupt(replace(context, kind="hand_full", replans=state.replans["hand_full"]),
                             f"the hand holds `{memory.holding}`")
        if name == "Place" and instance.class_name in self.single_slot and (occupants := self._occupants(target, step.args[0])):
            raise _Interrupt(replace(context, kind="receptacle_occupied", occupied=True),
                             f"`{target}` holds {', '.join(occupants)}")
        closed_in = [p for p in instance.parents if _closed(memory, p)] if name == "Pickup" else []
        if closed_in or (name == "Place" and _closed(memory, target)):
            raise _Interrupt(replace(context, kind="target_closed", replans=state.replans["target_closed"]),
                             f"`{(closed_in or [target])[0]}` is closed")

    def _occupants(self, receptacle: str, placed: str) -> list[str]:
        """What stands in or on the receptacle and takes its one slot: what can be taken out, other than `placed`
        (a perception from frames may put the sink's basin in the sink: a fixture takes no slot)."""
        memory, ontology = self.actor.memory, self.domain.ontology
        return [c for c in memory.children(receptacle) if c != placed and c in memory.instances
                and (memory.instances[c].class_name not in ontology.classes or ontology.affords(memory.instances[c].class_name, "pickupable"))]


def _closed(memory: WorldMemory, ident: str) -> bool:
    instance = memory.instances.get(ident)
    return instance is not None and "isOpen" in instance.states and not instance.states["isOpen"]


def _apply_effects(memory: WorldMemory, step: PlanStep, name: str, target: str, effects: KnownEffects | None) -> None:
    """The effects of a successful action on the agent's own representation: the domain's (the direct ones
    certain until a later action changes them, the conditional ones expected), or without them only the
    direct ones."""
    if name == "Pickup":
        memory.picked_up(target)
    elif name == "Place":
        memory.placed(step.args[0], target)
    if effects is not None:
        for (ident, state), value in effects.direct.items():
            memory.set_state(ident, state, value)
        for (ident, state), value in effects.conditional.items():
            memory.expect(ident, state, value)
        return
    memory.touch(target)
    if name in ("Open", "Close"):
        memory.set_state(target, "isOpen", name == "Open")
    elif name in ("ToggleOn", "ToggleOff"):
        memory.set_state(target, "isToggled", name == "ToggleOn")
    elif name == "Slice":
        memory.set_state(target, "isSliced", True)


def _arguments(steps: list[PlanStep]) -> frozenset[str]:
    """The instances the steps act on."""
    return frozenset(a for step in steps for a in step.args)


def _bind(step: PlanStep, bindings: dict[str, str]) -> PlanStep:
    return PlanStep(step.action, tuple(bindings.get(a, a) for a in step.args))


def _slice_bindings(memory: WorldMemory, whole: str, known: set[str]) -> dict[str, str]:
    """Potential slices `<Slice>_from_<whole>_<n>` bound to the slices that slicing revealed, in id order."""
    new = sorted((i for i in memory.instances.values() if i.id not in known), key=lambda i: i.id)
    return {f"{i.class_name}_from_{whole}_{n}": i.id for n, i in enumerate(new, start=1)}
