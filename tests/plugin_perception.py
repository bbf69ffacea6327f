"""A perception of a user's own, for `danli eval --perception tests.plugin_perception:LoggingPerception`."""

from __future__ import annotations

import os
from pathlib import Path

from danli_plan.agent.memory import WorldMemory
from danli_plan.agent.perception import OraclePerception
from danli_plan.environment import Observation

LOG = "DANLI_TEST_PERCEPTION_LOG"
"""The environment variable naming the file each perception built appends its seed to."""


class LoggingPerception:
    """The oracle's perception, which notes the seed of each episode it is built for."""

    def __init__(self, seed: int) -> None:
        self.inner = OraclePerception()
        with Path(os.environ[LOG]).open("a") as log:
            log.write(f"{seed}\n")

    def update(self, memory: WorldMemory, observation: Observation, step: int) -> list[str]:
        return self.inner.update(memory, observation, step)
