"""Compare planners on the same problems: problem sources, the runner (local processes or Ray), reports."""
