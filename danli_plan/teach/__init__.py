"""TEACh interoperability: EDH instances in (world state, subgoals, goal conditions) and episodes out."""
