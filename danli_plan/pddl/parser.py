"""Parse PDDL domains and problems into `syntax` values, with errors that point at file:line:col."""

from __future__ import annotations

from collections.abc import Iterator

from danli_plan.errors import PDDLError, PDDLSyntaxError, did_you_mean
from danli_plan.pddl.sexpr import SExpr, SList, Symbol, read, where
from danli_plan.pddl.syntax import (
    TRUE,
    Action,
    And,
    Atom,
    Domain,
    Effect,
    Equals,
    ForallEffect,
    Formula,
    Imply,
    Increase,
    Literal,
    Not,
    Or,
    Problem,
    Quantified,
    Typed,
    When,
)


class _Reader:
    """Parsing state shared by the helpers: the source name and the declarations seen so far."""

    def __init__(self, source: str) -> None:
        self.source = source
        self.predicates: dict[str, Typed] = {}
        self.functions: dict[str, Typed] = {}
        self.types: set[str] = {"object"}
        self.parents: dict[str, str] = {}
        self.constants: dict[str, str] = {}

    def fail(self, node: SExpr, message: str) -> PDDLSyntaxError:
        return PDDLSyntaxError(f"{where(self.source, node)}: {message}")

    def bad(self, node: SExpr, message: str) -> PDDLError:
        return PDDLError(f"{where(self.source, node)}: {message}")

    def symbol(self, node: SExpr, what: str) -> str:
        if not isinstance(node, Symbol):
            raise self.fail(node, f"expected {what}, found a parenthesised list")
        return node.text

    def head(self, node: SList, what: str) -> str:
        """The first symbol of a list (`(pickup ...)`: `pickup`); an empty list `()` is an error."""
        if not node.items:
            raise self.fail(node, f"expected {what}, found `()`")
        return self.symbol(node.items[0], what)

    def slist(self, node: SExpr, what: str) -> SList:
        if not isinstance(node, SList):
            raise self.fail(node, f"expected {what}, found `{node}`")
        return node

    def typed_list(self, nodes: tuple[SExpr, ...], what: str, check_types: bool = True) -> Typed:
        """`a b - t c` -> ((a, t), (b, t), (c, object))."""
        result: list[tuple[str, str]] = []
        pending: list[Symbol] = []
        items = iter(nodes)
        for node in items:
            name = self.symbol(node, what)
            if name == "-":
                type_node = next(items, None)
                if type_node is None:
                    raise self.fail(node, "expected a type after `-`, found the end of the list")
                if isinstance(type_node, SList):
                    raise self.fail(type_node, "expected a type name after `-`, found a list (`either` types are not supported)")
                if check_types and type_node.text not in self.types:
                    raise self.bad(type_node, f"undeclared type `{type_node.text}`{did_you_mean(type_node.text, self.types)}")
                result.extend((p.text, type_node.text) for p in pending)
                pending = []
            else:
                pending.append(node)  # type: ignore[arg-type]
        result.extend((p.text, "object") for p in pending)
        return tuple(result)

    def atom(self, node: SList, variables: dict[str, str], objects: dict[str, str]) -> Atom:
        head = self.head(node, "a predicate name")
        if head not in self.predicates:
            hint = did_you_mean(head, self.predicates) or " (declare it in the domain's `:predicates`; danli does not accept undeclared predicates)"
            raise self.bad(node.items[0], f"undeclared predicate `{head}`{hint}")
        args = tuple(self.term(a, variables, objects) for a in node.items[1:])
        expected = len(self.predicates[head])
        if len(args) != expected:
            raise self.bad(node, f"predicate `{head}` takes {expected} argument(s), found {len(args)}")
        for arg, item, (param, wanted) in zip(args, node.items[1:], self.predicates[head], strict=False):
            found = variables.get(arg) or objects.get(arg) or self.constants.get(arg)
            if found and not self.is_subtype(found, wanted):
                raise self.bad(item, f"argument `{arg}` of `{head}` is a `{found}`, expected a `{wanted}` (its parameter {param})")
        return Atom(head, args)

    def is_subtype(self, type_name: str, ancestor: str) -> bool:
        seen = set()
        while type_name not in seen:
            if type_name == ancestor or ancestor == "object":
                return True
            seen.add(type_name)
            type_name = self.parents.get(type_name, "object")
        return False

    def term(self, node: SExpr, variables: dict[str, str], objects: dict[str, str]) -> str:
        name = self.symbol(node, "a variable or object")
        if name.startswith("?"):
            if name not in variables:
                raise self.bad(node, f"unknown variable `{name}`{did_you_mean(name, variables)}")
        elif name not in objects and name not in self.constants:
            raise self.bad(node, f"undeclared object or constant `{name}`{did_you_mean(name, [*objects, *self.constants])}")
        return name

    def formula(self, node: SExpr, variables: dict[str, str], objects: dict[str, str]) -> Formula:
        lst = self.slist(node, "a formula in parentheses")
        if not lst.items:
            return TRUE
        head = self.head(lst, "a connective or predicate")
        rest = lst.items[1:]
        if head == "and":
            return And(tuple(self.formula(p, variables, objects) for p in rest))
        if head == "or":
            return Or(tuple(self.formula(p, variables, objects) for p in rest))
        if head == "not":
            self.arity(lst, 1)
            return Not(self.formula(rest[0], variables, objects))
        if head == "imply":
            self.arity(lst, 2)
            return Imply(self.formula(rest[0], variables, objects), self.formula(rest[1], variables, objects))
        if head == "=":
            self.arity(lst, 2)
            return Equals(self.term(rest[0], variables, objects), self.term(rest[1], variables, objects))
        if head in ("forall", "exists"):
            self.arity(lst, 2)
            bound = self.typed_list(self.slist(rest[0], "a variable list").items, "a variable")
            inner = {**variables, **dict(bound)}
            return Quantified(head, bound, self.formula(rest[1], inner, objects))
        return self.atom(lst, variables, objects)

    def arity(self, lst: SList, count: int) -> None:
        if len(lst.items) - 1 != count:
            raise self.fail(lst, f"`{lst.items[0]}` takes {count} argument(s), found {len(lst.items) - 1}")

    def effects(self, node: SExpr, variables: dict[str, str]) -> tuple[Effect, ...]:
        lst = self.slist(node, "an effect in parentheses")
        if not lst.items:
            return ()
        head = self.head(lst, "an effect")
        rest = lst.items[1:]
        if head == "and":
            return tuple(e for part in rest for e in self.effects(part, variables))
        if head == "not":
            self.arity(lst, 1)
            return (Literal(self.atom(self.slist(rest[0], "an atom"), variables, {}), negated=True),)
        if head == "when":
            self.arity(lst, 2)
            return (When(self.formula(rest[0], variables, {}), self.effects(rest[1], variables)),)
        if head == "forall":
            self.arity(lst, 2)
            bound = self.typed_list(self.slist(rest[0], "a variable list").items, "a variable")
            return (ForallEffect(bound, self.effects(rest[1], {**variables, **dict(bound)})),)
        if head == "increase":
            self.arity(lst, 2)
            fluent = self.slist(rest[0], "a numeric fluent")
            return (Increase(self.head(fluent, "a function name"), self.amount(rest[1], variables)),)
        if head in ("decrease", "assign", "scale-up", "scale-down"):
            raise self.bad(lst, f"expected an `increase (total-cost)` cost effect, found `{head}`: numeric effects are not supported")
        return (Literal(self.atom(lst, variables, {})),)

    def amount(self, node: SExpr, variables: dict[str, str]) -> float | Atom:
        if isinstance(node, Symbol):
            try:
                return float(node.text)
            except ValueError:
                raise self.fail(node, f"expected a number or a function term, found `{node.text}`") from None
        name = self.head(node, "a function name")
        if name not in self.functions:
            raise self.bad(node, f"undeclared function `{name}`{did_you_mean(name, self.functions)}")
        args = tuple(self.term(a, variables, {}) for a in node.items[1:])
        self.function_arity(node, name, len(args))
        return Atom(name, args)

    def function_arity(self, node: SExpr, name: str, found: int) -> None:
        expected = len(self.functions[name])
        if found != expected:
            raise self.bad(node, f"function `{name}` takes {expected} argument(s), found {found}")


def _sections(root: SList, reader: _Reader, kind: str) -> tuple[str, Iterator[SList]]:
    """Check `(define (kind name) ...)` and return the name and the sections."""
    if not root.items or reader.head(root, "`define`") != "define":
        raise reader.fail(root, "expected `(define ...)`")
    if len(root.items) < 2:
        raise reader.fail(root, f"expected `({kind} NAME)` after `define`")
    header = reader.slist(root.items[1], f"`({kind} NAME)`")
    if len(header.items) != 2 or reader.head(header, kind) != kind:
        raise reader.fail(header, f"expected `({kind} NAME)`")
    return reader.symbol(header.items[1], "a name"), (reader.slist(s, "a section such as `(:action ...)`") for s in root.items[2:])


def _keyword(section: SList, reader: _Reader) -> str:
    if not section.items:
        raise reader.fail(section, "expected a section such as `(:action ...)`, found `()`")
    return reader.head(section, "a section keyword")


def _single_root(text: str, source: str) -> SList:
    nodes = read(text, source)
    if len(nodes) != 1 or not isinstance(nodes[0], SList):
        raise PDDLSyntaxError(f"{source}:1:1: expected exactly one `(define ...)`, found {len(nodes)} top-level expressions")
    return nodes[0]


def parse_domain(text: str, source: str = "<domain>") -> Domain:
    """Parse a domain; raises PDDLSyntaxError or PDDLError naming file:line:col."""
    reader = _Reader(source)
    name, sections = _sections(_single_root(text, source), reader, "domain")
    requirements: tuple[str, ...] = ()
    types: dict[str, str] = {}
    actions: dict[str, Action] = {}
    type_nodes: dict[str, SExpr] = {}
    locations: dict[str, tuple[int, int]] = {}
    for section in sections:
        key = _keyword(section, reader)
        body = section.items[1:]
        if key == ":requirements":
            requirements = tuple(reader.symbol(r, "a requirement") for r in body)
        elif key == ":types":
            for child, parent in reader.typed_list(body, "a type", check_types=False):
                if child in types and types[child] != parent:
                    raise reader.bad(section, f"type `{child}` has two parents, `{types[child]}` and `{parent}`: expected a "
                                     f"single-inheritance tree; rewrite: keep `{child} - {types[child]}` and declare a static "
                                     f"predicate `(is{parent.capitalize()} ?x - {child})` that the problem states for each {child}")
                if child != "object":
                    types[child] = parent
                    type_nodes.setdefault(child, section)
            reader.types |= set(types) | set(types.values())
            reader.parents = types
        elif key == ":constants":
            reader.constants.update(reader.typed_list(body, "a constant"))
        elif key == ":predicates":
            for decl in body:
                lst = reader.slist(decl, "a predicate declaration `(name ?x - type ...)`")
                if not lst.items:
                    raise reader.fail(lst, "expected a predicate declaration `(name ?x - type ...)`, found `()`")
                predicate = reader.head(lst, "a predicate name")
                reader.predicates[predicate] = reader.typed_list(lst.items[1:], "a parameter")
                locations[predicate] = (lst.line, lst.col)
        elif key == ":functions":
            for decl in body:
                if isinstance(decl, Symbol) and decl.text == "-":
                    continue
                if isinstance(decl, Symbol):
                    continue  # the `number` after `-`
                reader.functions[reader.head(decl, "a function name")] = reader.typed_list(decl.items[1:], "a parameter")
        elif key == ":action":
            action = _action(section, reader)
            actions[action.name] = action
        else:
            raise reader.fail(section, "expected a domain section (:requirements, :types, :constants, :predicates, :functions, :action), found "
                                       f"`{key}`")
    _check_cycles(types, type_nodes, reader)
    return Domain(name, requirements, types, dict(reader.constants), dict(reader.predicates),
                  dict(reader.functions), actions, source, locations)


def _action(section: SList, reader: _Reader) -> Action:
    items = section.items
    if len(items) < 2:
        raise reader.fail(section, "expected an action name after `:action`")
    name = reader.symbol(items[1], "an action name")
    display = items[1].raw if isinstance(items[1], Symbol) else name
    fields: dict[str, SExpr] = {}
    for i in range(2, len(items) - 1, 2):
        fields[reader.symbol(items[i], "`:parameters`, `:precondition` or `:effect`")] = items[i + 1]
    if len(items) % 2 == 1:
        raise reader.fail(items[-1], f"expected a value after `{items[-1]}` in action `{name}`")
    unknown = set(fields) - {":parameters", ":precondition", ":effect"}
    if unknown:
        raise reader.fail(section, f"unknown field `{sorted(unknown)[0]}` in action `{name}`")
    params = reader.typed_list(reader.slist(fields.get(":parameters", SList((), 0, 0)), "a parameter list").items, "a parameter")
    variables = dict(params)
    pre = reader.formula(fields[":precondition"], variables, {}) if ":precondition" in fields else TRUE
    effects = reader.effects(fields[":effect"], variables) if ":effect" in fields else ()
    return Action(name, params, pre, effects, section.line, display or name)


def _check_cycles(types: dict[str, str], nodes: dict[str, SExpr], reader: _Reader) -> None:
    for start in types:
        seen, node = {start}, types[start]
        while node in types:
            if node in seen:
                raise reader.bad(nodes[start], f"type `{start}` is its own ancestor: expected a tree of types, found a cycle")
            seen.add(node)
            node = types[node]


def parse_problem(text: str, domain: Domain, source: str = "<problem>") -> Problem:
    """Parse a problem against its domain; objects, predicates and arities are checked."""
    reader = _Reader(source)
    reader.predicates, reader.functions = domain.predicates, domain.functions
    reader.types = {"object", *domain.types, *domain.types.values()}
    reader.parents = dict(domain.types)
    reader.constants = dict(domain.constants)
    name, sections = _sections(_single_root(text, source), reader, "problem")
    objects: dict[str, str] = {}
    init: set[Atom] = set()
    numeric: dict[Atom, float] = {}
    goal: Formula = TRUE
    metric: str | None = None
    domain_name = domain.name
    for section in sections:
        key = _keyword(section, reader)
        body = section.items[1:]
        if key == ":domain":
            domain_name = reader.symbol(body[0], "a domain name") if body else ""
            if domain_name != domain.name:
                raise reader.bad(section, f"expected domain `{domain.name}`, found `{domain_name}`")
        elif key == ":objects":
            objects.update(reader.typed_list(body, "an object"))
        elif key == ":init":
            for fact in body:
                lst = reader.slist(fact, "a fact in parentheses")
                if lst.items and isinstance(lst.items[0], Symbol) and lst.items[0].text == "=":
                    if len(lst.items) != 3:
                        raise reader.fail(lst, "expected `(= (function args...) number)`")
                    fluent = reader.slist(lst.items[1], "a function term")
                    fname = reader.head(fluent, "a function name")
                    if fname not in domain.functions:
                        raise reader.bad(fluent, f"undeclared function `{fname}`{did_you_mean(fname, domain.functions)}")
                    args = tuple(reader.term(a, {}, objects) for a in fluent.items[1:])
                    reader.function_arity(fluent, fname, len(args))
                    value = reader.symbol(lst.items[2], "a number")
                    try:
                        numeric[Atom(fname, args)] = float(value)
                    except ValueError:
                        raise reader.fail(lst.items[2], f"expected a number, found `{value}`") from None
                else:
                    init.add(reader.atom(lst, {}, objects))
        elif key == ":goal":
            if len(body) != 1:
                raise reader.fail(section, f"expected one goal formula in `(:goal ...)`, found {len(body)}")
            goal = reader.formula(body[0], {}, objects)
        elif key == ":metric":
            if len(body) == 2 and reader.symbol(body[0], "minimize") == "minimize":
                fluent = reader.slist(body[1], "(total-cost)")
                metric = reader.head(fluent, "total-cost")
            else:
                raise reader.fail(section, "expected `(:metric minimize (total-cost))`")
        else:
            raise reader.fail(section, f"expected a problem section (:domain, :objects, :init, :goal, :metric), found `{key}`")
    if metric is not None:
        numeric.setdefault(Atom(metric, ()), 0.0)
    return Problem(name, domain_name, objects, frozenset(init), numeric, goal, metric)
