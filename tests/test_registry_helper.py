"""The generic registry of danli_plan.registry: built-in names, `package.module:NAME`, entry points, errors."""

from __future__ import annotations

from importlib.metadata import EntryPoint
from pathlib import Path
from typing import Protocol, runtime_checkable

import pytest

from danli_plan.errors import DanliError
from danli_plan.registry import Entry, Registry

PLUGIN = '''
class Loud:
    def __init__(self, word):
        self.word = word

    def speak(self):
        return self.word.upper()


class Mute:
    def __init__(self, word):
        pass
'''


@runtime_checkable
class Speaker(Protocol):
    def speak(self) -> str: ...


class Plain:
    def __init__(self, word: str) -> None:
        self.word = word

    def speak(self) -> str:
        return self.word


class ThingError(DanliError):
    """The error of the test kind."""


@pytest.fixture()
def speakers(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Registry[Speaker]:
    (tmp_path / "speaker_plugin.py").write_text(PLUGIN)
    monkeypatch.syspath_prepend(str(tmp_path))
    monkeypatch.setattr("danli_plan.registry.entry_points", lambda group: [])
    return Registry("speaker", "danli.speakers", Speaker, "`speak()`", [Entry("plain", "says the word", Plain)], ThingError)


def test_builtin_names_build_with_the_kinds_arguments(speakers: Registry[Speaker]) -> None:
    assert speakers.names() == ("plain",)
    assert speakers.create("plain", "hi").speak() == "hi"
    assert speakers.help("plain") == "plain (says the word; default) or package.module:Class"


def test_a_class_path_is_loaded_built_and_checked(speakers: Registry[Speaker]) -> None:
    assert speakers.create("speaker_plugin:Loud", "hi").speak() == "HI"
    speakers.check("speaker_plugin:Loud")
    with pytest.raises(ThingError, match="has no `Lod`"):
        speakers.check("speaker_plugin:Lod")
    with pytest.raises(ThingError, match=r"speaker `speaker_plugin:Mute`: expected a class with `speak\(\)`, found Mute"):
        speakers.create("speaker_plugin:Mute", "hi")
    with pytest.raises(ThingError, match=r"speaker `speaker_plugin:Lod`: module `speaker_plugin` has no `Lod` \(did you mean `Loud`\?\)"):
        speakers.create("speaker_plugin:Lod", "hi")
    with pytest.raises(ThingError, match=r"speaker `nowhere_plugin:Loud`: cannot import module `nowhere_plugin`"):
        speakers.create("nowhere_plugin:Loud", "hi")
    with pytest.raises(ThingError, match=r"speaker `speaker_plugin:Loud`: cannot build it: .*missing 1 required positional argument"):
        speakers.create("speaker_plugin:Loud")


def test_an_entry_point_adds_a_name_and_a_builtin_name_wins(speakers: Registry[Speaker], monkeypatch: pytest.MonkeyPatch) -> None:
    points = {"danli.speakers": [EntryPoint("loud", "speaker_plugin:Loud", "danli.speakers"),
                                 EntryPoint("plain", "speaker_plugin:Loud", "danli.speakers")]}
    monkeypatch.setattr("danli_plan.registry.entry_points", lambda group: points.get(group, []))
    assert speakers.names() == ("plain", "loud")
    assert speakers.entries()["loud"].description == "registered by speaker_plugin:Loud"
    assert speakers.create("loud", "hi").speak() == "HI"
    assert speakers.create("plain", "hi").speak() == "hi"


def test_an_unknown_name_names_the_kind_the_name_and_the_known_ones(speakers: Registry[Speaker]) -> None:
    message = r"unknown speaker `plian` \(did you mean `plain`\?\); known: plain \(or name a class as package.module:Class\)"
    with pytest.raises(ThingError, match=message):
        speakers.create("plian", "hi")
    with pytest.raises(ThingError, match=message):
        speakers.check("plian")
