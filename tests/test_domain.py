"""Loading a domain folder: the teach domain loads, and a broken planning.json names the field."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from danli_plan.domain import BUILTIN_DOMAINS, find_domain, load_domain
from danli_plan.errors import OntologyError


def test_teach_loads_with_its_metadata(teach) -> None:
    assert teach.name == "teach"
    assert set(teach.pddl.actions) == {"goto", "search", "pickup", "place", "open", "close", "toggleon", "toggleoff",
                                       "slice", "pourtofillable", "pourtosink"}
    assert teach.type_of("Mug") == "item" and teach.type_of("Cabinet") == "fixture"
    assert "Knife" in teach.class_facts["isSliceTool"]
    assert teach.whole_of("BreadSliced").whole == "Bread"
    assert len(teach.special_patients) == 14


def broken(tmp_path: Path, edit) -> Path:
    folder = tmp_path / "teach2"
    shutil.copytree(BUILTIN_DOMAINS / "teach", folder)
    data = json.loads((folder / "planning.json").read_text())
    edit(data)
    (folder / "planning.json").write_text(json.dumps(data))
    return folder


def test_unknown_predicate_in_planning_json(tmp_path: Path) -> None:
    folder = broken(tmp_path, lambda d: d["facts"].update(at="robotAtt"))
    with pytest.raises(OntologyError, match=r"facts.at: `robotAtt` is not a predicate of the domain \(did you mean `robotat`\?\)"):
        load_domain(folder)


def test_unknown_class_in_planning_json(tmp_path: Path) -> None:
    folder = broken(tmp_path, lambda d: d["predicates"]["isClean"].update(tools=["Faucett"]))
    with pytest.raises(OntologyError, match=r"predicates.isClean.tools\[0\]: unknown class `Faucett` \(did you mean `Faucet`\?\)"):
        load_domain(folder)


def test_unknown_class_in_a_goal_for_entry(tmp_path: Path) -> None:
    folder = broken(tmp_path, lambda d: d["predicates"]["parentReceptacles"].update(goal_for={"Fod": ["not isDirty ?d"]}))
    with pytest.raises(OntologyError, match=r"goal_for: unknown class or semantic class `Fod` \(did you mean `Food`\?\)"):
        load_domain(folder)


def test_unknown_domain_lists_builtins() -> None:
    with pytest.raises(OntologyError, match=r"not a domain folder.*built-in: teach"):
        find_domain("teech")
