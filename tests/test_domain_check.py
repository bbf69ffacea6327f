"""`danli domain check` and `new`: every kind of finding, with a broken file and the exact message."""

from __future__ import annotations

from pathlib import Path

import pytest

from danli_plan.domain_check import check_domain
from danli_plan.errors import DanliError
from danli_plan.scaffold import new_domain


@pytest.fixture()
def folder(tmp_path: Path) -> Path:
    return new_domain("tidy", tmp_path)


def edit(path: Path, old: str, new: str) -> None:
    text = path.read_text()
    assert old in text, old
    path.write_text(text.replace(old, new, 1))


def messages(report, level: str = "error") -> list[str]:
    return [f.message for f in report.findings if f.level == level]


def test_scaffold_is_clean(folder: Path) -> None:
    report = check_domain(folder, planners=False)
    assert report.findings == [] and report.exit_status == 0


def test_syntax_error_points_at_the_open_parenthesis(folder: Path) -> None:
    edit(folder / "domain.pddl", "(:action Close", "(:action Close (")
    report = check_domain(folder, planners=False)
    assert report.exit_status == 2
    assert messages(report)[0].endswith("domain.pddl:6:1: expected `)` to close this `(`, found the end of the file")
    assert any("unified-planning cannot read it" in m for m in messages(report))
    assert any("Fast Downward's translator cannot read it" in m for m in messages(report))


def test_undeclared_predicate(folder: Path) -> None:
    edit(folder / "domain.pddl", ":precondition (and (robotAt ?o) (handEmpty)", ":precondition (and (robotAt ?o) (handEmty)")
    message = messages(check_domain(folder, planners=False))[0]
    assert message.endswith("domain.pddl:40:38: undeclared predicate `handemty` (did you mean `handempty`?)")


def test_undeclared_type(folder: Path) -> None:
    edit(folder / "domain.pddl", ":parameters (?o - item)", ":parameters (?o - itme)")
    assert messages(check_domain(folder, planners=False))[0].endswith("domain.pddl:39:23: undeclared type `itme` (did you mean `item`?)")


def test_undeclared_constant(folder: Path) -> None:
    edit(folder / "domain.pddl", "(robotAt ?o) (handEmpty)", "(robotAt home) (handEmpty)")
    assert messages(check_domain(folder, planners=False))[0].endswith("domain.pddl:40:33: undeclared object or constant `home`")


def test_type_cycle(folder: Path) -> None:
    edit(folder / "domain.pddl", "item fixture - thing)", "item fixture - thing\n    box - crate crate - box)")
    assert messages(check_domain(folder, planners=False))[0].endswith(
        "domain.pddl:8:3: type `box` is its own ancestor: expected a tree of types, found a cycle")


def test_type_with_two_parents_gets_the_rewrite(folder: Path) -> None:
    edit(folder / "domain.pddl", "item fixture - thing)", "item fixture - thing\n    item - pose)")
    assert messages(check_domain(folder, planners=False))[0].endswith(
        "domain.pddl:8:3: type `item` has two parents, `thing` and `pose`: expected a single-inheritance tree; rewrite: "
        "keep `item - thing` and declare a static predicate `(isPose ?x - item)` that the problem states for each item")


def test_unused_predicate_is_a_warning(folder: Path) -> None:
    edit(folder / "domain.pddl", "(handEmpty)\n", "(handEmpty)\n    (isBroken ?o - thing)\n")
    report = check_domain(folder, planners=False)
    assert report.exit_status == 1
    assert messages(report, "warning")[0].endswith(
        "domain.pddl:15:5: predicate `isbroken` is never used by an action; remove it, or use it in a precondition or effect")


def test_action_that_can_never_apply(folder: Path) -> None:
    edit(folder / "domain.pddl", ":precondition (and (robotAt ?o) (isOpenable ?o) (not (isOpen ?o)))",
         ":precondition (and (robotAt ?o) (isOpenable ?o) (not (isOpen ?o)) (isDummy ?o))")
    warnings = messages(check_domain(folder, planners=False), "warning")
    assert any(w.endswith("action `Open` can never apply in any of the 1 example world state(s) (relaxed reachability); check its preconditions")
               for w in warnings)


def test_ontology_state_the_domain_lacks(folder: Path) -> None:
    edit(folder / "ontology.json", '"isOpen": "an openable is open",', '"isOpen": "an openable is open", "isWet": "soaked",')
    report = check_domain(folder, planners=False)
    assert report.exit_status == 0
    assert messages(report, "info") == [f"{folder / 'ontology.json'}: states.isWet: not a predicate of domain.pddl: world states "
                                        "may set it and the planner ignores it (declare it to plan with it)"]


def test_argument_of_the_wrong_type(folder: Path) -> None:
    edit(folder / "domain.pddl", "(not (isOpen ?o)))", "(not (isOpen ?o)) (isPickedUp ?o))")
    assert messages(check_domain(folder, planners=False))[0].endswith(
        "domain.pddl:53:83: argument `?o` of `ispickedup` is a `thing`, expected a `item` (its parameter ?o)")


def test_planning_json_naming_an_unknown_class(folder: Path) -> None:
    edit(folder / "planning.json", '"free_surfaces": ["Table"]', '"free_surfaces": ["Tabel"]')
    assert messages(check_domain(folder, planners=False))[0].endswith("free_surfaces[0]: unknown class `Tabel` (did you mean `Table`?)")


def test_bare_domain_file_and_planner_table(folder: Path) -> None:
    report = check_domain(folder / "domain.pddl")
    assert report.exit_status == 0
    assert report.planners["fast-downward"].startswith("supported")
    assert "conditional effects compiled" in report.planners["pyperplan"]


def test_new_refuses_bad_names_and_existing_folders(tmp_path: Path) -> None:
    with pytest.raises(DanliError, match="`Work Shop` is not a domain name"):
        new_domain("Work Shop", tmp_path)
    new_domain("shop", tmp_path)
    with pytest.raises(DanliError, match="exists already"):
        new_domain("shop", tmp_path)


def test_the_teach_domain_is_clean_on_the_example_kitchen() -> None:
    root = Path(__file__).resolve().parent.parent
    report = check_domain(root / "domains" / "teach", examples=[root / "examples" / "kitchen.json", root / "examples" / "kitchen_unobserved.json"],
                          planners=False)
    assert [f for f in report.findings if f.level != "info"] == []
