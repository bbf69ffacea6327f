"""Example planners: small, complete implementations of danli's planner protocol (see docs/adding-a-planner.md)."""
