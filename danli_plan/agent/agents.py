"""Agents by name: what makes the plan for each subgoal. `danli` compiles the subgoal on the agent's world
representation and runs a PDDL planner; `pap` follows hand-written procedures (the paper's baseline).

Each factory takes the domain and the evaluation's `AgentSettings` and returns a `PlanSource`; a user's own is
named as `package.module:Class` (called as `Class(domain, settings)`) or registered under `danli.agents`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from danli_plan.agent.plan_source import PlanSource
from danli_plan.domain import DomainSpec
from danli_plan.registry import Entry, Registry

if TYPE_CHECKING:
    from danli_plan.agent.evaluation import AgentSettings


def _danli(domain: DomainSpec, settings: AgentSettings) -> PlanSource:
    from danli_plan.agent.plan_source import DanliPlanner

    return DanliPlanner(domain, settings.planner, settings.prune, settings.plan_timeout_s)


def _pap(domain: DomainSpec, settings: AgentSettings) -> PlanSource:
    from danli_plan.agent.pap import ProcedurePlanner

    return ProcedurePlanner(domain)


AGENTS: Registry[PlanSource] = Registry(
    "agent", "danli.agents", PlanSource, "`name` and `plan(memory, subgoal)` (the danli PlanSource protocol)", [
        Entry("danli", "plans each subgoal with a PDDL planner", _danli),
        Entry("pap", "hand-written procedures, the paper's baseline", _pap),
    ])
