"""The deliberative agent (DANLI's Algorithm 1): subgoals in, plans compiled on the agent's own world
representation, executed action by action with exception handling by recovery decision trees."""
