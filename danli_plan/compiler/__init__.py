"""The problem compiler: world state + subgoals -> a PDDL problem, as a pipeline of named passes.

resolve goals -> select relevant instances (pruning) -> add dummies and potential slices -> build facts
-> build the goal. Each pass records why it kept, dropped or added an instance (`Explanation`).
"""

from danli_plan.compiler.pipeline import CompiledProblem, compile_facts, compile_problem

__all__ = ["CompiledProblem", "compile_facts", "compile_problem"]
