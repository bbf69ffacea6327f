"""Benchmark tasks: TEACh's task families with their parameters (`families`), and the counting of a task's goal
conditions on a world state as TEACh counts them (`goal_conditions`). Any environment's final world can be
scored with them; the built-in simulator samples its episodes' tasks from them."""
