"""The planner registry: names, installation checks, custom planners."""

from __future__ import annotations

import dataclasses

import pytest

from danli_plan.errors import PlannerError
from danli_plan.planners import PlannerOutcome, get_planner, planner_infos


class EchoPlanner:
    """A custom planner that returns a fixed plan (for the `package.module:Class` path)."""

    name = "echo"

    def solve(self, task, timeout_s: float) -> PlannerOutcome:
        return PlannerOutcome("solved", ("(noop)",), 0.0)


class NotAPlanner:
    pass


def test_builtin_names() -> None:
    infos = planner_infos()
    for name in ("fast-downward", "fast-downward-opt", "symk", "enhsp", "pyperplan", "lpg", "aries", "tamer"):
        assert name in infos
    assert get_planner("fast-downward").name == "fast-downward"


def test_unknown_planner_lists_known_ones() -> None:
    with pytest.raises(PlannerError, match=r"unknown planner `fast-downwrd` \(did you mean `fast-downward`\?\); known: fast-downward, "):
        get_planner("fast-downwrd")


def test_an_entry_point_registers_a_planner(monkeypatch) -> None:
    from importlib.metadata import EntryPoint

    point = EntryPoint("echo", f"{__name__}:EchoPlanner", "danli.planners")
    monkeypatch.setattr("danli_plan.registry.entry_points", lambda group: [point] if group == "danli.planners" else [])
    info = planner_infos()["echo"]
    assert (info.description, info.package, info.module) == (f"registered by {__name__}:EchoPlanner", "?", __name__)
    assert get_planner("echo").name == "echo"


def test_uninstalled_planner_names_its_package(monkeypatch) -> None:
    info = planner_infos()["aries"]
    if info.installed():
        pytest.skip("up-aries is installed here")
    with pytest.raises(PlannerError, match="planner `aries` is not installed: pip install up-aries"):
        get_planner("aries")


def test_planner_whose_package_fails_to_import_is_unavailable(tmp_path, monkeypatch) -> None:
    (tmp_path / "broken_engine.py").write_text("import no_such_dependency\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    info = dataclasses.replace(planner_infos()["lpg"], module="broken_engine")
    monkeypatch.setattr("danli_plan.planners.registry.planner_infos", lambda: {"lpg": info})
    assert not info.installed()
    with pytest.raises(PlannerError, match=r"planner `lpg` fails to import \(ModuleNotFoundError: .*no_such_dependency"):
        get_planner("lpg")


def test_custom_planner_by_path() -> None:
    assert get_planner("tests.test_registry:EchoPlanner").name == "echo"
    with pytest.raises(PlannerError, match="cannot import module `no_such_module`"):
        get_planner("no_such_module:Planner")
    with pytest.raises(PlannerError, match="has no `EchoPlaner` \\(did you mean `EchoPlanner`\\?\\)"):
        get_planner("tests.test_registry:EchoPlaner")
    with pytest.raises(PlannerError, match="expected a class with `name` and `solve"):
        get_planner("tests.test_registry:NotAPlanner")


TOY_STRIPS = ("""(define (domain lights) (:requirements :strips :typing) (:types lamp)
 (:predicates (on ?l - lamp)) (:action switch-on :parameters (?l - lamp) :precondition (and) :effect (on ?l)))""",
              "(define (problem p) (:domain lights) (:objects a b - lamp) (:init) (:goal (and (on a) (on b))))")


def test_any_unified_planning_engine_by_class_path(tmp_path) -> None:
    pytest.importorskip("up_pyperplan")
    from danli_plan.planning import plan_pddl

    domain, problem = tmp_path / "d.pddl", tmp_path / "p.pddl"
    domain.write_text(TOY_STRIPS[0])
    problem.write_text(TOY_STRIPS[1])
    result = plan_pddl(domain, problem, "up_pyperplan.engine:EngineImpl", timeout_s=60)
    assert result.solved and sorted(str(s) for s in result.plan) == ["(switch-on a)", "(switch-on b)"]
    assert result.planner == "up_pyperplan.engine:EngineImpl"
