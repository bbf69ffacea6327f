"""Files in and out: text and JSON read with one clear error naming the file and line (binary, UTF-16,
latin-1, empty, folders, nesting too deep, numbers out of range), and output that never leaves a half-written
file (write a temporary file, then rename it)."""

from __future__ import annotations

import json
import math
import os
import tempfile
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Any

from danli_plan.errors import DanliError

_UTF16_BOMS = (b"\xff\xfe", b"\xfe\xff")
_UTF8_BOM = b"\xef\xbb\xbf"


def atomic_write(path: Path, text: str | bytes) -> None:
    """Replace `path` with `text` (or bytes) in one rename, so readers see the old file or the new one."""
    data = text.encode("utf-8") if isinstance(text, str) else text
    atomic_replace(Path(path), lambda tmp: tmp.write_bytes(data))


def atomic_replace(path: Path, write: Callable[[Path], object]) -> None:
    """Have `write` fill a temporary file beside `path`, then rename it over `path`; the file gets the
    permissions a plain `open` would give (mkstemp's are owner-only), and nothing is left if `write` fails."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    os.close(fd)
    try:
        os.chmod(tmp, 0o666 & ~_umask())
        write(Path(tmp))
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def _umask() -> int:
    """The process's file-creation mask (reading it means setting it, so it is set straight back)."""
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def json_files(paths: Iterable[Path], error: type[DanliError], expected: str, recursive: bool = False) -> list[Path]:
    """The files named and the `*.json` files of the folders named (sorted; hidden files and `danli eval`'s
    `.summary.json` left out), so every command lists a folder of episodes alike; a path that does not exist is
    an `error` saying what was `expected` there."""
    files: list[Path] = []
    for path in map(Path, paths):
        if path.is_dir():
            found = path.rglob("*.json") if recursive else path.glob("*.json")
            files.extend(sorted(p for p in found if not p.name.startswith(".") and not p.name.endswith(".summary.json")))
        elif path.is_file():
            files.append(path)
        else:
            raise error(f"{path}: no such file or folder; expected {expected}")
    return files


def read_text(path: Path, error: type[DanliError], what: str = "file", hint: str = "check the path") -> str:
    """The UTF-8 text of a file (a leading byte-order mark dropped); a folder, an unreadable file, a binary,
    UTF-16 or latin-1 file is an `error` naming the file (and the line of the first bad byte)."""
    path = Path(path)
    if path.is_dir():
        raise error(f"{path}: is a folder; expected the {what} (a file)")
    try:
        data = path.read_bytes()
    except OSError as problem:
        raise error(f"{path}: cannot read the {what} ({problem.strerror}); {hint}") from None
    if data.startswith(_UTF16_BOMS):
        raise error(f"{path}: the {what} is UTF-16; expected UTF-8 text: save it as UTF-8")
    if b"\x00" in data:
        line = data.count(b"\n", 0, data.index(b"\x00")) + 1
        raise error(f"{path}:{line}: binary data (a NUL byte); expected the {what} as UTF-8 text")
    try:
        return data.removeprefix(_UTF8_BOM).decode("utf-8")
    except UnicodeDecodeError as problem:
        line = data.count(b"\n", 0, problem.start) + 1
        raise error(f"{path}:{line}: not UTF-8 text (byte 0x{data[problem.start]:02x}); expected the {what} as "
                    f"UTF-8: a latin-1 or binary file? save it as UTF-8") from None


class _OutOfRange(ValueError):
    """A JSON number that does not fit a float (1e999), or NaN/Infinity, which JSON does not have."""


def _finite(text: str) -> float:
    value = float(text)
    if not math.isfinite(value):
        raise _OutOfRange(text)
    return value


def _no_constant(text: str) -> float:
    raise _OutOfRange(text)


def parse_json(text: str, source: str, error: type[DanliError], what: str = "file") -> Any:
    """The parsed JSON of `text` read from `source`; malformed, empty, too deeply nested or out-of-range
    input is an `error` naming the source (and line)."""
    if not text.strip():
        raise error(f"{source}: empty; expected the {what} (JSON)")
    try:
        return json.loads(text, parse_float=_finite, parse_constant=_no_constant)
    except json.JSONDecodeError as problem:
        raise error(f"{source}:{problem.lineno}:{problem.colno}: malformed JSON: {problem.msg}; "
                    f"expected the {what}") from None
    except _OutOfRange as problem:
        raise error(f"{source}: the number `{str(problem)[:40]}` is out of range; expected finite numbers in the "
                    f"{what}") from None
    except RecursionError:
        raise error(f"{source}: nested too deeply to be the {what}") from None
    except ValueError:
        raise error(f"{source}: a number longer than Python reads (4300 digits); expected the {what}") from None


def read_json(path: Path, error: type[DanliError], what: str = "file", hint: str = "check the path") -> Any:
    """The parsed JSON of a file; an unreadable or malformed one is an `error` naming the file (and line)."""
    return parse_json(read_text(path, error, what, hint), str(path), error, what)


def read_json_object(path: Path, error: type[DanliError], what: str = "file", hint: str = "check the path") -> dict[str, Any]:
    """The parsed JSON of a file that must hold one object; a list or a number is an `error` naming the file."""
    data = read_json(path, error, what, hint)
    if not isinstance(data, dict):
        raise error(f"{path}: expected the {what} (a JSON object), found {_json_kind(data)}")
    return data


def _json_kind(value: Any) -> str:
    kinds = {list: "a list", str: "a string", bool: "true/false", int: "a number", float: "a number"}
    return "null" if value is None else kinds.get(type(value), type(value).__name__)
