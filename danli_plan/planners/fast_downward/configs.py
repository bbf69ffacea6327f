"""Search configurations for the ``downward`` binary, as ``--search`` strings."""

# The driver's "lama-first" alias (driver/aliases.py of the bundled Fast Downward 26.6):
#   let(hlm, eval_modify_costs(landmark_sum(
#           lm_factory=lm_reasonable_orders_hps(lm_rhw()),pref=false),
#           cost_type=one),
#   let(hff, eval_modify_costs(ff(),cost_type=one),
#   lazy_greedy([hff,hlm],preferred=[hff,hlm],cost_type=one,reopen_closed=false)))
# mirrored with axioms=approximate_negative on each heuristic.  This version has no
# ``transform=adapt_costs(one)`` keyword on heuristics (the binary answers "Unknown keyword
# argument: transform", exit code 33); unit costs for the heuristics come from wrapping them in
# ``eval_modify_costs(..., cost_type=one)`` as the alias does.
LAMA_FIRST = (
    "let(hlm, eval_modify_costs(landmark_sum(lm_factory=lm_reasonable_orders_hps(lm_rhw()), "
    "pref=false, axioms=approximate_negative), cost_type=one), "
    "let(hff, eval_modify_costs(ff(axioms=approximate_negative), cost_type=one), "
    "lazy_greedy([hff, hlm], preferred=[hff, hlm], cost_type=one, reopen_closed=false)))"
)
"""Greedy LAMA (first iteration of LAMA 2011) with approximate negative axioms; not optimal."""

_LANDMARKS = "landmark_sum(lm_factory=lm_reasonable_orders_hps(lm_rhw()), pref=false, axioms=approximate_negative)"
_FF = "ff(axioms=approximate_negative)"


def lama_anytime(phase_s: float, weights: tuple[int, ...] = (5, 3, 2, 1)) -> str:
    """LAMA 2011's iterations (the driver's seq-sat-lama-2011 alias) on this version's syntax: greedy LAMA on unit
    costs, then greedy and weighted A* (`weights`, LAMA's 5, 3, 2, 1) on the real costs (plus one), each bounded by the best plan
    so far; every phase after the first stops after `phase_s` seconds, so that the cheaper plans cost little time
    on a household problem (the first phase alone is LAMA_FIRST)."""
    later = [f"lazy_greedy([hff2, hlm2], preferred=[hff2, hlm2], reopen_closed=false, max_time={phase_s:g})",
             *(f"lazy_wastar([hff2, hlm2], preferred=[hff2, hlm2], w={w}, max_time={phase_s:g})" for w in weights)]
    phases = ", ".join(["lazy_greedy([hff1, hlm1], preferred=[hff1, hlm1], cost_type=one, reopen_closed=false)", *later])
    return (f"let(hlm1, eval_modify_costs({_LANDMARKS}, cost_type=one), let(hff1, eval_modify_costs({_FF}, cost_type=one), "
            f"let(hlm2, eval_modify_costs({_LANDMARKS}, cost_type=plusone), let(hff2, eval_modify_costs({_FF}, cost_type=plusone), "
            f"iterated([{phases}], repeat_last=false, continue_on_solve=true)))))")

ASTAR_HMAX = "astar(hmax(axioms=approximate_negative))"
"""A* with h^max (admissible; optimal plans)."""

ASTAR_BLIND = "astar(blind())"
"""A* with the blind heuristic (optimal plans; for tiny tasks and testing)."""
