"""One registry helper for every pluggable kind (planners, perceptions, subgoal sources, agents,
environments): built-in names mapped to factories, a `package.module:NAME` loaded on demand, an entry-point
group where installed packages add their own, and errors that name the kind, what was given and the names
known (with a did-you-mean).

A name resolves to an `Entry`: its factory is called with the kind's arguments (a perception's seed, a
subgoal source's model folder, ...) and must return an object of the kind's protocol. A `package.module:NAME`
or an entry point names such a factory: a class or a function taking the same arguments as the built-ins.

Adding a kind (as issue #13 will for detectors) is one module-level value beside its protocol:

    DETECTORS: Registry[Detector] = Registry("detector", "danli.detectors", Detector,
                                             "`detect(frame)` (the danli Detector protocol)",
                                             [Entry("oracle", "the simulator's true masks", OracleDetector)])

then `DETECTORS.create(name, *args)` where one is needed, `DETECTORS.check(name)` where settings are checked,
and `DETECTORS.help()` in the option's help text.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from importlib.metadata import EntryPoint, entry_points
from typing import Any, Generic, TypeVar, cast

from danli_plan.errors import DanliError, did_you_mean

T = TypeVar("T")


@dataclass(frozen=True)
class Entry(Generic[T]):
    """A named factory and the one line that says what it builds."""

    name: str
    description: str
    factory: Callable[..., T]


class Registry(Generic[T]):
    """The names of one kind: built-in entries, then those of the entry-point group `group`; a name with a
    colon is loaded as `package.module:NAME`. `protocol` (a runtime-checkable Protocol) is what each factory
    must return, `expects` says it in words for the error when it does not."""

    def __init__(self, kind: str, group: str, protocol: type, expects: str,
                 builtin: Iterable[Entry[T]] | Callable[[], Iterable[Entry[T]]] = (), error: type[DanliError] = DanliError) -> None:
        self.kind = kind
        self.group = group
        self.protocol = protocol
        self.expects = expects
        self.error = error
        self._builtin = builtin
        """The built-in entries, or a function that lists them (to import their modules only when asked)."""

    def entries(self) -> dict[str, Entry[T]]:
        """The built-in entries, then those registered under the entry-point group (a built-in name wins)."""
        builtin = self._builtin() if callable(self._builtin) else self._builtin
        found: dict[str, Entry[T]] = {entry.name: entry for entry in builtin}
        for point in entry_points(group=self.group):
            found.setdefault(point.name, self.from_entry_point(point))
        return found

    def names(self) -> tuple[str, ...]:
        return tuple(self.entries())

    def from_entry_point(self, point: EntryPoint) -> Entry[T]:
        """The entry an installed package registers: its value is a `package.module:NAME` factory."""
        return Entry(point.name, f"registered by {point.value}", self.custom(point.value))

    def check(self, name: str) -> None:
        """Raise the kind's error when `name` is not known, or is a `package.module:NAME` that does not import."""
        if ":" in name:
            self.load(name)
        elif name not in self.entries():
            raise self.unknown(name)

    def unknown(self, name: str) -> DanliError:
        known = self.names()
        return self.error(f"unknown {self.kind} `{name}`{did_you_mean(name, known)}; known: {', '.join(known)} "
                          "(or name a class as package.module:Class)")

    def get(self, name: str) -> Entry[T]:
        """The entry of a registered name, or of a `package.module:NAME` (imported when it is built)."""
        if ":" in name:
            return Entry(name, f"loaded from {name}", self.custom(name))
        entry = self.entries().get(name)
        if entry is None:
            raise self.unknown(name)
        return entry

    def create(self, name: str, *args: Any, **kwargs: Any) -> T:
        """Build the named entry with the kind's arguments."""
        return self.get(name).factory(*args, **kwargs)

    def custom(self, spec: str) -> Callable[..., T]:
        """A factory that imports `package.module:NAME` when called, calls it, and checks what it built."""
        def build(*args: Any, **kwargs: Any) -> T:
            target = self.load(spec)
            try:
                built = target(*args, **kwargs)
            except TypeError as error:
                raise self.error(f"{self.kind} `{spec}`: cannot build it: {error}") from None
            return self.checked(spec, built)
        return build

    def checked(self, spec: str, built: Any) -> T:
        if not isinstance(built, self.protocol):
            raise self.error(f"{self.kind} `{spec}`: expected a class with {self.expects}, found {type(built).__name__}")
        return cast(T, built)

    def load(self, spec: str) -> Any:
        """The object `package.module:NAME` names; the kind's error when the module or the name is missing."""
        module_name, _, attribute = spec.partition(":")
        try:
            module = importlib.import_module(module_name)
        except ImportError as error:
            raise self.error(f"{self.kind} `{spec}`: cannot import module `{module_name}` ({error}); "
                             "check the name and PYTHONPATH") from None
        target = getattr(module, attribute, None)
        if target is None:
            raise self.error(f"{self.kind} `{spec}`: module `{module_name}` has no `{attribute}`{did_you_mean(attribute, dir(module))}")
        return target

    def help(self, default: str | None = None) -> str:
        """The names with their one-line descriptions for an option's help:
        `oracle (the gold subgoals; default), rules (...) or package.module:Class`."""
        parts = [f"{e.name} ({e.description}{'; default' if e.name == default else ''})" for e in self.entries().values()]
        return ", ".join(parts) + " or package.module:Class"
