"""The cyclic garbage collector held off while a plan is made: grounding and search make and drop hundreds of
thousands of small acyclic objects (atoms, tuples, bindings), which reference counting frees at once, while each
automatic collection meanwhile walks the whole heap of the caller (the domain, the static groundings, an agent's
models): 20 to 150 ms a full collection on the example kitchen's benchmark, most of the spread between the calls of
one subgoal. A collection still runs later, when the caller allocates again.
"""

from __future__ import annotations

import gc
from collections.abc import Iterator
from contextlib import contextmanager


@contextmanager
def paused_gc() -> Iterator[None]:
    """Automatic collections off inside, back on after when they were on before (a caller that turned them off
    keeps them off; with several threads, the first one out turns them back on)."""
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was_enabled:
            gc.enable()
