"""Mutations of valid files of each kind the toolkit reads, and the readers they go through: shared by the fuzz
test (tests/test_fuzz_readers.py, hypothesis) and the benchmark (benchmarks/fuzz_readers.py, 10,000 per reader).

A reader must succeed or raise a DanliError on any mutant; any other exception is a bug."""

from __future__ import annotations

import json
import random
import re
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from danli_plan.domain import load_domain
from danli_plan.episode import load_episode
from danli_plan.errors import PDDLError
from danli_plan.files import read_text
from danli_plan.pddl.parser import parse_domain, parse_problem
from danli_plan.teach.edh import load_edh
from danli_plan.world_io import load_world

ROOT = Path(__file__).resolve().parents[2]
FIXTURES = ROOT / "tests" / "fixtures"

ODD_VALUES: tuple[Any, ...] = (None, True, False, 0, -1, 10**30, 1.5e308, -1e-320, "", "x" * 300, "Mug", "Mug_0", "isOpen",
                               [], {}, [None], {"": None}, [[[[[]]]]], {"id": 1, "class": []}, ["Mug", 0], "\u0000")
ODD_BYTES: tuple[bytes, ...] = (b"\x00", b"\xff\xfe", b"\xe9", b"\xef\xbb\xbf", b"[" * 300, b"{" * 50, b'"', b"\\", b"\n",
                                b"1e999", b"-", b"NaN", b"\xc3", b"(" * 150, b")")
PDDL_WORDS: tuple[str, ...] = ("(", ")", "?x", "-", "and", "or", "not", "forall", "exists", "when", "either", "=", "object",
                               ":parameters", ":precondition", ":effect", ":types", ":objects", ":init", ":goal",
                               "(increase (total-cost) 1)", "1e999", "-5", "(and)", "define", "domain", "problem", ";")


def mutate_bytes(rng: random.Random, data: bytes) -> bytes:
    """One byte-level change: a flipped byte, a cut, an inserted odd sequence, a slice dropped or repeated."""
    if not data:
        return rng.choice(ODD_BYTES)
    at = rng.randrange(len(data))
    end = min(len(data), at + rng.randrange(1, 64))
    choice = rng.randrange(5)
    if choice == 0:
        return data[:at] + bytes([rng.randrange(256)]) + data[at + 1:]
    if choice == 1:
        return data[:at]
    if choice == 2:
        return data[:at] + rng.choice(ODD_BYTES) * rng.randrange(1, 4) + data[at:]
    if choice == 3:
        return data[:at] + data[end:]
    return data[:end] + data[at:end] + data[end:]


def _nodes(value: Any, path: tuple[Any, ...] = ()) -> list[tuple[Any, ...]]:
    found = [path]
    if isinstance(value, dict):
        for key, item in value.items():
            found += _nodes(item, (*path, key))
    elif isinstance(value, list):
        for index, item in enumerate(value):
            found += _nodes(item, (*path, index))
    return found


def mutate_json(rng: random.Random, value: Any) -> Any:
    """One structural change of parsed JSON: a node replaced by an odd value, a key dropped, an unknown key added,
    a list emptied or doubled, a node wrapped in lists."""
    path = rng.choice(_nodes(value))
    if not path:
        return rng.choice(ODD_VALUES)
    parent = value
    for step in path[:-1]:
        parent = parent[step]
    last = path[-1]
    choice = rng.randrange(5)
    if choice == 0 and isinstance(parent, dict):
        del parent[last]
    elif choice == 1 and isinstance(parent, dict):
        parent[rng.choice(["extra", "Class", "id ", "states", last + "s"])] = rng.choice(ODD_VALUES)
    elif choice == 2 and isinstance(parent[last], list):
        parent[last] = parent[last] * rng.choice([0, 2])
    elif choice == 3:
        node = parent[last]
        for _ in range(rng.randrange(1, 40)):
            node = [node]
        parent[last] = node
    else:
        parent[last] = rng.choice(ODD_VALUES)
    return value


def mutate_pddl(rng: random.Random, text: str) -> str:
    """One token-level change of PDDL text: a token dropped, repeated, swapped or replaced by a PDDL word."""
    tokens = re.findall(r"\(|\)|[^\s()]+", text)
    at = rng.randrange(len(tokens))
    choice = rng.randrange(4)
    if choice == 0:
        del tokens[at]
    elif choice == 1:
        tokens.insert(at, tokens[at])
    elif choice == 2:
        other = rng.randrange(len(tokens))
        tokens[at], tokens[other] = tokens[other], tokens[at]
    else:
        tokens[at] = rng.choice(PDDL_WORDS)
    return " ".join(tokens)


@dataclass(frozen=True)
class Reader:
    """One kind of file: a valid example, how its text is mutated, and the reader a mutant goes through."""

    name: str
    seed: bytes
    structured: Callable[[random.Random, bytes], bytes]
    read: Callable[[Path], object]

    def mutant(self, rng: random.Random) -> bytes:
        """A valid file changed one to three times, at the structure (most often) or at the bytes."""
        data = self.seed
        for _ in range(rng.randrange(1, 4)):
            data = self.structured(rng, data) if rng.random() < 0.7 else mutate_bytes(rng, data)
        return data


def _json_mutation(rng: random.Random, data: bytes) -> bytes:
    try:
        value = json.loads(data)
    except (ValueError, RecursionError):
        return mutate_bytes(rng, data)
    try:
        return json.dumps(mutate_json(rng, value)).encode()
    except (ValueError, RecursionError):  # a mutant json cannot write (too deep): the bytes of the last one
        return data


def _pddl_mutation(rng: random.Random, data: bytes) -> bytes:
    try:
        return mutate_pddl(rng, data.decode()).encode()
    except (UnicodeDecodeError, ValueError, IndexError):
        return mutate_bytes(rng, data)


def readers(episode: Path) -> list[Reader]:
    """The readers, with `episode` (a valid episode file: generated, as episodes are) for the episode reader."""
    teach = load_domain("teach")
    toy_domain = FIXTURES / "pddl" / "toy-domain.pddl"
    toy = parse_domain(toy_domain.read_text(), str(toy_domain))
    return [
        Reader("pddl-domain", toy_domain.read_bytes(), _pddl_mutation,
               lambda path: parse_domain(read_text(path, PDDLError, "PDDL domain"), str(path))),
        Reader("pddl-problem", (FIXTURES / "pddl" / "toy-problem.pddl").read_bytes(), _pddl_mutation,
               lambda path: parse_problem(read_text(path, PDDLError, "PDDL problem"), toy, str(path))),
        Reader("world-state", (ROOT / "examples" / "coffee_small.json").read_bytes(), _json_mutation,
               lambda path: load_world(path, teach.ontology)),
        Reader("episode", episode.read_bytes(), _json_mutation, load_episode),
        Reader("edh", (FIXTURES / "teach" / "kitchen.edh.json").read_bytes(), _json_mutation,
               lambda path: load_edh(path, teach.ontology)),
    ]
