"""Generate the example TEACh-size kitchen world states under ``examples/``.

The scene logic lives in ``danli_plan.sim.kitchens`` (`generate_kitchen`); this script writes its world state
to a file, one instance per line. Output is deterministic for a given ``--seed``.

Variants:

* ``full`` (default): every object present and observed.
* ``unobserved``: the same scene without the coffee machine, the knives and the mugs (planners
  must search for them), and with ten objects in closed cabinets and drawers marked
  ``"observed": false``.

With ``--objects LO HI``, a seeded variation of the kitchen with between LO and HI instances
(varied fixtures, clutter and initial states) instead of the example scene.

Usage::

    python scripts/make_example_kitchen.py --seed 0 --out examples/kitchen.json
    python scripts/make_example_kitchen.py --seed 0 --variant unobserved --out examples/kitchen_unobserved.json
    python scripts/make_example_kitchen.py --seed 7 --objects 60 130 --out /tmp/kitchen7.json
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path

from danli_plan.errors import DanliError
from danli_plan.files import atomic_write
from danli_plan.sim.kitchens import VARIANTS, generate_kitchen, kitchen_json_text

REPO_ROOT = Path(__file__).resolve().parent.parent


def parse_args(argv: Sequence[str] | None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=(__doc__ or "").split("\n\n")[0])
    parser.add_argument("--seed", type=int, default=0, help="seed for clutter and positions (default 0)")
    parser.add_argument("--out", type=Path, default=REPO_ROOT / "examples" / "kitchen.json", help="output JSON file")
    parser.add_argument("--variant", choices=VARIANTS, default="full",
                        help="`full` (default) or `unobserved` (no coffee machine, knives or mugs; hidden objects)")
    parser.add_argument("--objects", type=int, nargs=2, metavar=("LO", "HI"),
                        help="a generated variation with LO to HI instances instead of the example kitchen")
    return parser.parse_args(argv)


def main(argv: Sequence[str] | None = None) -> int:
    args = parse_args(argv)
    try:
        world = generate_kitchen(args.seed, args.variant, tuple(args.objects) if args.objects else None)
        atomic_write(args.out, kitchen_json_text(world))
    except DanliError as error:
        print(f"make_example_kitchen: {error}", file=sys.stderr)
        return 1
    except OSError as error:
        print(f"make_example_kitchen: {args.out}: cannot write ({error.strerror})", file=sys.stderr)
        return 1
    print(f"wrote {args.out}: {len(world['instances'])} instances")
    return 0


if __name__ == "__main__":
    sys.exit(main())
