"""`danli domain new NAME`: a new domain folder from the template in `templates/new_domain`."""

from __future__ import annotations

import re
import shutil
import tempfile
from pathlib import Path

from danli_plan.errors import DanliError

TEMPLATE = Path(__file__).resolve().parent / "templates" / "new_domain"
_NAME = re.compile(r"^[a-z][a-z0-9_-]*$")


def new_domain(name: str, parent: Path) -> Path:
    """Write `parent/name/` with a commented domain, ontology, planning metadata, an example and a test."""
    if not _NAME.match(name):
        raise DanliError(f"domain new: `{name}` is not a domain name; expected lowercase letters, digits, `_` or `-`, "
                         "starting with a letter (e.g. `workshop`)")
    target = parent / name
    if target.exists():
        raise DanliError(f"domain new: {target} exists already; choose another name or remove it")
    parent.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(dir=parent, prefix=f".{name}."))
    try:
        for source in TEMPLATE.rglob("*"):
            if source.is_file() and "__pycache__" not in source.parts:
                destination = staging / source.relative_to(TEMPLATE)
                destination.parent.mkdir(parents=True, exist_ok=True)
                destination.write_text(source.read_text().replace("__NAME__", name))
        staging.rename(target)
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise
    return target
