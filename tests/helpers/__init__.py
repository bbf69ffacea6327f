"""Shared test helpers, in one place: world-state builders, the `danli` command as a process, the simulator's
hand-laid kitchen, the TEACh EDH fixture, toy EDH episodes, the exported-episode fixture, the toy PDDL domain
and planners for the failure paths. Test modules import from here (or take the fixtures `tests/conftest.py`
builds on them), never from each other."""
