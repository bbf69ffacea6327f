"""Sequential ADL semantics: formulas in a state, conditional and universal effects, costs."""

from __future__ import annotations

import pytest

from danli_plan.pddl.parser import parse_domain, parse_problem
from danli_plan.pddl.semantics import World, ground_formula
from danli_plan.pddl.syntax import TRUE, And, Atom, Equals, Imply, Not, Or, Quantified
from tests.helpers.pddl_toy import TOY_DOMAIN

DOMAIN = TOY_DOMAIN

PROBLEM = """(define (problem p1) (:domain toy)
  (:objects kitchen hall - room mug - cup fine - teacup toy1 - ball)
  (:init (at hall) (handempty) (in mug kitchen) (in fine kitchen) (in toy1 kitchen) (dirty mug) (dirty fine)
         (dirty toy1) (connected hall kitchen) (= (distance hall kitchen) 3))
  (:goal (in mug hall)))
"""


@pytest.fixture(scope="module")
def domain():
    return parse_domain(DOMAIN, "toy.pddl")


@pytest.fixture(scope="module")
def problem(domain):
    return parse_problem(PROBLEM, domain, "p1.pddl")


@pytest.fixture(scope="module")
def world(domain, problem) -> World:
    return World(domain, problem)


def A(predicate: str, *args: str) -> Atom:
    return Atom(predicate, args)


# --- objects and types -----------------------------------------------------------------------------


def test_objects_by_type_include_subtypes_and_constants(world: World) -> None:
    assert sorted(world.objects_of("cup")) == ["fine", "mug"]
    assert sorted(world.objects_of("item")) == ["fine", "mug", "toy1"]
    assert sorted(world.objects_of("room")) == ["hall", "kitchen", "sink"]
    assert world.objects_of("teacup") == ["fine"]
    assert len(world.objects_of("object")) == 6
    assert world.objects_of("nosuchtype") == []


def test_is_a(world: World) -> None:
    assert world.is_a("fine", "cup") and world.is_a("fine", "item") and world.is_a("fine", "object")
    assert not world.is_a("toy1", "cup")
    assert not world.is_a("ghost", "object")


# --- formulas --------------------------------------------------------------------------------------


def test_atoms_are_looked_up_under_the_binding(world: World, problem) -> None:
    s = problem.init
    assert world.holds(A("at", "?r"), s, {"?r": "hall"})
    assert not world.holds(A("at", "?r"), s, {"?r": "kitchen"})
    assert world.holds(A("handempty"), s, {})


def test_connectives(world: World, problem) -> None:
    s = problem.init
    assert world.holds(TRUE, s, {})
    assert not world.holds(Or(()), s, {})
    assert world.holds(Not(A("holding", "mug")), s, {})
    assert world.holds(Or((A("holding", "mug"), A("at", "hall"))), s, {})
    assert not world.holds(And((A("holding", "mug"), A("at", "hall"))), s, {})
    assert world.holds(Imply(A("holding", "mug"), A("wet", "mug")), s, {})  # false antecedent
    assert not world.holds(Imply(A("at", "hall"), A("wet", "mug")), s, {})


def test_equality_of_variables_and_objects(world: World, problem) -> None:
    s = problem.init
    assert world.holds(Equals("?a", "?b"), s, {"?a": "hall", "?b": "hall"})
    assert not world.holds(Equals("?a", "?b"), s, {"?a": "hall", "?b": "kitchen"})
    assert world.holds(Equals("?a", "kitchen"), s, {"?a": "kitchen"})
    assert world.holds(Not(Equals("mug", "fine")), s, {})


def test_exists_ranges_over_subtypes(world: World, problem) -> None:
    s = problem.init
    assert world.holds(Quantified("exists", (("?c", "cup"),), A("in", "?c", "kitchen")), s, {})
    assert not world.holds(Quantified("exists", (("?c", "cup"),), A("in", "?c", "hall")), s, {})
    assert world.holds(Quantified("exists", (("?t", "teacup"),), A("dirty", "?t")), s, {})
    # the outer binding is visible inside the quantifier
    assert world.holds(Quantified("exists", (("?c", "cup"),), A("in", "?c", "?r")), s, {"?r": "kitchen"})
    assert not world.holds(Quantified("exists", (("?c", "cup"),), A("in", "?c", "?r")), s, {"?r": "hall"})


def test_forall_ranges_over_subtypes(world: World, problem) -> None:
    s = problem.init
    assert world.holds(Quantified("forall", (("?i", "item"),), A("dirty", "?i")), s, {})
    assert world.holds(Quantified("forall", (("?i", "item"),), A("in", "?i", "kitchen")), s, {})
    without_toy = s - {A("dirty", "toy1")}
    assert not world.holds(Quantified("forall", (("?i", "item"),), A("dirty", "?i")), without_toy, {})
    assert world.holds(Quantified("forall", (("?c", "cup"),), A("dirty", "?c")), without_toy, {})


def test_quantifiers_over_an_empty_type(domain) -> None:
    empty = World(domain, parse_problem("(define (problem e) (:domain toy))", domain))
    assert empty.holds(Quantified("forall", (("?i", "item"),), A("dirty", "?i")), frozenset(), {})
    assert not empty.holds(Quantified("exists", (("?i", "item"),), TRUE), frozenset(), {})


def test_nested_quantifiers_with_several_variables(world: World, problem) -> None:
    s = problem.init
    # every item is in some room; there are two distinct cups in one room
    every_item_placed = Quantified("forall", (("?i", "item"),), Quantified("exists", (("?r", "room"),), A("in", "?i", "?r")))
    assert world.holds(every_item_placed, s, {})
    two_cups = Quantified("exists", (("?a", "cup"), ("?b", "cup"), ("?r", "room")),
                          And((Not(Equals("?a", "?b")), A("in", "?a", "?r"), A("in", "?b", "?r"))))
    assert world.holds(two_cups, s, {})
    assert not world.holds(two_cups, s - {A("in", "fine", "kitchen")}, {})


def test_bindings_enumerates_every_satisfying_extension(world: World, problem) -> None:
    found = list(world.bindings((("?c", "cup"), ("?r", "room")), A("in", "?c", "?r"), problem.init, {"?k": "x"}))
    assert sorted((b["?c"], b["?r"]) for b in found) == [("fine", "kitchen"), ("mug", "kitchen")]
    assert all(b["?k"] == "x" for b in found)
    assert list(world.bindings((), A("at", "hall"), problem.init, {"?k": "x"})) == [{"?k": "x"}]
    assert list(world.bindings((), A("at", "kitchen"), problem.init, {})) == []


def test_bindings_with_a_conjunction_and_a_variable_free_part(world: World, problem) -> None:
    cond = And((A("handempty"), A("dirty", "?i"), Not(A("in", "?i", "hall"))))
    assert sorted(b["?i"] for b in world.bindings((("?i", "item"),), cond, problem.init, {})) == ["fine", "mug", "toy1"]
    assert list(world.bindings((("?i", "item"),), cond, problem.init - {A("handempty")}, {})) == []


def test_first_false_names_the_failing_conjunct(world: World, problem) -> None:
    s = problem.init
    f = And((A("at", "?r"), And((A("handempty"), A("dirty", "?i"))), A("wet", "?i")))
    assert world.first_false(f, s, {"?r": "hall", "?i": "mug"}) == A("wet", "?i")
    assert world.first_false(f, s, {"?r": "kitchen", "?i": "mug"}) == A("at", "?r")
    assert world.first_false(f, s - {A("handempty")}, {"?r": "hall", "?i": "mug"}) == A("handempty")
    disjunction = Or((A("wet", "mug"), A("holding", "mug")))
    assert world.first_false(disjunction, s, {}) == disjunction
    assert world.first_false(TRUE, s, {}) is None
    assert world.first_false(A("at", "hall"), s, {}) is None


def test_ground_formula_substitutes_bound_variables() -> None:
    f = And((A("in", "?c", "?r"), Not(Equals("?c", "mug")), Quantified("exists", (("?x", "room"),), A("connected", "?r", "?x"))))
    assert ground_formula(f, {"?c": "fine", "?r": "hall"}) == And((
        A("in", "fine", "hall"), Not(Equals("fine", "mug")), Quantified("exists", (("?x", "room"),), A("connected", "hall", "?x"))))


# --- effects ---------------------------------------------------------------------------------------


def test_simple_effects_and_a_cost_from_a_numeric_function(domain, world: World, problem) -> None:
    state, cost = world.apply(domain.actions["goto"], {"?from": "hall", "?to": "kitchen"}, problem.init)
    assert A("at", "kitchen") in state and A("at", "hall") not in state
    assert cost == 3.0
    assert state - {A("at", "kitchen")} == problem.init - {A("at", "hall")}


def test_apply_does_not_change_the_old_state(domain, world: World, problem) -> None:
    before = set(problem.init)
    world.apply(domain.actions["goto"], {"?from": "hall", "?to": "kitchen"}, problem.init)
    assert set(problem.init) == before


def test_conditional_effect_fires_only_when_its_condition_holds(domain, world: World, problem) -> None:
    pickup = domain.actions["pickup"]
    state, cost = world.apply(pickup, {"?i": "mug", "?r": "kitchen"}, problem.init)
    assert A("wet", "mug") in state and A("holding", "mug") in state
    assert A("handempty") not in state and A("in", "mug", "kitchen") not in state
    assert cost == 1.0
    clean = problem.init - {A("dirty", "mug")}
    state, _ = world.apply(pickup, {"?i": "mug", "?r": "kitchen"}, clean)
    assert A("wet", "mug") not in state


def test_conditions_are_read_in_the_old_state(domain, world: World) -> None:
    toggle = domain.actions["toggle"]
    lit, cost = world.apply(toggle, {"?r": "hall"}, frozenset())
    assert lit == frozenset({A("lit", "hall")})
    assert cost == 0.0
    dark, _ = world.apply(toggle, {"?r": "hall"}, lit)
    assert dark == frozenset()
    # (flag) is added by the same action, but the `when (flag)` reads the state before it
    state, _ = world.apply(domain.actions["chain"], {}, frozenset())
    assert state == frozenset({A("flag")})
    state, _ = world.apply(domain.actions["chain"], {}, state)
    assert state == frozenset({A("flag"), A("handempty")})


def test_an_atom_both_deleted_and_added_ends_true(domain, world: World) -> None:
    refresh = domain.actions["refresh"]
    assert world.apply(refresh, {}, frozenset())[0] == frozenset({A("handempty")})
    assert world.apply(refresh, {}, frozenset({A("handempty")}))[0] == frozenset({A("handempty")})
    # through parameters: (not (at ?from)) (at ?to) with ?from = ?to keeps the agent where it is
    state, _ = world.apply(domain.actions["goto"], {"?from": "hall", "?to": "hall"}, frozenset({A("at", "hall")}))
    assert state == frozenset({A("at", "hall")})


def test_forall_when_effect_over_typed_objects_and_subtypes(domain, world: World, problem) -> None:
    state, cost = world.apply(domain.actions["wash"], {"?r": "kitchen"}, problem.init)
    # both cups (mug, and the teacup `fine` of a subtype) in the kitchen are cleaned; the ball is not a cup
    assert A("dirty", "mug") not in state and A("dirty", "fine") not in state
    assert A("wet", "mug") in state and A("wet", "fine") in state
    assert A("dirty", "toy1") in state and A("wet", "toy1") not in state
    assert cost == 2.5
    unchanged, _ = world.apply(domain.actions["wash"], {"?r": "hall"}, problem.init)
    assert unchanged == problem.init


def test_forall_effect_without_a_condition_covers_every_object_of_the_type(domain, world: World, problem) -> None:
    state, cost = world.apply(domain.actions["soak"], {}, problem.init)
    assert state - problem.init == {A("wet", "mug"), A("wet", "fine"), A("wet", "toy1")}
    assert cost == 0.0


def test_forall_with_several_conditional_effects_reads_the_old_state(domain, world: World, problem) -> None:
    start = (problem.init - {A("dirty", "mug"), A("dirty", "fine"), A("dirty", "toy1")}) | {A("wet", "mug"), A("wet", "toy1")}
    state, cost = world.apply(domain.actions["dry-all"], {"?r": "kitchen"}, start)
    assert cost == 3.0  # two increases add up
    # both items in the kitchen dry, and those that were wet before become dirty
    assert {a for a in state if a.predicate == "wet"} == set()
    assert {a for a in state if a.predicate == "dirty"} == {A("dirty", "mug"), A("dirty", "toy1")}

