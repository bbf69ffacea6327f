"""A small, fast PDDL layer: parse, represent, write and simulate the ADL subset danli's domains use."""
