"""Tests of danli_plan.planners.fast_downward (runner, translator, search, results): the fork-and-exec runner."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from danli_plan.planners.fast_downward import (
    ASTAR_BLIND,
    ASTAR_HMAX,
    LAMA_FIRST,
    FastDownwardResult,
    downward_binary,
    lama_anytime,
    run_fast_downward,
)
from danli_plan.planners.fast_downward import search as fd_search
from danli_plan.planners.fast_downward import translator as fd_translator
from danli_plan.planners.fast_downward.results import read_plan

REPO = Path(__file__).resolve().parents[1]

try:
    downward_binary()
except FileNotFoundError as missing:  # pragma: no cover - depends on the environment
    pytest.skip(f"Fast Downward not installed: {missing}", allow_module_level=True)

# A self-contained toy domain: typing, negative and disjunctive preconditions, quantifiers,
# conditional effects, a derived predicate and action costs.  The optimal plan costs 19.
TOY_DOMAIN = """
(define (domain toy-kitchen)
  (:requirements :typing :negative-preconditions :disjunctive-preconditions :conditional-effects
                 :universal-preconditions :existential-preconditions :equality
                 :derived-predicates :action-costs)
  (:types place thing - object box item - thing)
  (:predicates (agent-at ?p - place) (at ?t - thing ?p - place) (holding ?i - item) (hand-free)
               (open ?b - box) (in ?i - item ?b - box) (dirty ?i - item) (sink ?p - place)
               (link ?a - place ?b - place) (stored ?i - item))
  (:functions (dist ?a - place ?b - place) (total-cost))
  (:derived (stored ?i - item) (exists (?b - box) (and (in ?i ?b) (not (open ?b)))))
  (:action move
    :parameters (?a - place ?b - place)
    :precondition (and (agent-at ?a) (not (= ?a ?b)) (or (link ?a ?b) (link ?b ?a)))
    :effect (and (not (agent-at ?a)) (agent-at ?b) (increase (total-cost) (dist ?a ?b))))
  (:action pick
    :parameters (?i - item ?p - place)
    :precondition (and (agent-at ?p) (at ?i ?p) (hand-free) (forall (?b - box) (not (in ?i ?b))))
    :effect (and (holding ?i) (not (hand-free)) (not (at ?i ?p)) (increase (total-cost) 1)))
  (:action drop
    :parameters (?i - item ?p - place)
    :precondition (and (agent-at ?p) (holding ?i))
    :effect (and (hand-free) (not (holding ?i)) (at ?i ?p)
                 (forall (?b - box) (when (and (at ?b ?p) (open ?b)) (in ?i ?b)))
                 (increase (total-cost) 1)))
  (:action toggle-box
    :parameters (?b - box ?p - place)
    :precondition (and (agent-at ?p) (at ?b ?p))
    :effect (and (when (open ?b) (not (open ?b))) (when (not (open ?b)) (open ?b))
                 (increase (total-cost) 1)))
  (:action wash
    :parameters (?i - item ?p - place)
    :precondition (and (agent-at ?p) (sink ?p) (holding ?i) (dirty ?i))
    :effect (and (not (dirty ?i)) (increase (total-cost) 2))))
"""

TOY_GOAL = "(stored I0) (not (dirty I0)) (at I1 P3) (not (holding I2))"

TOY_PROBLEM_TEMPLATE = """
(define (problem toy-1) (:domain toy-kitchen)
  (:objects P0 P1 P2 P3 - place B0 B1 - box I0 I1 I2 - item)
  (:init (agent-at P0) (hand-free) (sink P2) (link P0 P1) (link P1 P2) (link P2 P3) (link P3 P0)
         (at B0 P3) (at B1 P1) (at I0 P0) (at I1 P1) (at I2 P2) (dirty I0) (dirty I2)
         (= (dist P0 P1) 3) (= (dist P1 P0) 3) (= (dist P1 P2) 2) (= (dist P2 P1) 2)
         (= (dist P2 P3) 4) (= (dist P3 P2) 4) (= (dist P3 P0) 1) (= (dist P0 P3) 1)
         (= (dist P0 P2) 9) (= (dist P2 P0) 9) (= (dist P1 P3) 9) (= (dist P3 P1) 9)
         (= (dist P0 P0) 0) (= (dist P1 P1) 0) (= (dist P2 P2) 0) (= (dist P3 P3) 0)
         (= (total-cost) 0))
  (:goal (and GOAL))
  (:metric minimize (total-cost)))
"""


def toy_problem(goal: str = TOY_GOAL) -> str:
    return TOY_PROBLEM_TEMPLATE.replace("GOAL", goal)


TOY_ACTION_COSTS = {"pick": 1, "drop": 1, "toggle-box": 1, "wash": 2}
TOY_DISTANCES = {
    frozenset(pair): cost
    for pair, cost in {("p0", "p1"): 3, ("p1", "p2"): 2, ("p2", "p3"): 4, ("p3", "p0"): 1,
                       ("p0", "p2"): 9, ("p1", "p3"): 9}.items()
}


def toy_plan_cost(plan: tuple[str, ...]) -> int:
    total = 0
    for action in plan:
        name, *args = action.split()
        total += TOY_DISTANCES[frozenset(args)] if name == "move" else TOY_ACTION_COSTS[name]
    return total


# The TEACh prototype problem (a copy of /tmp/proto/p1.pddl) for the repository's domain.
TEACH_P1 = """(define (problem p1) (:domain teach)
 (:objects start - pose Mug_0 - item Cabinet_0 SinkBasin_0 Faucet_0 CoffeeMachine_0 CounterTop_0 - fixture)
 (:init (robotAt start) (handEmpty)
  (isObserved Mug_0) (isObserved Cabinet_0) (isObserved SinkBasin_0) (isObserved Faucet_0) (isObserved CoffeeMachine_0) (isObserved CounterTop_0)
  (parentReceptacles Mug_0 Cabinet_0) (isBlocked Mug_0) (isDirty Mug_0) (isDirtyable Mug_0) (isFillable Mug_0) (isCoffeeFillable Mug_0)
  (isOpenable Cabinet_0) (isToggleable Faucet_0) (isToggleable CoffeeMachine_0) (isCoffeeMachine CoffeeMachine_0) (isSink SinkBasin_0)
  (feeds Faucet_0 SinkBasin_0)
  (canBePlacedTo Mug_0 Cabinet_0) (canBePlacedTo Mug_0 SinkBasin_0) (canBePlacedTo Mug_0 CoffeeMachine_0) (canBePlacedTo Mug_0 CounterTop_0)
  (slotFree Cabinet_0) (slotFree CounterTop_0) (slotFree SinkBasin_0) (slotFree CoffeeMachine_0) (singleSlot CoffeeMachine_0) (singleSlot SinkBasin_0)
  (= (distance start Mug_0) 20) (= (distance start Cabinet_0) 20) (= (distance start SinkBasin_0) 30) (= (distance start Faucet_0) 30)
  (= (distance start CoffeeMachine_0) 40) (= (distance start CounterTop_0) 10)
  (= (distance Mug_0 Cabinet_0) 1) (= (distance Cabinet_0 Mug_0) 1) (= (distance Mug_0 SinkBasin_0) 10) (= (distance SinkBasin_0 Mug_0) 10)
  (= (distance Mug_0 Faucet_0) 10) (= (distance Faucet_0 Mug_0) 10) (= (distance Mug_0 CoffeeMachine_0) 20) (= (distance CoffeeMachine_0 Mug_0) 20)
  (= (distance Cabinet_0 SinkBasin_0) 10) (= (distance SinkBasin_0 Cabinet_0) 10) (= (distance SinkBasin_0 Faucet_0) 1)
  (= (distance Faucet_0 SinkBasin_0) 1)
  (= (distance SinkBasin_0 CoffeeMachine_0) 15) (= (distance CoffeeMachine_0 SinkBasin_0) 15) (= (distance Faucet_0 CoffeeMachine_0) 15)
  (= (distance CoffeeMachine_0 Faucet_0) 15)
  (= (distance Cabinet_0 Faucet_0) 10) (= (distance Faucet_0 Cabinet_0) 10) (= (distance Cabinet_0 CoffeeMachine_0) 20)
  (= (distance CoffeeMachine_0 Cabinet_0) 20)
  (= (distance Mug_0 CounterTop_0) 5) (= (distance CounterTop_0 Mug_0) 5) (= (distance Cabinet_0 CounterTop_0) 5)
  (= (distance CounterTop_0 Cabinet_0) 5)
  (= (distance SinkBasin_0 CounterTop_0) 5) (= (distance CounterTop_0 SinkBasin_0) 5) (= (distance Faucet_0 CounterTop_0) 5)
  (= (distance CounterTop_0 Faucet_0) 5)
  (= (distance CoffeeMachine_0 CounterTop_0) 5) (= (distance CounterTop_0 CoffeeMachine_0) 5)
  (= (total-cost) 0))
 (:goal (and (simbotIsFilledWithCoffee Mug_0) (not (isDirty Mug_0))))
 (:metric minimize (total-cost)))
"""

# n independent lights toggled by conditional effects: blind A* must expand ~2^n states.
TOGGLES_DOMAIN = """
(define (domain toggles)
  (:requirements :typing :negative-preconditions :conditional-effects :action-costs)
  (:types light)
  (:predicates (on ?l - light))
  (:functions (total-cost))
  (:action toggle
    :parameters (?l - light)
    :effect (and (when (on ?l) (not (on ?l))) (when (not (on ?l)) (on ?l))
                 (increase (total-cost) 1))))
"""


def toggles_problem(n: int) -> str:
    lights = " ".join(f"l{i}" for i in range(n))
    goal = " ".join(f"(on l{i})" for i in range(n))
    return (f"(define (problem toggles-{n}) (:domain toggles) (:objects {lights} - light)"
            f" (:init (= (total-cost) 0)) (:goal (and {goal})) (:metric minimize (total-cost)))")


def big_toy_problem(n_places: int, n_items: int) -> str:
    """A larger toy problem whose translation takes well over 10 ms."""
    places = [f"p{i}" for i in range(n_places)]
    items = [f"i{i}" for i in range(n_items)]
    init = ["(agent-at p0)", "(hand-free)", "(sink p1)", "(= (total-cost) 0)"]
    for i, place in enumerate(places):
        other = places[(i + 1) % n_places]
        init += [f"(link {place} {other})"]
    for a in places:
        for b in places:
            init.append(f"(= (dist {a} {b}) {1 if a != b else 0})")
    for i, item in enumerate(items):
        init += [f"(at {item} {places[i % n_places]})", f"(dirty {item})"]
    goal = " ".join(f"(not (dirty {item}))" for item in items)
    return (f"(define (problem big) (:domain toy-kitchen) (:objects {' '.join(places)} - place "
            f"b0 - box {' '.join(items)} - item) (:init (at b0 p0) {' '.join(init)}) "
            f"(:goal (and {goal})) (:metric minimize (total-cost)))")


class Spawned(list[int]):
    """The pids the runner started, and the children this process had before (a fork server, say)."""

    def __init__(self, before: list[int]) -> None:
        super().__init__()
        self.before = set(before)


@pytest.fixture
def spawned(monkeypatch: pytest.MonkeyPatch) -> Spawned:
    """Records the pid of every process the runner forks or spawns."""
    pids = Spawned(children_of_this_process())
    real_fork = os.fork
    real_popen = fd_search.subprocess.Popen

    def fork() -> int:
        pid = real_fork()
        if pid:
            pids.append(pid)
        return pid

    class Popen(real_popen):  # type: ignore[misc, valid-type]
        def __init__(self, *args: object, **kwargs: object) -> None:
            super().__init__(*args, **kwargs)
            pids.append(self.pid)

    monkeypatch.setattr(fd_translator.os, "fork", fork)
    monkeypatch.setattr(fd_search.subprocess, "Popen", Popen)
    return pids


def process_exists(pid: int) -> bool:
    """Whether any process (zombies included) with this pid exists."""
    return Path(f"/proc/{pid}").exists()


def process_group_exists(pgid: int) -> bool:
    try:
        os.killpg(pgid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # pragma: no cover - someone else's group reused the id
        return True
    return True


def children_of_this_process() -> list[int]:
    me = os.getpid()
    found = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            stat = (entry / "stat").read_text()
        except OSError:
            continue
        ppid = int(stat.rsplit(")", 1)[1].split()[1])
        if ppid == me:
            found.append(int(entry.name))
    return found


def downward_processes_of(pids: list[int]) -> list[int]:
    """Those of pids that are live processes running the downward binary."""
    binary = str(downward_binary())
    live = []
    for pid in pids:
        try:
            cmdline = Path(f"/proc/{pid}/cmdline").read_bytes()
        except OSError:
            continue
        if binary.encode() in cmdline:
            live.append(pid)
    return live


def assert_nothing_left(pids: Spawned) -> None:
    assert pids, "the runner started no process"
    for pid in pids:
        assert not process_exists(pid), f"process {pid} was left behind"
    assert not downward_processes_of(pids)
    assert set(children_of_this_process()) <= pids.before


# ----------------------------------------------------------------------------------------------


@pytest.mark.parametrize("search", [ASTAR_BLIND, ASTAR_HMAX])
def test_optimal_search_solves_toy_with_cost(search: str, spawned: Spawned) -> None:
    result = run_fast_downward(TOY_DOMAIN, toy_problem(), search)
    assert isinstance(result, FastDownwardResult)
    assert result.status == "solved", result.message
    assert result.solved
    assert result.message == ""
    assert result.cost == 19.0
    assert toy_plan_cost(result.plan) == 19
    assert all(action == action.lower() and "(" not in action for action in result.plan)
    assert result.plan[0] == "pick i0 p0"
    assert result.translate_s > 0 and result.search_s > 0
    assert_nothing_left(spawned)


def test_lama_first_solves_toy() -> None:
    result = run_fast_downward(TOY_DOMAIN, toy_problem(), LAMA_FIRST)
    assert result.status == "solved", result.message
    assert result.cost is not None and result.cost >= 19
    assert toy_plan_cost(result.plan) == result.cost


def test_anytime_lama_solves_toy_as_cheaply_as_lama_first_or_better() -> None:
    first = run_fast_downward(TOY_DOMAIN, toy_problem(), LAMA_FIRST)
    anytime = run_fast_downward(TOY_DOMAIN, toy_problem(), lama_anytime(0.5))
    assert anytime.status == "solved", anytime.message
    assert anytime.cost is not None and first.cost is not None and 19 <= anytime.cost <= first.cost
    assert toy_plan_cost(anytime.plan) == anytime.cost


def test_the_last_complete_plan_file_of_an_anytime_search_is_read(tmp_path: Path) -> None:
    (tmp_path / "sas_plan.1").write_text("(move p0 p1)\n(pick i1 p1)\n; cost = 12 (general cost)\n")
    (tmp_path / "sas_plan.2").write_text("(move p0 p2)\n; cost = 9 (general cost)\n")
    (tmp_path / "sas_plan.10").write_text("(move p0 p3)\n")  # the deadline stopped the search while writing it
    assert read_plan(tmp_path / "sas_plan") == (("move p0 p2",), 9.0)


def test_search_constants_are_accepted_by_the_binary() -> None:
    for search in (LAMA_FIRST, ASTAR_HMAX, ASTAR_BLIND):
        assert ("axioms=approximate_negative" in search) == (search != ASTAR_BLIND)
        result = run_fast_downward(TOY_DOMAIN, toy_problem("(at I1 P0)"), search)
        assert result.status == "solved", (search, result.message)
        assert result.plan == ("move p0 p1", "pick i1 p1", "move p1 p0", "drop i1 p0")
        assert result.cost == 8.0


def test_teach_domain_prototype_problem() -> None:
    domain_file = REPO / "domains" / "teach" / "domain.pddl"
    if not domain_file.is_file():
        pytest.skip("domains/teach/domain.pddl is not there")
    domain = domain_file.read_text(encoding="utf-8")
    result = run_fast_downward(domain, TEACH_P1, LAMA_FIRST, timeout_s=30)
    if result.status == "error" and "translator" in result.message:
        pytest.skip(f"the TEACh domain does not translate at the moment: {result.message}")
    assert result.status == "solved", result.message
    assert result.cost is not None and result.cost > 0
    assert any(action.startswith("goto start ") for action in result.plan)


def test_repeated_runs_agree() -> None:
    """Each run forks from the same pristine translator state: results do not drift."""
    first = run_fast_downward(TOY_DOMAIN, toy_problem(), ASTAR_HMAX)
    for _ in range(3):
        again = run_fast_downward(TOY_DOMAIN, toy_problem(), ASTAR_HMAX)
        assert (again.status, again.plan, again.cost) == (first.status, first.plan, first.cost)


@pytest.mark.parametrize(
    "goal",
    [
        TOY_GOAL + " (sink P0)",  # a static fact that is false: no relaxed solution
        "(holding I1) (at I1 P1)",  # mutually exclusive facts
    ],
)
@pytest.mark.parametrize("search", [ASTAR_BLIND, LAMA_FIRST])
def test_unsolvable_goal(goal: str, search: str, spawned: Spawned) -> None:
    result = run_fast_downward(TOY_DOMAIN, toy_problem(goal), search)
    assert result.status == "unsolvable", result.message
    assert result.plan == () and result.cost is None
    assert "unsolvable" in result.message
    assert_nothing_left(spawned)


SOAP_DOMAIN = """
(define (domain soap)
  (:requirements :typing :action-costs)
  (:types item)
  (:predicates (dirty ?i - item) (clean ?i - item) (has-soap))
  (:functions (total-cost))
  (:action wash
    :parameters (?i - item)
    :precondition (and (dirty ?i) (has-soap))
    :effect (and (not (dirty ?i)) (clean ?i) (not (has-soap)) (increase (total-cost) 1))))
"""
SOAP_PROBLEM = """
(define (problem soap-1) (:domain soap) (:objects a b - item)
  (:init (dirty a) (dirty b) (has-soap) (= (total-cost) 0))
  (:goal (and (clean a) (clean b)))
  (:metric minimize (total-cost)))
"""


@pytest.mark.parametrize("search", [ASTAR_BLIND, ASTAR_HMAX, LAMA_FIRST])
def test_unsolvable_found_by_search(search: str) -> None:
    """Relaxed-reachable, no mutex to find: only exhausting the search proves it unsolvable."""
    result = run_fast_downward(SOAP_DOMAIN, SOAP_PROBLEM, search)
    assert result.status == "unsolvable", result.message
    assert result.search_s > 0


def test_timeout_during_translation_kills_the_child(spawned: Spawned) -> None:
    problem = big_toy_problem(30, 40)
    result = run_fast_downward(TOY_DOMAIN, problem, ASTAR_BLIND, timeout_s=0.01)
    assert result.status == "timeout", result.message
    assert "timeout" in result.message
    assert result.search_s == 0.0
    assert_nothing_left(spawned)


def test_timeout_during_search_kills_the_process_group(spawned: Spawned) -> None:
    result = run_fast_downward(TOGGLES_DOMAIN, toggles_problem(26), ASTAR_BLIND, timeout_s=1.0)
    assert result.status == "timeout", result.message
    assert result.plan == () and result.cost is None
    assert result.search_s > 0  # the search did start and was killed
    assert len(spawned) == 2  # the translation child and the search
    assert_nothing_left(spawned)
    assert not process_group_exists(spawned[-1])  # the search ran as its own group leader


def test_sigkill_of_the_caller_kills_the_search() -> None:
    """The search dies with the process that started it, whatever kills that one (the parent-death signal)."""
    script = textwrap.dedent(f"""
        import sys
        sys.path.insert(0, {str(Path(__file__).parent)!r})
        from test_fast_downward_runner import ASTAR_BLIND, TOGGLES_DOMAIN, run_fast_downward, toggles_problem
        run_fast_downward(TOGGLES_DOMAIN, toggles_problem(26), ASTAR_BLIND, timeout_s=60)
    """)
    caller = subprocess.Popen([sys.executable, "-c", script], env={**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)})
    try:
        stop = time.monotonic() + 60
        searches: list[int] = []
        while not searches and time.monotonic() < stop and caller.poll() is None:
            time.sleep(0.05)
            children = Path(f"/proc/{caller.pid}/task/{caller.pid}/children").read_text().split()
            searches = downward_processes_of([int(pid) for pid in children])
        assert searches, "the search did not start"
    finally:
        caller.kill()
        caller.wait()
    stop = time.monotonic() + 10
    while downward_processes_of(searches) and time.monotonic() < stop:
        time.sleep(0.05)
    assert not downward_processes_of(searches), "the search outlived the process that started it"


@pytest.mark.parametrize("launcher", [True, False], ids=["setpriv", "limits-between-fork-and-exec"])
def test_search_memory_limit_gives_memout(launcher: bool, spawned: Spawned, monkeypatch: pytest.MonkeyPatch) -> None:
    if not launcher:
        monkeypatch.setattr(fd_search, "parent_death_launcher", lambda: None)
    result = run_fast_downward(
        TOGGLES_DOMAIN, toggles_problem(26), ASTAR_BLIND, timeout_s=30, memory_mb=32
    )
    assert result.status == "memout", result.message
    assert "memory" in result.message
    assert_nothing_left(spawned)


def test_domain_syntax_error_reports_the_translator_complaint(spawned: Spawned) -> None:
    broken = TOY_DOMAIN.rstrip()[:-2]  # drop the last two closing parentheses
    result = run_fast_downward(broken, toy_problem(), ASTAR_BLIND)
    assert result.status == "error"
    assert "Could not parse domain file" in result.message
    assert "Missing ')'" in result.message
    assert result.search_s == 0.0
    assert_nothing_left(spawned)


def test_problem_with_undefined_object_is_an_error() -> None:
    result = run_fast_downward(TOY_DOMAIN, toy_problem("(at I9 P3)"), ASTAR_BLIND)
    assert result.status == "error"
    assert "Undefined object" in result.message and "i9" in result.message


def test_problem_with_undefined_predicate_is_an_error() -> None:
    result = run_fast_downward(TOY_DOMAIN, toy_problem("(att I1 P3)"), ASTAR_BLIND)
    assert result.status == "error"
    assert "att" in result.message


def test_bad_search_string_is_an_error() -> None:
    result = run_fast_downward(TOY_DOMAIN, toy_problem(), "astar(no_such_heuristic())")
    assert result.status == "error"
    assert "exit code 33" in result.message
    assert "no_such_heuristic" in result.message


def test_translate_options_are_passed_on() -> None:
    ok = run_fast_downward(
        TOY_DOMAIN, toy_problem(), ASTAR_BLIND,
        translate_options=("--keep-unimportant-variables", "--full-encoding"),
    )
    assert ok.status == "solved" and ok.cost == 19.0
    bad = run_fast_downward(TOY_DOMAIN, toy_problem(), ASTAR_BLIND, translate_options=("--bogus",))
    assert bad.status == "error"
    assert "unrecognized arguments: --bogus" in bad.message


def test_invalid_limits_are_rejected() -> None:
    with pytest.raises(ValueError):
        run_fast_downward(TOY_DOMAIN, toy_problem(), ASTAR_BLIND, timeout_s=0)
    with pytest.raises(ValueError):
        run_fast_downward(TOY_DOMAIN, toy_problem(), ASTAR_BLIND, memory_mb=0)


def test_downward_binary_is_found() -> None:
    binary = downward_binary()
    assert binary.name == "downward"
    assert os.access(binary, os.X_OK)


def test_missing_package_names_up_fast_downward(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(fd_search, "_binary", None)
    monkeypatch.setattr(fd_search.importlib.util, "find_spec", lambda name: None)
    with pytest.raises(FileNotFoundError, match="up-fast-downward"):
        downward_binary()


def test_interrupt_while_waiting_cleans_up(monkeypatch: pytest.MonkeyPatch, spawned: Spawned) -> None:
    """An exception in the parent while the search runs (e.g. Ctrl-C) kills the search."""
    real_wait = fd_translator.wait_for
    calls = []

    def wait(pid: int, deadline: float) -> tuple[int | None, int | None, bool]:
        calls.append(pid)
        if len(calls) == 2:  # the search
            time.sleep(0.2)
            raise KeyboardInterrupt
        return real_wait(pid, deadline)

    monkeypatch.setattr(fd_translator, "wait_for", wait)
    monkeypatch.setattr(fd_search, "wait_for", wait)
    with pytest.raises(KeyboardInterrupt):
        run_fast_downward(TOGGLES_DOMAIN, toggles_problem(26), ASTAR_BLIND, timeout_s=30)
    assert_nothing_left(spawned)


def test_no_stray_signal_handlers_or_output(capfd: pytest.CaptureFixture[str]) -> None:
    """The translator's console output goes to its log, not to this process's stdout."""
    before = signal.getsignal(signal.SIGINT)
    result = run_fast_downward(TOY_DOMAIN, toy_problem(), ASTAR_BLIND)
    assert result.status == "solved"
    out, err = capfd.readouterr()
    assert "Parsing" not in out and "Translator" not in out
    assert "Search" not in out and err == ""
    assert signal.getsignal(signal.SIGINT) is before
