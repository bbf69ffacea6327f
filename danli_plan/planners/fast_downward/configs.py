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

ASTAR_HMAX = "astar(hmax(axioms=approximate_negative))"
"""A* with h^max (admissible; optimal plans)."""

ASTAR_BLIND = "astar(blind())"
"""A* with the blind heuristic (optimal plans; for tiny tasks and testing)."""
