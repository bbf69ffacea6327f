"""Neural front-ends behind the core's protocols (the subgoal predictor); built in a later issue."""
