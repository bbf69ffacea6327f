"""Generated TEACh-size kitchens: the example kitchen of ``examples/`` and seeded variations of it.

`generate_kitchen(seed)` builds the scene of ``examples/kitchen.json`` and returns its world-state JSON dict
(docs/world-state.md). The scene imitates an AI2-THOR kitchen: three countertops (one an island), a row of
lower cabinets with drawers, upper cabinets, a fridge, a sink with its basin and faucet, a four-burner stove
with one knob per burner, small appliances, a dining table with chairs, wall shelves, and 110-130 instances
in all (fixtures, the objects TEACh tasks need, and seeded clutter).

Receptacle compatibility comes from the domain's ontology (`ObjectClass.receptacles`); a scene that would
place an object in a receptacle the ontology does not allow is a `SceneError`. That table only covers
objects the agent can pick up; the few fixed or heavy objects that stand in or on something in a real
AI2-THOR kitchen (the basin in the sink, appliances on a countertop, the house plant on the table) are
allowed by name in the ontology's `placement.mounts`, and any other placement of an object that cannot be picked up is an error.

Variants:

* ``full`` (default): every object present and observed.
* ``unobserved``: the same scene without the coffee machine, the knives and the mugs (planners must search
  for them), and with ten objects in closed cabinets and drawers marked ``"observed": false``.

With ``objects=(lo, hi)`` the kitchen is a seeded variation instead: an instance count drawn in
[lo, hi], reached by varying the number of cabinets, drawers, burners, chairs, stools and shelves, the
number of dishes, utensils and food items, and the amount of clutter; and varied initial states (dirty
dishes, what the sink basin holds, a filled cup or bottle, a mug of coffee, open cabinets, objects in
closed cabinets and the fridge, some of them ``"observed": false``, where the agent stands). Every
scene keeps at least one instance of each class TEACh tasks need (a pot, a pan, a kettle, plates,
bowls, a mug, a cup, a knife, bread, lettuce, a tomato, an egg, a potato, an apple, a bottle), so the
subgoals of `danli_plan.problem_sets` can be planned.

Output is deterministic for given arguments. The module reads no file at import; the ontology comes from
``load_domain("teach")`` when a kitchen is generated.

The pieces: `kitchen_layout` (fixtures), `kitchen_example` (the example's objects), `kitchen_generator`
(seeded variations), `kitchen_clutter`, `kitchen_unobserved` (the variant), `scene_checks`, all placing
with `placement.SceneBuilder`.
"""

from __future__ import annotations

import json
import random
from typing import Any

from danli_plan.sim.kitchen_example import build_example_scene
from danli_plan.sim.kitchen_generator import build_generated_scene
from danli_plan.sim.kitchen_layout import AGENT_POSITION
from danli_plan.sim.kitchen_unobserved import UNOBSERVED_COUNT
from danli_plan.sim.placement import SceneBuilder, SceneError

__all__ = ["VARIANTS", "SceneError", "generate_kitchen", "kitchen_json_text"]

SCHEMA_VERSION = 1
VARIANTS = ("full", "unobserved")


def comment_for(variant: str, scene: SceneBuilder, seed: int | None = None) -> str:
    n = len(scene.bodies)
    if seed is not None:
        hidden = sum(not i.observed for i in scene.bodies.values())
        what = " without its coffee machine, knives and mugs" if variant == "unobserved" else ""
        return (f"A generated TEACh-style kitchen (seed {seed}, {n} instances){what}: countertops and an island, "
                f"cabinets, drawers and fridge with contents, a sink basin, a stove, appliances and clutter; "
                f"{hidden} objects in closed containers are unobserved.")
    if variant == "unobserved":
        return (f"The example TEACh-size kitchen ({n} instances) without its coffee machine, knives and mugs, "
                f"which planners must Search for; {UNOBSERVED_COUNT} objects in closed cabinets and drawers are unobserved.")
    return (f"A TEACh-size AI2-THOR-style kitchen ({n} instances): countertops and an island, closed cabinets, drawers "
            "and fridge with contents, a sink basin holding one dirty plate, a four-burner stove, appliances and clutter.")


def agent_position(seed: int, objects: tuple[int, int] | None) -> list[float]:
    if objects is None:
        return list(AGENT_POSITION)
    rng = random.Random(f"agent-{seed}")
    return [round(rng.uniform(2.6, 5.6), 2), AGENT_POSITION[1], round(rng.uniform(2.6, 4.7), 2)]


def generate_kitchen(seed: int, variant: str = "full", objects: tuple[int, int] | None = None) -> dict[str, Any]:
    """The world-state JSON dict of a kitchen (docs/world-state.md), deterministic for the arguments.

    Without `objects`, the example kitchen: ``generate_kitchen(0)`` is ``examples/kitchen.json`` and
    ``generate_kitchen(0, "unobserved")`` is ``examples/kitchen_unobserved.json``. With ``objects=(lo, hi)``,
    a seeded variation with between lo and hi instances (see the module docstring). A scene that cannot
    be built or breaks a rule raises a SceneError (a DanliError) saying why.
    """
    from danli_plan.domain import load_domain

    if variant not in VARIANTS:
        raise SceneError(f"variant `{variant}`: expected one of {', '.join(VARIANTS)}")
    if isinstance(seed, bool) or not isinstance(seed, int):
        raise SceneError(f"seed: expected an integer, found {seed!r}")
    ontology = load_domain("teach").ontology
    if objects is None:
        scene = build_example_scene(seed, variant, ontology)
    else:
        if (not isinstance(objects, (tuple, list)) or len(objects) != 2
                or not all(isinstance(v, int) and not isinstance(v, bool) for v in objects)):
            raise SceneError(f"objects: expected (lo, hi), two integers, found {objects!r}")
        lo, hi = objects
        if not 0 < lo <= hi:
            raise SceneError(f"objects: expected 0 < lo <= hi, found ({lo}, {hi})")
        scene = build_generated_scene(seed, variant, (lo, hi), ontology)
    return {
        "schema_version": SCHEMA_VERSION,
        "domain": "teach",
        "comment": comment_for(variant, scene, None if objects is None else seed),
        "agent": {"position": agent_position(seed, objects), "heading": 0, "holding": None},
        "instances": [body.to_json() for body in scene.bodies.values()],
    }


def kitchen_json_text(world: dict[str, Any]) -> str:
    """The world-state file text, one instance per line (like examples/coffee_small.json)."""
    head = {k: v for k, v in world.items() if k != "instances"}
    lines = ["{"] + [f" {json.dumps(k)}: {json.dumps(v)}," for k, v in head.items()]
    lines.append(' "instances": [')
    lines.append(",\n".join(f"  {json.dumps(entry)}" for entry in world["instances"]))
    lines += [" ]", "}"]
    return "\n".join(lines) + "\n"
