"""The fixtures of the generated kitchens: countertops, cabinets, drawers, appliances, furniture and wall
fixtures of a 6 x 5 m AI2-THOR-style kitchen, and which optional ones a kitchen has (`KitchenLayout`)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

from danli_plan.sim.placement import SIZES, SceneBuilder

FLOOR_X = (0.0, 6.0)
FLOOR_Z = (0.0, 5.0)
AGENT_POSITION = (3.0, 0.9, 2.5)
LOWER_COLUMNS = ((0.9, 1.3), (1.3, 1.7), (2.5, 2.9), (2.9, 3.3), (4.5, 5.0), (5.0, 5.5), (5.5, 6.0))
UPPER_COLUMNS = ((0.9, 1.6), (2.6, 3.3), (4.5, 5.25), (5.25, 6.0))
BURNER_XS = (3.45, 3.75, 4.05, 4.35)
CHAIR_SPOTS = ((0.9, 3.1), (1.5, 3.1), (1.2, 4.55), (2.15, 3.8))
STOOL_XS = (2.5, 3.5)
SHELF_YS = (1.2, 1.6)


@dataclass(frozen=True)
class KitchenLayout:
    """Which optional fixtures a kitchen has (indexes into the column, burner, chair... tables above)."""

    lower: tuple[int, ...] = tuple(range(len(LOWER_COLUMNS)))
    upper: tuple[int, ...] = tuple(range(len(UPPER_COLUMNS)))
    drawers: tuple[int, ...] = tuple(range(len(LOWER_COLUMNS)))
    burners: tuple[int, ...] = tuple(range(len(BURNER_XS)))
    stools: tuple[int, ...] = tuple(range(len(STOOL_XS)))
    chairs: tuple[int, ...] = (0, 1, 2)
    shelves: tuple[int, ...] = tuple(range(len(SHELF_YS)))
    states: dict[str, dict[str, bool]] = field(default_factory=dict)
    """Fixture states by id that differ from the example's (an open cabinet, blinds shut)."""

    def fixture_count(self) -> int:
        # counters, sink cabinet, fridge, sink, basin, faucet, microwave, toaster, coffee machine, garbage
        # can, table, window, blinds, light switch, house plant; knobs go with burners
        return (17 + len(self.lower) + len(self.upper) + len(self.drawers) + 2 * len(self.burners)
                + len(self.stools) + len(self.chairs) + len(self.shelves))


def build_fixtures(scene: SceneBuilder, layout: KitchenLayout = KitchenLayout()) -> None:
    """Countertops, cabinets, drawers, appliances, furniture and wall fixtures (ids in creation order)."""
    def add(cls: str, centroid: Sequence[float], size: Sequence[float], states: dict[str, bool] | None = None,
            parent: str | None = None) -> str:
        ident = f"{cls}_{scene.counters.get(cls, 0)}"
        return scene.add(cls, centroid, size, {**(states or {}), **layout.states.get(ident, {})}, parent)

    # Countertops: back-left run with the sink, back-right run, and the island.
    add("CounterTop", (2.1, 0.9, 0.325), (2.4, 0.05, 0.65))
    add("CounterTop", (5.25, 0.9, 0.325), (1.5, 0.05, 0.65))
    add("CounterTop", (3.0, 0.4625, 1.6), (1.8, 0.925, 0.9))  # island, a solid block
    # Lower cabinets (one under the sink) with a drawer above each of the others.
    for x0, x1 in (LOWER_COLUMNS[k] for k in layout.lower):
        add("Cabinet", ((x0 + x1) / 2, 0.35, 0.31), (x1 - x0 - 0.02, 0.6, 0.58))
    add("Cabinet", (2.1, 0.25, 0.31), (0.78, 0.4, 0.58))  # under the sink
    for x0, x1 in (UPPER_COLUMNS[k] for k in layout.upper):  # upper cabinets
        add("Cabinet", ((x0 + x1) / 2, 1.85, 0.175), (x1 - x0 - 0.02, 0.7, 0.35))
    for x0, x1 in (LOWER_COLUMNS[k] for k in layout.drawers):
        add("Drawer", ((x0 + x1) / 2, 0.775, 0.31), (x1 - x0 - 0.02, 0.15, 0.58))
    add("Fridge", (0.45, 0.9, 0.4), (0.85, 1.8, 0.78))
    # Sink set into CounterTop_0; the basin is in the sink, the faucet behind it (closer to the basin).
    add("Sink", (2.1, 0.7, 0.33), (0.8, 0.45, 0.6))
    add("SinkBasin", (2.1, 0.785, 0.35), (0.66, 0.17, 0.44), parent="Sink_0")
    add("Faucet", (2.1, 1.075, 0.06), (0.08, 0.3, 0.08), {"isToggled": False})
    # Stove between the two back runs: burners in a row, each knob right in front of its burner.
    for x in (BURNER_XS[k] for k in layout.burners):
        add("StoveBurner", (x, 0.93, 0.3), (0.25, 0.02, 0.25), {"isToggled": False})
    for x in (BURNER_XS[k] for k in layout.burners):
        add("StoveKnob", (x, 0.85, 0.66), (0.05, 0.05, 0.03), {"isToggled": False})
    add("Microwave", (5.6, 1.075, 0.3), (0.5, 0.3, 0.4), {"isOpen": False, "isToggled": False}, parent="CounterTop_1")
    add("Toaster", (1.1, 1.025, 0.3), (0.28, 0.2, 0.18), {"isToggled": False}, parent="CounterTop_0")
    add("CoffeeMachine", (4.85, 1.1, 0.25), (0.25, 0.35, 0.3), {"isToggled": False}, parent="CounterTop_1")
    add("GarbageCan", (0.25, 0.3, 1.2), (0.35, 0.6, 0.35))
    for x in (STOOL_XS[k] for k in layout.stools):
        add("Stool", (x, 0.35, 2.35), (0.35, 0.7, 0.35))
    add("DiningTable", (1.2, 0.3875, 3.8), (1.4, 0.775, 0.9))
    for x, z in (CHAIR_SPOTS[k] for k in layout.chairs):
        add("Chair", (x, 0.45, z), (0.45, 0.9, 0.45))
    add("Window", (2.1, 1.7, 0.02), (0.9, 0.8, 0.04))
    add("Blinds", (2.1, 1.95, 0.055), (0.9, 0.3, 0.03), {"isOpen": True})
    add("LightSwitch", (5.98, 1.3, 4.2), (0.02, 0.12, 0.08), {"isToggled": True})
    for y in (SHELF_YS[k] for k in layout.shelves):
        add("Shelf", (0.15, y, 2.4), (0.3, 0.03, 1.0))
    add("HousePlant", (1.2, 0.95, 3.8), (0.25, 0.35, 0.25), {"isFilledWithLiquid": False}, parent="DiningTable_0")


def add_paper_towel_roll(scene: SceneBuilder) -> None:
    """The ontology lists no receptacle for PaperTowelRoll, so it stands on CounterTop_0 without a parent."""
    if scene.receptacles("PaperTowelRoll"):
        scene.place("PaperTowelRoll", "CounterTop_0")
        return
    counter = scene.bodies["CounterTop_0"]
    size = SIZES["PaperTowelRoll"]
    scene.add("PaperTowelRoll", (3.15, counter.box[1][1] + size[1] / 2, 0.12), size)
