"""The rules a built kitchen must keep: well-formed ids, states its classes afford, compatible parents,
boxes on the floor plan and in/on their parents without stray intersections, knobs paired with burners,
and what the sink basin holds. Each broken rule is a SceneError saying which."""

from __future__ import annotations

from danli_plan.sim.kitchen_layout import FLOOR_X, FLOOR_Z
from danli_plan.sim.placement import Body, SceneBuilder, SceneError, overlap


def check_scene(scene: SceneBuilder, count: tuple[int, int] | None, example_sink: bool = True) -> None:
    """Raise a SceneError on any broken rule; `count` is the allowed range of instances, if any."""
    check_ids(scene)
    check_states(scene)
    for item in scene.bodies.values():
        for parent in item.parents:
            scene.check_compatible(item.cls, scene.bodies[parent].cls)
    check_geometry(scene)
    check_knobs(scene)
    check_sink(scene, example_sink)
    n = len(scene.bodies)
    if count is not None and not count[0] <= n <= count[1]:
        raise SceneError(f"{n} instances; expected {count[0]} to {count[1]}")


def check_ids(scene: SceneBuilder) -> None:
    for ident, item in scene.bodies.items():
        if ident != item.id or not ident.startswith(item.cls + "_") or not ident.rsplit("_", 1)[1].isdigit():
            raise SceneError(f"bad id `{ident}` for class {item.cls}")


def check_states(scene: SceneBuilder) -> None:
    for item in scene.bodies.values():
        for state, value in item.states.items():
            affordance = scene.ontology.state_affordances.get(state)
            if affordance is None or not scene.affords(item.cls, affordance):
                raise SceneError(f"{item.id}: state {state} needs affordance {affordance or '?'}")
            if not isinstance(value, bool):
                raise SceneError(f"{item.id}: state {state} must be true or false")
        filled = item.states.get("isFilledWithLiquid", False)
        liquids = [s for s in ("simbotIsFilledWithWater", "simbotIsFilledWithCoffee") if item.states.get(s)]
        if filled != bool(liquids) or len(liquids) > 1:
            raise SceneError(f"{item.id}: isFilledWithLiquid must go with exactly one simbotIsFilledWith* state")


def check_geometry(scene: SceneBuilder) -> None:
    """Everything on the floor plan; contents inside/on their parent's box; no stray intersections."""
    items = list(scene.bodies.values())
    placement = scene.ontology.placement
    for item in items:
        (x0, y0, z0), (x1, _, z1) = item.box
        if x0 < FLOOR_X[0] - 1e-6 or x1 > FLOOR_X[1] + 1e-6 or z0 < FLOOR_Z[0] - 1e-6 or z1 > FLOOR_Z[1] + 1e-6 or y0 < -1e-6:
            raise SceneError(f"{item.id} is outside the kitchen")
        for parent_id in item.parents:
            parent = scene.bodies[parent_id]
            (px0, py0, pz0), (px1, py1, pz1) = parent.box
            x, y, z = item.centroid
            top = py1 + (item.size[1] if scene.on_top(parent.cls) else 0.0)
            if not (px0 <= x <= px1 and pz0 <= z <= pz1 and py0 <= y <= top):
                raise SceneError(f"{item.id} at {item.centroid} is not in/on {parent_id}")
    ancestors = {item.id: set(scene.ancestors(item.id)) for item in items}
    by_x = sorted(items, key=lambda i: i.box[0][0])  # sweep along x: only boxes whose x ranges meet can intersect
    for n, a in enumerate(by_x):
        for b in by_x[n + 1:]:
            if b.box[0][0] >= a.box[1][0]:
                break
            if not overlap(*a.box, *b.box):
                continue
            related = b.id in ancestors[a.id] or a.id in ancestors[b.id]
            if not related and (a.cls, b.cls) not in placement.set_into and (b.cls, a.cls) not in placement.set_into:
                raise SceneError(f"{a.id} and {b.id} intersect")


def _distance(a: Body, b: Body) -> float:
    return sum((p - q) ** 2 for p, q in zip(a.centroid, b.centroid, strict=True)) ** 0.5


def check_knobs(scene: SceneBuilder) -> None:
    """Each knob's nearest burner is a different burner, and that burner's nearest knob is the knob."""
    knobs, burners = scene.of_class("StoveKnob"), scene.of_class("StoveBurner")
    if len(knobs) != len(burners):
        raise SceneError(f"{len(knobs)} knobs for {len(burners)} burners")
    for knob in knobs:
        burner = min(burners, key=lambda b: _distance(knob, b))
        if min(knobs, key=lambda k: _distance(k, burner)) is not knob:
            raise SceneError(f"{knob.id} and {burner.id} are not a nearest pair")


def check_sink(scene: SceneBuilder, example: bool = True) -> None:
    """The basin holds exactly one dirty plate (the example) or at most one dirty dish (generated
    scenes), and every faucet is nearest the basin."""
    for basin in scene.of_class("SinkBasin"):
        contents = [scene.bodies[c] for c in scene.children(basin.id)]
        if example:
            if len(contents) != 1 or contents[0].cls != "Plate" or not contents[0].states.get("isDirty"):
                raise SceneError(f"{basin.id} must hold exactly one dirty Plate, holds {[c.id for c in contents]}")
        elif len(contents) > 1 or any(not c.states.get("isDirty") for c in contents):
            raise SceneError(f"{basin.id} must hold at most one dirty dish, holds {[c.id for c in contents]}")
    sinks = scene.of_class("Sink") + scene.of_class("SinkBasin")
    for faucet in scene.of_class("Faucet"):
        if min(sinks, key=lambda s: _distance(faucet, s)).cls != "SinkBasin":
            raise SceneError(f"{faucet.id} is nearer the Sink than the SinkBasin")
