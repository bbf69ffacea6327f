"""The toy PDDL domain (tests/fixtures/pddl/toy-domain.pddl) of the parser, semantics, writer and validation
tests: rooms, items and cups, with every construct the PDDL layer reads (quantifiers, conditional effects,
equality, constants, numeric costs)."""

from __future__ import annotations

from pathlib import Path

TOY_DOMAIN = (Path(__file__).resolve().parents[1] / "fixtures" / "pddl" / "toy-domain.pddl").read_text()
