"""What interactions do: the rules of AI2-THOR and TEACh as the PDDL domain (domains/teach/domain.pddl)
models them, with the roles (`isSink`, `isCookware`, `locksWhenOn`, ...) and links (knob -> burner,
faucet -> sink) taken from the domain's planning.json.

`interact` checks an action's preconditions on a target the agent can see and reach, and either changes
the household and returns None, or changes nothing and returns the reason it failed. `settle` then applies
the lasting effects of running appliances (see docs/simulator.md for where they go beyond the PDDL model).
"""

from __future__ import annotations

from danli_plan.sim.household import Household
from danli_plan.sim.placement import Body

WATER = {"isFilledWithLiquid": True, "simbotIsFilledWithWater": True, "simbotIsFilledWithCoffee": False}
COFFEE = {"isFilledWithLiquid": True, "simbotIsFilledWithCoffee": True, "simbotIsFilledWithWater": False}
EMPTY = {"isFilledWithLiquid": False, "simbotIsFilledWithWater": False, "simbotIsFilledWithCoffee": False}


def interact(house: Household, action: str, target: str) -> str | None:
    """Apply an interaction to a visible, reachable target; the failure reason, or None on success."""
    rule = RULES.get(action)
    if rule is None:
        return "unknown action"
    reason = rule(house, house.bodies[target])
    if reason is None:
        house.changed(geometry=action in MOVES_THINGS)
        settle(house)
        house.changed()
    return reason


# Actions after which things may show elsewhere or differently (moved, opened, sliced, taken in hand).
MOVES_THINGS = frozenset({"Pickup", "Place", "Open", "Close", "Slice"})


def pickup(house: Household, body: Body) -> str | None:
    if not house.affords(body.cls, "pickupable"):
        return "not pickupable"
    if house.holding is not None:
        return "hand full"
    if house.locked(body.id):
        return "blocked"
    body.parents = []
    house.holding = body.id
    return None


def place(house: Household, receptacle: Body) -> str | None:
    if house.holding is None:
        return "hand empty"
    held = house.bodies[house.holding]
    if not house.affords(receptacle.cls, "receptacle"):
        return "not a receptacle"
    if receptacle.cls not in house.ontology.classes[held.cls].receptacles:
        return "not compatible"
    if house.affords(receptacle.cls, "openable") and not receptacle.state("isOpen"):
        return "closed"
    if house.locked(receptacle.id):
        return "blocked"
    if house.role("singleSlot", receptacle.cls) and house.children(receptacle.id):
        return "receptacle full"
    spot = house.free_spot(receptacle.id, held.id)
    if spot is None:
        return "receptacle full"
    centroid = held.centroid
    house.move(held.id, (spot[0] - centroid[0], spot[1] - centroid[1], spot[2] - centroid[2]))
    held.parents = [receptacle.id]
    house.holding = None
    return None


def open_(house: Household, body: Body) -> str | None:
    if not house.affords(body.cls, "openable"):
        return "not openable"
    if body.state("isOpen"):
        return "already open"
    if house.locked(body.id):
        return "blocked"
    body.states["isOpen"] = True
    if house.role("isMicrowave", body.cls):
        body.states["isToggled"] = False
    if body.id in house.slides:
        house.move(body.id, house.slides[body.id])
    return None


def close(house: Household, body: Body) -> str | None:
    if not house.affords(body.cls, "openable"):
        return "not openable"
    if not body.state("isOpen"):
        return "already closed"
    body.states["isOpen"] = False
    if body.id in house.slides:
        house.move(body.id, tuple(-v for v in house.slides[body.id]))  # type: ignore[arg-type]
    return None


def toggle_on(house: Household, body: Body) -> str | None:
    if not house.toggleable(body.cls):
        return "not toggleable"
    if body.state("isToggled"):
        return "already on"
    if house.locked(body.id):
        return "blocked"
    if house.role("isMicrowave", body.cls) and body.state("isOpen"):
        return "door open"
    body.states["isToggled"] = True
    if body.id in house.controls:
        house.bodies[house.controls[body.id]].states["isToggled"] = True
    return None


def toggle_off(house: Household, body: Body) -> str | None:
    if not house.toggleable(body.cls):
        return "not toggleable"
    if not body.state("isToggled"):
        return "already off"
    body.states["isToggled"] = False
    if body.id in house.controls:
        house.bodies[house.controls[body.id]].states["isToggled"] = False
    return None


def slice_(house: Household, body: Body) -> str | None:
    """Slicing replaces the whole in the room by its slices `<Slice>_from_<whole>_<n>` (the compiler's names
    for potential slices), laid side by side in its box with its parents; the whole stays in the world state
    with `isSliced`."""
    spec = house.domain.slices.get(body.cls)
    if spec is None or not house.affords(body.cls, "sliceable"):
        return "not sliceable"
    if body.state("isSliced"):
        return "already sliced"
    if house.holding is None or not house.role("isSliceTool", house.bodies[house.holding].cls):
        return "no knife"
    if house.locked(body.id):
        return "blocked"
    body.states["isSliced"] = True
    house.gone.add(body.id)
    (x0, y0, z0), (x1, y1, z1) = body.lo, body.hi  # type: ignore[misc]
    along_x = x1 - x0 >= z1 - z0
    inherited = {k: v for k, v in body.states.items() if k in ("isCooked", "isDirty")}
    for n in range(spec.max):
        a, b = n / spec.max, (n + 1) / spec.max
        if along_x:
            lo, hi = (x0 + a * (x1 - x0), y0, z0), (x0 + b * (x1 - x0), y1, z1)
        else:
            lo, hi = (x0, y0, z0 + a * (z1 - z0)), (x1, y1, z0 + b * (z1 - z0))
        kept = {k: v for k, v in inherited.items() if house.affords(spec.slice, house.ontology.state_affordances[k])}
        states = {**house.default_states(spec.slice), **kept}
        ident = f"{spec.slice}_from_{body.id}_{n + 1}"
        house.bodies[ident] = Body(ident, spec.slice, states, list(body.parents), lo, hi)
    return None


def pour(house: Household, target: Body) -> str | None:
    if house.holding is None:
        return "hand empty"
    held = house.bodies[house.holding]
    if not held.state("isFilledWithLiquid"):
        return "nothing to pour"
    if target.id == held.id:
        return "not compatible"
    if house.role("isSink", target.cls):
        held.states.update(EMPTY)
        return None
    if not house.affords(target.cls, "fillable"):
        return "cannot pour there"
    if target.state("isFilledWithLiquid"):
        return "already filled"
    liquid = COFFEE if held.state("simbotIsFilledWithCoffee") else WATER
    target.states.update(liquid)
    held.states.update(EMPTY)
    return None


RULES = {"Pickup": pickup, "Place": place, "Open": open_, "Close": close, "ToggleOn": toggle_on,
         "ToggleOff": toggle_off, "Slice": slice_, "Pour": pour}


def settle(house: Household) -> None:
    """Lasting effects of what is running: water from a faucet rinses and fills what is in its sink; a lit
    burner cooks what is in the cookware on it (and boils what is in water there); a closed microwave that is
    on cooks what is in it and in the containers in it, and boils what is in water there; a toaster that is
    on toasts the bread slices in it; a coffee machine that is on fills the mug in it with coffee."""
    bodies = house.bodies
    for faucet, sink in house.feeds.items():
        if bodies[faucet].state("isToggled"):
            for ident in house.children(sink):
                _rinse(house, bodies[ident])
    for body in list(bodies.values()):
        if body.id in house.gone or not body.state("isToggled"):
            continue
        if house.role("isStoveBurner", body.cls):
            for pan in (bodies[i] for i in house.children(body.id)):
                if house.role("isCookware", pan.cls):
                    _heat(house, pan)
        elif house.role("isMicrowave", body.cls) and not body.state("isOpen"):
            _heat(house, body)
            for container in house.children(body.id):
                _heat(house, bodies[container])
        elif house.role("isToaster", body.cls):
            for ident in house.children(body.id):
                if house.role("isToastable", bodies[ident].cls):
                    bodies[ident].states["isCooked"] = True
        elif house.role("isCoffeeMachine", body.cls):
            for ident in house.children(body.id):
                if house.role("isCoffeeFillable", bodies[ident].cls):
                    bodies[ident].states.update(COFFEE)


def _rinse(house: Household, body: Body) -> None:
    if house.affords(body.cls, "dirtyable"):
        body.states["isDirty"] = False
    if house.affords(body.cls, "fillable"):
        body.states.update(WATER)


def _heat(house: Household, container: Body) -> None:
    """Cook what is in or on the container, and boil what is boilable if the container holds water."""
    water = container.state("simbotIsFilledWithWater")
    for ident in house.children(container.id):
        food = house.bodies[ident]
        if house.affords(food.cls, "cookable"):
            food.states["isCooked"] = True
        if water and house.role("isBoilable", food.cls):
            food.states["simbotIsBoiled"] = True
            food.states["isCooked"] = True
