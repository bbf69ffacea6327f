"""The next steps of an instance that stops mid-task (a TEACh EDH instance): a whole-task plan from any subgoal
source, less what the history already achieved (`history_progress`), with the run up to the driver's next turn
first, shaped the way TEACh's state changes record such a run.

The run is the first pending step and those of the same kind after it (a person slices everything with one
knife, puts every slice on the plate), with what it implies: the knife picked up for slicing and still held,
or put down when the history ends holding it (first, when the run only moves things); a whole that is held put
down before it is cut; a dish that receives things taken out first; the mug of coffee left in the machine. The
run is ordered as
`danli_plan.teach.annotate` orders subgoals; the rest of the plan follows it (position-aligned scoring does
not count predictions past the gold ones, so the tail costs nothing and helps when the run is longer). What the
history holds and used shapes the plan too: a held whole is cut next, a dish already in use is not cleaned nor
taken out, and when nothing is left the last kind of step comes again; what the recorded scene shows clean counts
as cleaned, and a cooking run that the latest instruction asks for leaves the food in the cookware. A second plan (the learned model's) may add its
missing steps after everything else: its next steps of the segment first, then its whole-task subgoals.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from danli_plan.agent.dialog_rules import DialogRules
from danli_plan.agent.history_progress import PLACE, HistoryProgress, history_progress
from danli_plan.domain import DomainSpec, load_domain
from danli_plan.environment import INTERACTION_ACTIONS
from danli_plan.errors import InstanceTextError
from danli_plan.ontology import Ontology
from danli_plan.subgoal import Subgoal
from danli_plan.subgoal_source import Horizon, SubgoalPrediction, SubgoalPredictor, dialog_turns, horizon_of, predict_all
from danli_plan.teach.annotate import PREDICATE_RANK
from danli_plan.teach.scene_objects import SceneObject, in_closed, in_sink, scene_objects, standing_on

SLICE, PICKED, CLEAN, BOIL, FILL, EMPTIED, COOK = "isSliced", "isPickedUp", "isClean", "simbotIsBoiled", "isFilledWithLiquid", "isEmptied", "isCooked"


class NextStepReader:
    """The `next-steps` subgoal source. An instance that stops mid-task (its horizon is the segment): the plan
    of `plan_source` (rules over the dialog by default) cut to the run up to the driver's next turn, completed
    subgoals from the history. An instance whose horizon is the whole task (a danli episode): `whole_task`'s
    prediction (the learned model, say), the plan source's when there is none. `second_plan`'s subgoals that
    the prediction lacks follow it (`next-steps-combined`): its next steps of the segment, then its whole-task
    plan's."""

    def __init__(self, plan_source: SubgoalPredictor | None = None, whole_task: SubgoalPredictor | None = None,
                 domain: DomainSpec | None = None, second_plan: SubgoalPredictor | None = None) -> None:
        self.domain = domain or load_domain("teach")
        self.rules = DialogRules(self.domain)
        self.plan_source = plan_source or self.rules
        self.whole_task = whole_task or self.plan_source
        self.second_plan = second_plan

    def predict(self, instance: Mapping[str, Any]) -> SubgoalPrediction:
        if horizon_of(instance) is Horizon.TASK:
            return self.whole_task.predict(instance)
        actions = instance.get("driver_action_history")
        actions = [] if actions is None else actions
        where = instance.get("instance_id", "instance")
        if not isinstance(actions, list):
            raise InstanceTextError(f"{where}: driver_action_history: expected a list of action records, found {type(actions).__name__}")
        try:
            progress = history_progress(actions, self.domain)
        except InstanceTextError as error:
            raise InstanceTextError(f"{where}: {error}") from None
        scene = scene_objects(instance, self.domain.ontology)
        touched = {a.get("oid") for a in actions if isinstance(a, Mapping)}
        completed = with_recorded_cleaning(progress, [t for t in scene if t.oid in touched]).achieved
        progress = with_recorded_cleaning(progress, scene)
        plan = self.plan_source.predict({**instance, "danli_horizon": "task"})
        pending = remaining(with_slicing([*plan.completed, *plan.future], self.domain), progress.achieved, self.domain)
        first = remaining(with_slicing(self.rules.read(latest_instruction(instance)), self.domain), progress.achieved, self.domain)
        for subgoal in first:
            if subgoal in pending:
                pending.remove(subgoal)
        second, second_next = self._second_plans(instance)
        steps = in_use_dishes_left_out([*held_whole_sliced([*first, *pending], progress, self.domain), *first, *pending], progress)
        turns = dialog_turns(instance)
        places = self.rules.places(turns)
        named = self.rules.named([text for role, text in turns if role == "Commander"])
        future = next_steps(members_named(steps, second, self.domain) or last_step_again(progress), progress, self.domain, places, scene, named,
                            latest=first)
        future += tuple(s for s in second_next if s not in future)
        return SubgoalPrediction(completed, future + tuple(remaining(second, [*progress.achieved, *future], self.domain)))

    def _second_plans(self, instance: Mapping[str, Any]) -> tuple[list[Subgoal], tuple[Subgoal, ...]]:
        """The second plan's whole-task subgoals (what is held left out) and its own next steps of the segment
        (what is held at the end included), asked in one call when it batches (none without a second plan).
        The whole-task subgoals that neither the history nor the prediction holds follow the prediction, so
        position-aligned scores can only gain from them; the members they name stand for the groups the rules
        read. The next steps come after the rules' runs and before those, since they reach the positions of the
        segment that the rules' runs leave empty as the segment's annotation records them."""
        if self.second_plan is None:
            return [], ()
        task, segment = predict_all(self.second_plan, [{**instance, "danli_horizon": h.value} for h in (Horizon.TASK, Horizon.SEGMENT)])
        whole = [s for s in with_slicing([*task.completed, *task.future], self.domain) if s.predicate != PICKED]
        return whole, segment.future


def latest_instruction(instance: Mapping[str, Any]) -> list[str]:
    """What the commander said since the driver last acted (the turns after the driver's turn that follows
    the history's last interaction, when the history's `Text` actions match the driver's turns, as
    danli_plan.verbalise interleaves them), else the commander's last turns."""
    turns = dialog_turns(instance)
    actions = [a for a in instance.get("driver_action_history") or [] if isinstance(a, Mapping)]
    texts = [n for n, a in enumerate(actions) if a.get("action_name") == "Text"]
    driver = [n for n, (role, _) in enumerate(turns) if role != "Commander"]
    acted = [n for n, a in enumerate(actions) if a.get("action_name") in INTERACTION_ACTIONS]
    said: list[str] = []
    if acted and texts and len(texts) == len(driver):
        before = sum(t < acted[-1] for t in texts)
        start = driver[before] + 1 if before < len(driver) else len(turns)
        said = [text for role, text in turns[start:] if role == "Commander"]
    if not said:
        for role, text in reversed(turns):
            if role != "Commander" and said:
                break
            if role == "Commander":
                said.insert(0, text)
    return said


def with_recorded_cleaning(progress: HistoryProgress, scene: Sequence[SceneObject]) -> HistoryProgress:
    """The progress with the cleaning of each object the recorded scene shows clean that the history's actions do
    not show cleaned (a dish standing in the sink when the tap ran: TEACh's diff records `isDirty` false only for
    an object cleaned since the game began), put first: when it happened is unknown. The plan counts all of them;
    the completed subgoals only those of objects the history touches, as TEACh's annotation counts them."""
    done = [s for s in progress.achieved if s.predicate == CLEAN]
    recorded = [Subgoal(thing.class_name, CLEAN) for thing in scene if thing.dirty is False]
    extra = [s for n, s in enumerate(recorded) if recorded[:n + 1].count(s) > done.count(s)]
    return HistoryProgress((*extra, *progress.achieved), progress.held) if extra else progress


def with_slicing(plan: Sequence[Subgoal], domain: DomainSpec) -> list[Subgoal]:
    """The plan with `Whole isSliced` first for every slice class it names whose whole it does not slice (one
    knife cuts everything before the slices are cooked or served)."""
    wholes = [Subgoal(spec.whole, SLICE) for s in plan for spec in [domain.whole_of(s.patient)] if spec is not None]
    return [*(w for w in dict.fromkeys(wholes) if w not in plan), *plan]


def held_whole_sliced(plan: Sequence[Subgoal], progress: HistoryProgress, domain: DomainSpec) -> list[Subgoal]:
    """`Whole isSliced` when the history ends holding a whole whose slices the plan needs and the plan does not
    slice it (the history sliced another one): a whole is picked up to be cut."""
    held = progress.held
    wanted = held is not None and any(spec is not None and spec.whole == held for s in plan for spec in [domain.whole_of(s.patient)])
    return [Subgoal(held, SLICE)] if held is not None and wanted and Subgoal(held, SLICE) not in plan else []


def members_named(plan: Sequence[Subgoal], named: Sequence[Subgoal], domain: DomainSpec) -> list[Subgoal]:
    """The plan with each group it names (`Drinkware`, `Tables`) replaced by the first member of it that `named`
    holds as a patient or a destination (the second plan's reading of "clean all the drinkware" names the cup)."""
    ontology = domain.ontology
    names = [n for s in named for n in (s.patient, s.destination) if n]
    member = {g: next((n for n in names if n != g and n in _members(g, ontology.members)), g) for s in plan
              for g in (s.patient, s.destination) if g and g in ontology.semantic_classes}
    return [Subgoal(member.get(s.patient, s.patient), s.predicate, member.get(s.destination or "", s.destination)) for s in plan]


def in_use_dishes_left_out(plan: Sequence[Subgoal], progress: HistoryProgress) -> list[Subgoal]:
    """The plan without the cleaning of a dish the history already put things on (it is in use, so clean)."""
    used = {s.destination for s in progress.achieved if s.predicate == PLACE}
    return [s for s in plan if not (s.predicate == CLEAN and s.patient in used)]


def last_step_again(progress: HistoryProgress) -> list[Subgoal]:
    """When the plan is done but the instance goes on, the likeliest next step is another of the last kind the
    history did (the commander of "clean all the X" points at one more)."""
    done = [s for s in progress.achieved if s.predicate not in (PLACE, PICKED)]
    return done[-1:]


def matches(wanted: Subgoal, done: Subgoal, domain: DomainSpec) -> bool:
    """Whether an achieved subgoal satisfies a planned one (a plan may name groups: `Fruit`, `Tables`)."""
    members = domain.ontology.members
    if wanted.predicate != done.predicate or done.patient not in _members(wanted.patient, members):
        return False
    return wanted.destination is None or (done.destination or "") in _members(wanted.destination, members)


def remaining(plan: Sequence[Subgoal], achieved: Sequence[Subgoal], domain: DomainSpec) -> list[Subgoal]:
    """The plan's subgoals that no achieved one satisfies (each achieved subgoal satisfies one planned)."""
    left = [s for s in achieved if s.predicate != PICKED]
    pending = []
    for wanted in plan:
        done = next((n for n, s in enumerate(left) if matches(wanted, s, domain)), None)
        if done is None:
            pending.append(wanted)
        else:
            left.pop(done)
    return pending


def next_steps(pending: Sequence[Subgoal], progress: HistoryProgress, domain: DomainSpec,
               places: Mapping[str, str] | None = None, scene: Sequence[SceneObject] = (),
               named: Sequence[str] = (), latest: Sequence[Subgoal] = ()) -> tuple[Subgoal, ...]:
    """The pending plan as runs, each the way TEACh's annotation records one: the first is the run up to the
    driver's next turn (shaped by what the history holds at the end, where the commander said things are:
    `DialogRules.places`, what the recorded scene shows: `scene_objects`, the classes the commander names:
    `DialogRules.named`, and what the latest instruction asks: `latest`, `_left_cooking`), the others follow it."""
    result: list[Subgoal] = []
    left, last = list(pending), set[str]()
    while left:
        run = _first_run(left, progress.held, last, domain)
        step = [*_rinsed_alongside(run, left, progress, domain, scene), *run, *_implied(run, left, progress, domain, places or {}, scene, named),
                *(_left_cooking(run, latest, domain, named) if not result else [])]
        result += _ordered(step, run, progress.held, domain)
        for subgoal in run:
            left.remove(subgoal)
        progress, last = _after(progress, step), {s.patient for s in run}
    if not pending and progress.held in domain.predicates[SLICE].tools:
        result.append(Subgoal(progress.held, PLACE, domain.free_surfaces[0]))
    return tuple(result)


def _ordered(step: Sequence[Subgoal], run: Sequence[Subgoal], held: str | None, domain: DomainSpec) -> list[Subgoal]:
    """A run's subgoals in TEACh's annotation order (`_rank`, the held object first within a rank), but for a held
    knife put down first when the run only moves things: the hand is freed before it takes the dish or the first
    slice, and a segment that stops there records the knife alone (real train's 4f9b)."""
    knife_first = held in domain.predicates[SLICE].tools and all(s.predicate == PLACE for s in run)

    def key(subgoal: Subgoal) -> tuple[float, bool]:
        down = knife_first and subgoal.patient == held and subgoal.predicate == PLACE
        return (-2.0 if down else _rank(subgoal, step), subgoal.patient != held)
    return sorted(step, key=key)


def _implied(run: Sequence[Subgoal], pending: Sequence[Subgoal], progress: HistoryProgress, domain: DomainSpec,
             places: Mapping[str, str], scene: Sequence[SceneObject], named: Sequence[str] = ()) -> list[Subgoal]:
    """What doing a run involves besides its subgoals: the knife taken for slicing (or put down when held), a
    held whole put down before it is cut, a dish that receives things taken out first when the history never put
    it down nor anything on it and neither the commander nor the scene puts one on a surface (where it is served),
    and always when the history last left one in the sink basin (the one just rinsed is served, wherever it stood
    before), a cleaned dish put down, an object left in the one switchable receptacle its predicate needs (a mug in
    the coffee machine; of several, the one the domain gives the object's class alone: a bread slice's toaster; of
    several slices in one that holds one, the others put down), the container that waters a plant (`_watering`)."""
    knives, surface, held = domain.predicates[SLICE].tools, domain.free_surfaces[0], progress.held
    ontology = domain.ontology
    single_slot = domain.classes_of("single_slot")
    extra: list[Subgoal] = []
    if run[0].predicate == SLICE:
        extra += [Subgoal(held, PLACE, surface)] if held and held in {s.patient for s in run} else []
        extra += [Subgoal(held, PLACE, surface)] if held and held in knives else [Subgoal(knives[0], PICKED)]
    elif held and held in knives:
        extra.append(Subgoal(held, PLACE, surface))
    for dish in dict.fromkeys(s.destination for s in run if s.predicate == PLACE and s.destination):
        on_surface = (dish in places and set(_members(places[dish], ontology.members)) <= set(domain.free_surfaces)) \
            or standing_on(scene, dish, domain.free_surfaces, ontology)
        rinsed = domain.predicates[CLEAN].tools
        last = _last_placed(dish, progress)
        in_use = any(s.predicate == PLACE and s.destination == dish for s in progress.achieved)
        if ontology.has_class(dish) and ontology.affords(dish, "pickupable") and (last in rinsed or (last is None and not on_surface and not in_use)):
            extra.append(Subgoal(dish, PLACE, surface))
    for subgoal in dict.fromkeys(run):
        spec = domain.predicates[subgoal.predicate]
        slots = [t for t in spec.tools_of(subgoal.patient)
                 if ontology.has_class(t) and ontology.affords(t, "receptacle") and ontology.affords(t, "toggleable")]
        slots = [t for t in slots if t not in spec.tools] or slots
        if len(slots) == 1 and not _placed(subgoal.patient, progress, slots[0]):
            extra.append(Subgoal(subgoal.patient, PLACE, slots[0]))
            extra += [Subgoal(subgoal.patient, PLACE, surface)] if run.count(subgoal) > 1 and slots[0] in single_slot else []
        extra += _watering(subgoal, progress, domain, scene, named) if subgoal.predicate == FILL else []
        pots = [t for t in domain.predicates[BOIL].tools_of(subgoal.patient) if ontology.has_class(t) and ontology.affords(t, "fillable")] \
            if subgoal.predicate == BOIL else []
        if pots:  # a domain whose boiling needs no fillable tool implies nothing here
            extra += [Subgoal(pots[0], FILL)] if Subgoal(pots[0], FILL) not in progress.achieved else []
            extra += [Subgoal(subgoal.patient, PLACE, pots[0])] if not _placed(subgoal.patient, progress, pots[0]) else []
        if subgoal.predicate == CLEAN and _affords(subgoal.patient, "fillable", ontology):
            extra.append(Subgoal(subgoal.patient, FILL))
        if subgoal.predicate == CLEAN and not any(s.patient == subgoal.patient and s.predicate != CLEAN for s in pending):
            extra.append(Subgoal(subgoal.patient, PLACE, surface))
    return [s for s in dict.fromkeys(extra) if s.patient]


def _left_cooking(run: Sequence[Subgoal], latest: Sequence[Subgoal], domain: DomainSpec, named: Sequence[str] = ()) -> list[Subgoal]:
    """Where a cooking run leaves what it cooked when the latest instruction asks for every step of it (the
    segment stops at the driver's report, the food still in the cookware, its last receptacle): one placement per
    cooked object in the pickupable receptacle tool the commander names (`using the pan`),
    else the domain's first; none where the food has one switchable receptacle of its own (a toaster, `_implied`)."""
    ontology = domain.ontology
    cooked = [s for s in run if s.predicate == COOK]
    if not cooked or any(s not in latest for s in run):
        return []
    result: list[Subgoal] = []
    for subgoal in cooked:
        tools = [t for t in domain.predicates[COOK].tools_of(subgoal.patient) if ontology.has_class(t) and ontology.affords(t, "receptacle")]
        if any(ontology.affords(t, "toggleable") for t in tools if t not in domain.predicates[COOK].tools):
            continue
        ware = [t for t in tools if ontology.affords(t, "pickupable")]
        vessel = next((n for n in named if n in ware), next(iter(ware), None))
        result += [Subgoal(subgoal.patient, PLACE, vessel)] if vessel else []
    return result


def _watering(subgoal: Subgoal, progress: HistoryProgress, domain: DomainSpec, scene: Sequence[SceneObject],
              named: Sequence[str] = ()) -> list[Subgoal]:
    """The container a plant is watered with (a fillable object the domain gives as the filling's tool), held at
    the end: the one held, else one the scene shows holding water (in plain view before one in a cabinet),
    emptied onto the plant; else a dirty one in the sink, cleaned as it is filled; else the one the commander
    names, or the domain's first that the scene holds, taken to hold its water already (`_guessed_container`)."""
    ontology = domain.ontology
    containers = [t for t in domain.predicates[FILL].tools_of(subgoal.patient)
                  if ontology.has_class(t) and ontology.affords(t, "fillable") and ontology.affords(t, "pickupable")]
    filled = [t for t in scene if t.class_name in containers and t.water]
    dirty = [t for t in scene if t.class_name in containers and t.dirty and in_sink(t, domain)]
    used: SceneObject | None
    if progress.held in containers:
        used = next((t for t in scene if t.class_name == progress.held and t.water), SceneObject(progress.held))
    else:
        used = next((t for t in filled if not in_closed(t, ontology)), next(iter(filled + dirty), None))
    if used is None:
        guess = _guessed_container(containers, scene, named)
        return [Subgoal(guess, EMPTIED), Subgoal(guess, PICKED)] if guess else []
    state = [Subgoal(used.class_name, EMPTIED)] if used.water else [Subgoal(used.class_name, CLEAN)] if used in dirty else []
    return [*state, Subgoal(used.class_name, PICKED)]


def _guessed_container(containers: Sequence[str], scene: Sequence[SceneObject], named: Sequence[str]) -> str | None:
    """The watering container when nothing recorded shows it: the first the commander names ("use the mug"),
    else the domain's first that the scene holds, else the domain's first (TEACh records only what changed)."""
    present = {t.class_name for t in scene}
    return next((n for n in named if n in containers), next((c for c in containers if c in present), next(iter(containers), None)))


def _rinsed_alongside(run: Sequence[Subgoal], pending: Sequence[Subgoal], progress: HistoryProgress, domain: DomainSpec,
                      scene: Sequence[SceneObject]) -> list[Subgoal]:
    """What a run that runs the sink's water (a rinse; a boil, whose pot is filled there) does to the dirty
    objects the scene shows in the sink that the plan does not name: the water cleans them, a rinse fills what
    holds liquid, and they are taken out onto a counter (first in their rank: they are in the way)."""
    if not any(s.predicate in (CLEAN, BOIL) for s in run):
        return []
    ontology, surface = domain.ontology, domain.free_surfaces[0]
    planned = {c for s in pending for c in _members(s.patient, ontology.members)}
    rinse = any(s.predicate == CLEAN for s in run)
    extra: list[Subgoal] = []
    for thing in scene:
        name = thing.class_name
        if thing.dirty and in_sink(thing, domain) and name not in planned and Subgoal(name, CLEAN) not in progress.achieved:
            extra += [Subgoal(name, CLEAN), *([Subgoal(name, FILL)] if rinse and _affords(name, "fillable", ontology) else []),
                      Subgoal(name, PLACE, surface)]
    return list(dict.fromkeys(extra))


def _after(progress: HistoryProgress, step: Sequence[Subgoal]) -> HistoryProgress:
    """The progress once a run is done: its subgoals achieved, the knife held after slicing."""
    held = next((s.patient for s in step if s.predicate == PICKED), None)
    return HistoryProgress((*progress.achieved, *step), held)


def _first_run(pending: Sequence[Subgoal], held: str | None, last: set[str], domain: DomainSpec) -> list[Subgoal]:
    """The first pending step and the steps of its kind after it, wherever they stand (the latest instruction's
    step first, the plan's of the same kind with it: "we need a cooked potato slice" starts the cooking of all the
    slices the task asks for); a held object's own step comes first, then a step of what the run before handled
    (cooked slices are served next). A dish is cleaned one at a time (each put down before the next)."""
    if not pending:
        return []
    mine = [s for s in pending if held is not None and held in _members(s.patient, domain.ontology.members)
            and s.predicate != SLICE] or [s for s in pending if s.patient in last]
    first = mine[0] if mine else pending[0]
    run = [first]
    if first.predicate == CLEAN:
        return run
    run += [s for s in pending[pending.index(first) + 1:] if s.predicate == first.predicate and s.destination == first.destination]
    return run


def _placed(patient: str, progress: HistoryProgress, where: str | None = None) -> bool:
    """Whether the history put an object of the class down somewhere (in `where` when given)."""
    return any(s.patient == patient and s.predicate == PLACE and where in (None, s.destination) for s in progress.achieved)


def _last_placed(patient: str, progress: HistoryProgress) -> str | None:
    """Where the history last put an object of the class down (None when it never did)."""
    return next((s.destination for s in reversed(progress.achieved) if s.patient == patient and s.predicate == PLACE), None)


def _rank(subgoal: Subgoal, step: Sequence[Subgoal]) -> float:
    """TEACh's annotation order: a whole put down before it is cut, slicing, cleaning, filling and cooking,
    placements (a receptacle before what goes into it), what is held at the end."""
    rank = PREDICATE_RANK[subgoal.predicate]
    if subgoal.predicate != PLACE:
        return rank
    if any(s.predicate == SLICE and s.patient == subgoal.patient for s in step):
        return -1.0
    receives = any(s.predicate == PLACE and s.destination == subgoal.patient for s in step)
    return rank + (0.0 if receives else 0.5)


def _affords(name: str, affordance: str, ontology: Ontology) -> bool:
    """Whether a class, or every member of a group, has the affordance."""
    return all(ontology.has_class(c) and ontology.affords(c, affordance) for c in _members(name, ontology.members))


def _members(name: str, members: Any) -> tuple[str, ...]:
    try:
        return tuple(members(name))
    except KeyError:
        return (name,)
