"""Neural front-ends behind the core's protocols: the learned subgoal predictor (`learned.predictor`).

Importing this package needs nothing beyond the core; its modules need the `learned` extra (torch,
transformers, tokenizers, safetensors), which `require_learned_extra` checks before a command uses them.
"""

from __future__ import annotations

import importlib

from danli_plan.errors import MissingExtraError

LEARNED_PACKAGES = ("torch", "transformers", "tokenizers", "safetensors")


def require_learned_extra(what: str) -> None:
    """Raise MissingExtraError, naming the packages and the install command, unless all are importable."""
    missing = []
    for name in LEARNED_PACKAGES:
        try:
            importlib.import_module(name)
        except ImportError:
            missing.append(name)
    if missing:
        raise MissingExtraError(f"{what} needs the learned extra ({', '.join(missing)} not installed): "
                                f"pip install torch==2.13.0 && pip install -e '.[learned]'")
