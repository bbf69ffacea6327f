"""The agent and environment registries, and the evaluation settings that name their entries."""

from __future__ import annotations

import pytest

from danli_plan.agent.agents import AGENTS
from danli_plan.agent.environments import ENVIRONMENTS, EvaluatedEnvironment
from danli_plan.agent.evaluation import AgentSettings
from danli_plan.agent.pap import ProcedurePlanner
from danli_plan.agent.plan_source import DanliPlanner
from danli_plan.domain import DomainSpec
from danli_plan.errors import DanliError
from danli_plan.sim.episode_generation import generate_episode


def test_agents_build_the_plan_source_with_the_settings(teach: DomainSpec) -> None:
    assert AGENTS.names() == ("danli", "pap")
    danli = AGENTS.create("danli", teach, AgentSettings(planner="fast-downward-opt", plan_timeout_s=3.0))
    assert isinstance(danli, DanliPlanner) and danli.planner == "fast-downward-opt" and danli.timeout_s == 3.0
    assert isinstance(AGENTS.create("pap", teach, AgentSettings()), ProcedurePlanner)
    assert isinstance(AGENTS.create("danli_plan.agent.pap:ProcedurePlanner", teach), ProcedurePlanner)


def test_the_default_environment_is_the_simulator_of_the_episode(teach: DomainSpec) -> None:
    assert ENVIRONMENTS.names() == ("sim",)
    episode = generate_episode(0, split="unseen", domain=teach).episode
    env = ENVIRONMENTS.create("sim", episode, teach)
    assert isinstance(env, EvaluatedEnvironment)
    assert {i.id for i in env.world().instances} == {i.id for i in episode.world.instances}


@pytest.mark.parametrize(("settings", "message"), [
    (AgentSettings(agent="papp"), r"unknown agent `papp` \(did you mean `pap`\?\); known: danli, pap"),
    (AgentSettings(perception="noisey"), r"unknown perception `noisey` \(did you mean `noisy`\?\); known: oracle, noisy"),
    (AgentSettings(subgoals="rule"), r"unknown subgoal source `rule` \(did you mean `rules`\?\); known: oracle, rules, learned"),
    (AgentSettings(environment="thor"), r"unknown environment `thor`; known: sim"),
    (AgentSettings(agent="danli_plan.agent.pap:Procedures"),
     r"agent `danli_plan.agent.pap:Procedures`: module `danli_plan.agent.pap` has no `Procedures`"),
])
def test_settings_name_what_no_registry_knows(settings: AgentSettings, message: str) -> None:
    with pytest.raises(DanliError, match=message):
        settings.check()


def test_the_label_names_a_non_default_environment() -> None:
    assert AgentSettings().label == "danli/oracle/oracle"
    assert AgentSettings(environment="my.env:Thor").label == "danli/oracle/oracle/environment=my.env:Thor"
