"""Run Fast Downward on PDDL given as strings, with as little overhead as the platform allows.

The Fast Downward driver (``fast-downward.py``) costs about a quarter of a second even on a tiny
task, most of it starting a fresh Python interpreter for the translator and importing it.  This
module avoids that:

* the translator (``fast_downward.translate``, shipped by the ``up-fast-downward`` package) is
  imported into *this* process once, on first use, and kept, together with its argument parser
  (building that costs ~2 ms);
* every translation runs in a child process **forked** from this process, so it starts with the
  translator already imported and with pristine translator module state (the translator keeps a
  few module-level globals: ``options.options``, two counters in ``translate.main`` and the set
  of printed warnings in ``pddl_parser.warning``; the parent never translates, and each child
  resets them again before translating);
* the child writes the SAS+ task to a file in a private temporary directory; the ``downward``
  search binary is then started in its own session (process group) with that file on its stdin
  and ``--internal-plan-file`` pointing into the same directory.

One wall-clock deadline covers translation and search together.  When it passes, the translation
child is killed (``SIGKILL``) or the search's whole process group is killed (``os.killpg``), and
reaped, so no process is left behind (waiting, killing, reaping and the limits are
:mod:`danli_plan.sandbox`'s).  Both processes also get an ``RLIMIT_CPU`` backstop a
second past the deadline (so they die even if this process is killed before it can clean up) and,
on Linux, a parent-death signal.  Memory is limited with ``RLIMIT_AS``: the search gets
``memory_mb`` of address space; the translation child may grow by ``memory_mb`` beyond the
address space it inherits from this process (an absolute limit would make every translation fail
in a parent that has, say, a GPU library mapped with many GiB of virtual memory).

Waiting uses a pidfd (Linux >= 5.3) with ``select`` so a process's exit is noticed at once rather
than on the next tick of a polling loop (``Popen.wait(timeout=...)`` polls with a back-off of up
to 50 ms, which would dominate a 10 ms search).  Other platforms fall back to short polling.

Modules: ``configs`` (search strings), ``translator`` (the forked translation), ``search`` (the
search binary), ``exit_codes`` (what the exit codes mean), ``results`` (the result and the plan
file), ``runner`` (the two entry points).

Caveats: ``os.fork`` (and the ``preexec_fn`` that sets the search's limits) in a process with
other threads running is only safe because the child does nothing but set limits and run the
pure-Python translator or ``exec``; it never logs or takes locks that another thread may have
held at the moment of the fork.  POSIX only (uses ``fork``, ``resource``, process groups).
"""

from danli_plan.planners.fast_downward.configs import (
    ASTAR_BLIND,
    ASTAR_HMAX,
    LAMA_FIRST,
    lama_anytime,
)
from danli_plan.planners.fast_downward.results import FastDownwardResult
from danli_plan.planners.fast_downward.runner import RunningSearch, run_fast_downward, run_search, start_search
from danli_plan.planners.fast_downward.search import downward_binary

__all__ = [
    "ASTAR_BLIND",
    "ASTAR_HMAX",
    "LAMA_FIRST",
    "FastDownwardResult",
    "RunningSearch",
    "downward_binary",
    "lama_anytime",
    "run_fast_downward",
    "run_search",
    "start_search",
]
