"""Planners behind one protocol: Fast Downward configurations, unified-planning engines, custom ones."""

from danli_plan.planners.base import Planner, PlannerOutcome, PlanningTask
from danli_plan.planners.registry import DEFAULT_PLANNER, REFERENCE_PLANNER, get_planner, planner_infos

__all__ = ["DEFAULT_PLANNER", "REFERENCE_PLANNER", "Planner", "PlannerOutcome", "PlanningTask", "get_planner", "planner_infos"]
