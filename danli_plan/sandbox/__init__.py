"""One process sandbox: fork or exec a child under one wall-clock deadline and a memory limit, reap it and
its whole process group, and hand failures back as typed values (`Failure`, `FailureKind`).

Every child dies with its parent whatever the signal (Linux's parent-death signal, and a guard process that
kills the child's group when the parent's end of a pipe closes or the deadline passes).
"""

from danli_plan.sandbox.failures import Failure, FailureKind, SandboxFailure
from danli_plan.sandbox.held_signals import HeldSignals
from danli_plan.sandbox.isolated import run_isolated
from danli_plan.sandbox.limits import (
           address_space_limit,
           arm_parent_death_signal,
           cpu_limit,
           limit_started,
           parent_death_launcher,
           virtual_memory_bytes,
)
from danli_plan.sandbox.reaping import kill_and_reap, wait_for
from danli_plan.sandbox.watch import die_with

__all__ = ["Failure", "FailureKind", "HeldSignals", "SandboxFailure", "address_space_limit", "arm_parent_death_signal", "cpu_limit", "die_with",
           "kill_and_reap", "limit_started", "parent_death_launcher", "run_isolated", "virtual_memory_bytes", "wait_for"]
