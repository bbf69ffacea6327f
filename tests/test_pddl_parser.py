"""The PDDL parser: the values it builds and the errors (file:line:col, name, hint) it raises."""

from __future__ import annotations

import pytest

from danli_plan.errors import PDDLError, PDDLSyntaxError
from danli_plan.pddl.parser import parse_domain, parse_problem
from danli_plan.pddl.syntax import (
    TRUE,
    And,
    Atom,
    Equals,
    ForallEffect,
    Imply,
    Increase,
    Literal,
    Not,
    Or,
    Quantified,
    When,
)
from tests.helpers.pddl_toy import TOY_DOMAIN

DOMAIN = TOY_DOMAIN

PROBLEM = """(define (problem p1) (:domain toy)
  (:objects kitchen hall - room mug - cup toy1 - ball)
  (:init (at hall) (handempty) (in mug kitchen) (in toy1 hall) (dirty mug)
         (connected hall kitchen)
         (= (distance hall kitchen) 3) (= (distance kitchen hall) 4.5) (= (total-cost) 0))
  (:goal (and (in mug hall) (not (dirty mug)) (wet mug)))
  (:metric minimize (total-cost)))
"""


@pytest.fixture(scope="module")
def domain():
    return parse_domain(DOMAIN, "toy.pddl")


def _domain_error(old: str, new: str, kind: type[Exception] = PDDLError) -> str:
    assert old in DOMAIN, old
    with pytest.raises(kind) as info:
        parse_domain(DOMAIN.replace(old, new, 1), "toy.pddl")
    assert type(info.value) is kind
    return str(info.value)


def _problem_error(domain, old: str, new: str, kind: type[Exception] = PDDLError) -> str:
    assert old in PROBLEM, old
    with pytest.raises(kind) as info:
        parse_problem(PROBLEM.replace(old, new, 1), domain, "p1.pddl")
    assert type(info.value) is kind
    return str(info.value)


# --- domains ---------------------------------------------------------------------------------------


def test_domain_header_and_declarations(domain) -> None:
    assert domain.name == "toy"
    assert domain.source == "toy.pddl"
    assert ":conditional-effects" in domain.requirements and ":action-costs" in domain.requirements
    assert domain.types == {"room": "object", "item": "object", "cup": "item", "ball": "item", "teacup": "cup"}
    assert domain.ancestors("cup") == ["cup", "item", "object"]
    assert domain.ancestors("object") == ["object"]
    assert domain.predicates["in"] == (("?i", "item"), ("?r", "room"))
    assert domain.predicates["handempty"] == ()
    assert domain.functions == {"total-cost": (), "distance": (("?a", "room"), ("?b", "room"))}
    assert list(domain.actions) == ["goto", "pickup", "wash", "soak", "drop", "toggle", "chain", "refresh", "dry-all"]


def test_action_names_are_lowercased_but_keep_their_display_name(domain) -> None:
    goto = domain.actions["goto"]
    assert goto.name == "goto"
    assert goto.display_name == "Goto"
    assert goto.line == 12
    assert domain.actions["pickup"].display_name == "pickup"


def test_precondition_with_negation_equality_and_disjunction(domain) -> None:
    goto = domain.actions["goto"]
    assert goto.parameters == (("?from", "room"), ("?to", "room"))
    assert goto.precondition == And((
        Atom("at", ("?from",)),
        Not(Equals("?from", "?to")),
        Or((Atom("connected", ("?from", "?to")), Atom("connected", ("?to", "?from")))),
    ))
    assert goto.effects == (
        Literal(Atom("at", ("?from",)), negated=True),
        Literal(Atom("at", ("?to",))),
        Increase("total-cost", Atom("distance", ("?from", "?to"))),
    )


def test_conditional_effect_and_numeric_cost(domain) -> None:
    pickup = domain.actions["pickup"]
    assert When(Atom("dirty", ("?i",)), (Literal(Atom("wet", ("?i",))),)) in pickup.effects
    assert Increase("total-cost", 1.0) in pickup.effects
    assert isinstance(pickup.effects[-1].amount, float)


def test_quantified_precondition_and_forall_effect(domain) -> None:
    wash = domain.actions["wash"]
    assert wash.precondition.parts[1] == Quantified("exists", (("?c", "cup"),), Atom("in", ("?c", "?r")))
    assert wash.effects[0] == ForallEffect((("?c", "cup"),), (
        When(Atom("in", ("?c", "?r")), (Literal(Atom("dirty", ("?c",)), negated=True), Literal(Atom("wet", ("?c",))))),
    ))
    assert wash.effects[1] == Increase("total-cost", 2.5)
    soak = domain.actions["soak"]
    assert soak.parameters == ()
    assert soak.precondition == Quantified("forall", (("?i", "item"),),
                                           Imply(Atom("dirty", ("?i",)), Not(Atom("holding", ("?i",)))))
    assert soak.effects == (ForallEffect((("?i", "item"),), (Literal(Atom("wet", ("?i",))),)),)


def test_missing_precondition_and_effect_and_empty_and() -> None:
    d = parse_domain("(define (domain m) (:predicates (p)) (:action a) (:action b :parameters () :precondition () :effect (and)))")
    assert d.actions["a"].precondition == TRUE and d.actions["a"].effects == ()
    assert d.actions["b"].precondition == TRUE and d.actions["b"].effects == ()


def test_untyped_names_are_objects_and_constants_are_usable() -> None:
    d = parse_domain("""(define (domain c)
      (:types box)
      (:constants lid - box origin)
      (:predicates (on ?x ?y) (open ?b - box))
      (:action close :parameters (?b - box) :precondition (on lid ?b) :effect (not (open ?b))))""")
    assert d.types == {"box": "object"}
    assert d.constants == {"lid": "box", "origin": "object"}
    assert d.predicates["on"] == (("?x", "object"), ("?y", "object"))
    assert d.actions["close"].precondition == Atom("on", ("lid", "?b"))


def test_keywords_and_names_are_case_insensitive() -> None:
    d = parse_domain("(DEFINE (DOMAIN Up) (:PREDICATES (P ?X)) (:ACTION Do :PARAMETERS (?X) :EFFECT (P ?x)))")
    assert d.name == "up"
    assert d.actions["do"].effects == (Literal(Atom("p", ("?x",))),)


def test_undeclared_predicate_with_hint() -> None:
    message = _domain_error("(at ?from) (not", "(att ?from) (not")
    assert message == "toy.pddl:14:25: undeclared predicate `att` (did you mean `at`?)"


def test_unknown_variable_with_hint() -> None:
    message = _domain_error("(at ?to) (increase", "(at ?too) (increase")
    assert message == "toy.pddl:15:39: unknown variable `?too` (did you mean `?to`?)"


def test_predicate_arity_mismatch() -> None:
    message = _domain_error("(at ?to) (increase", "(at ?to ?from) (increase")
    assert message == "toy.pddl:15:35: predicate `at` takes 1 argument(s), found 2"


def test_undeclared_type_with_hint() -> None:
    message = _domain_error("(holding ?i - item)", "(holding ?i - iten)")
    assert message == "toy.pddl:9:70: undeclared type `iten` (did you mean `item`?)"


def test_undeclared_parameter_type_without_a_close_name() -> None:
    message = _domain_error("(?r - room)\n    :precondition (and (at ?r) (exists",
                            "(?r - zzzz)\n    :precondition (and (at ?r) (exists")
    assert message.startswith("toy.pddl:")
    assert message.endswith("undeclared type `zzzz`")


def test_undeclared_object_in_a_domain() -> None:
    message = _domain_error("(not (= ?from ?to))", "(not (= ?from kitchen))")
    assert message == "toy.pddl:14:49: undeclared object or constant `kitchen`"


def test_undeclared_function_in_a_cost_with_hint() -> None:
    message = _domain_error("(distance ?from ?to)", "(distanse ?from ?to)")
    assert message == "toy.pddl:15:67: undeclared function `distanse` (did you mean `distance`?)"


def test_function_term_arity_mismatch_in_a_cost() -> None:
    _domain_error("(distance ?from ?to)", "(distance ?from)")


def test_type_with_two_parents() -> None:
    message = _domain_error("teacup - cup)", "teacup - cup cup - room)")
    assert message.startswith("toy.pddl:5:3: type `cup` has two parents, `item` and `room`")
    assert "single-inheritance" in message


def test_type_cycle() -> None:
    with pytest.raises(PDDLError) as info:
        parse_domain("(define (domain x) (:types a - b b - a))", "cyc.pddl")
    message = str(info.value)
    assert message.startswith("cyc.pddl:")
    assert "type `a` is its own ancestor" in message and "cycle" in message


def test_type_that_is_its_own_parent() -> None:
    with pytest.raises(PDDLError, match=r"type `a` is its own ancestor"):
        parse_domain("(define (domain x) (:types a - a))", "cyc.pddl")


def test_type_cycle_names_line_and_column() -> None:
    with pytest.raises(PDDLError, match=r"^cyc\.pddl:\d+:\d+: "):
        parse_domain("(define (domain x) (:types a - b b - a))", "cyc.pddl")


@pytest.mark.parametrize("old, new, expected", [
    ("(increase (total-cost) 1)", "(decrease (total-cost) 1)",
     "toy.pddl:20:18: expected an `increase (total-cost)` cost effect, found `decrease`: numeric effects are not supported"),
])
def test_unsupported_numeric_effect(old: str, new: str, expected: str) -> None:
    assert _domain_error(old, new) == expected


@pytest.mark.parametrize("old, new, expected", [
    ("(increase (total-cost) 1)", "(increase (total-cost) x1)", "toy.pddl:20:41: expected a number or a function term, found `x1`"),
    ("(:action soak", "(:action soak :cost 3", "toy.pddl:26:3: unknown field `:cost` in action `soak`"),
    ("(:action soak", "(:acton soak", "toy.pddl:26:3: expected a domain section (:requirements, :types, :constants, "
                                       ":predicates, :functions, :action), found `:acton`"),
    ("(?i - item ?r - room)", "(?i - (either cup ball) ?r - room)",
     "toy.pddl:17:23: expected a type name after `-`, found a list (`either` types are not supported)"),
    ("(?i - item ?r - room)", "(?i - item ?r -)", "toy.pddl:17:31: expected a type after `-`, found the end of the list"),
    ("(not (handempty))", "(not (handempty) (at ?r))", "toy.pddl:19:31: `not` takes 1 argument(s), found 2"),
    ("(define (domain toy)", "(define (problem toy)", "toy.pddl:2:9: expected `(domain NAME)`"),
])
def test_syntax_errors(old: str, new: str, expected: str) -> None:
    assert _domain_error(old, new, PDDLSyntaxError) == expected


def test_not_a_define() -> None:
    with pytest.raises(PDDLSyntaxError, match=r"^s\.pddl:1:1: expected `\(define \.\.\.\)`$"):
        parse_domain("(defin (domain x))", "s.pddl")


def test_more_than_one_top_level_expression() -> None:
    with pytest.raises(PDDLSyntaxError) as info:
        parse_domain("(define (domain a)) (define (domain b))", "s.pddl")
    assert str(info.value) == "s.pddl:1:1: expected exactly one `(define ...)`, found 2 top-level expressions"


def test_unbalanced_domain_text() -> None:
    with pytest.raises(PDDLSyntaxError, match=r"^toy\.pddl:2:1: expected `\)` to close this `\(`"):
        parse_domain(DOMAIN.rstrip().removesuffix(")"), "toy.pddl")


def test_empty_section_is_a_syntax_error() -> None:
    with pytest.raises(PDDLSyntaxError, match=r"^s\.pddl:1:20: "):
        parse_domain("(define (domain x) ())", "s.pddl")


def test_action_without_a_name_is_a_syntax_error() -> None:
    with pytest.raises(PDDLSyntaxError, match=r"^s\.pddl:1:20: "):
        parse_domain("(define (domain x) (:action))", "s.pddl")


# --- problems --------------------------------------------------------------------------------------


def test_problem_values(domain) -> None:
    p = parse_problem(PROBLEM, domain, "p1.pddl")
    assert p.name == "p1" and p.domain == "toy"
    assert p.objects == {"kitchen": "room", "hall": "room", "mug": "cup", "toy1": "ball"}
    assert p.init == frozenset({
        Atom("at", ("hall",)), Atom("handempty", ()), Atom("in", ("mug", "kitchen")), Atom("in", ("toy1", "hall")),
        Atom("dirty", ("mug",)), Atom("connected", ("hall", "kitchen")),
    })
    assert p.numeric == {Atom("distance", ("hall", "kitchen")): 3.0, Atom("distance", ("kitchen", "hall")): 4.5,
                         Atom("total-cost", ()): 0.0}
    assert p.goal == And((Atom("in", ("mug", "hall")), Not(Atom("dirty", ("mug",))), Atom("wet", ("mug",))))
    assert p.metric == "total-cost"


def test_problem_names_are_case_insensitive_and_sections_optional(domain) -> None:
    p = parse_problem("(DEFINE (PROBLEM Q) (:DOMAIN Toy) (:OBJECTS Hall - ROOM) (:INIT (AT Hall)))", domain)
    assert p.name == "q" and p.objects == {"hall": "room"}
    assert p.init == frozenset({Atom("at", ("hall",))})
    assert p.goal == TRUE and p.metric is None and p.numeric == {}


def test_quantified_goal(domain) -> None:
    p = parse_problem("(define (problem q) (:domain toy) (:objects k - room)"
                      " (:goal (forall (?i - item) (exists (?r - room) (in ?i ?r)))))", domain)
    assert p.goal == Quantified("forall", (("?i", "item"),), Quantified("exists", (("?r", "room"),), Atom("in", ("?i", "?r"))))


def test_undeclared_object_with_hint(domain) -> None:
    assert _problem_error(domain, "(in toy1 hall)", "(in toy2 hall)") == \
        "p1.pddl:3:53: undeclared object or constant `toy2` (did you mean `toy1`?)"


def test_undeclared_predicate_in_init_with_hint(domain) -> None:
    assert _problem_error(domain, "(handempty)", "(hand-empty)") == \
        "p1.pddl:3:21: undeclared predicate `hand-empty` (did you mean `handempty`?)"


def test_arity_mismatch_in_init(domain) -> None:
    assert _problem_error(domain, "(dirty mug)", "(dirty mug hall)") == "p1.pddl:3:64: predicate `dirty` takes 1 argument(s), found 2"


def test_undeclared_object_type_with_hint(domain) -> None:
    assert _problem_error(domain, "mug - cup", "mug - cupp") == "p1.pddl:2:39: undeclared type `cupp` (did you mean `cup`?)"


def test_wrong_domain_name(domain) -> None:
    assert _problem_error(domain, "(:domain toy)", "(:domain toys)") == "p1.pddl:1:22: expected domain `toy`, found `toys`"


def test_undeclared_function_in_init_with_hint(domain) -> None:
    assert _problem_error(domain, "(= (total-cost) 0)", "(= (total-kost) 0)") == \
        "p1.pddl:5:75: undeclared function `total-kost` (did you mean `total-cost`?)"


def test_function_arity_mismatch_in_init(domain) -> None:
    _problem_error(domain, "(= (distance hall kitchen) 3)", "(= (distance hall) 3)")


def test_unknown_variable_in_goal(domain) -> None:
    assert _problem_error(domain, "(wet mug)", "(wet ?m)") == "p1.pddl:6:52: unknown variable `?m`"


@pytest.mark.parametrize("old, new, expected", [
    ("(= (total-cost) 0)", "(= (total-cost) zero)", "p1.pddl:5:88: expected a number, found `zero`"),
    ("(:metric minimize (total-cost))", "(:metric maximize (total-cost))", "p1.pddl:7:3: expected `(:metric minimize (total-cost))`"),
    ("(:goal", "(:goals", "p1.pddl:6:3: expected a problem section (:domain, :objects, :init, :goal, :metric), found `:goals`"),
])
def test_problem_syntax_errors(domain, old: str, new: str, expected: str) -> None:
    assert _problem_error(domain, old, new, PDDLSyntaxError) == expected


def test_empty_goal_is_a_syntax_error(domain) -> None:
    with pytest.raises(PDDLSyntaxError, match=r"^p\.pddl:1:35: "):
        parse_problem("(define (problem q) (:domain toy) (:goal))", domain, "p.pddl")
