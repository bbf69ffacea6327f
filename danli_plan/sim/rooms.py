"""Living rooms, bedrooms and bathrooms, generated from a seed the way TEACh's AI2-THOR rooms are furnished:
furniture along the walls (a few pieces in the middle), fixtures on the walls, and the small objects TEACh
tasks use, each placed in a receptacle the ontology allows (some in closed drawers and cabinets).

Placement and compatibility checks are those of `danli_plan.sim.placement` (its `SceneBuilder`); this module
only adds the furniture layouts. Room sizes are multiples of 0.25 m; seen rooms have an even number of cells
along width plus depth, unseen rooms an odd one, so that no unseen floor plan is ever a seen one.
"""

from __future__ import annotations

import random
from dataclasses import dataclass, replace

from danli_plan.domain import load_domain
from danli_plan.floor_plan import CELL, rectangle
from danli_plan.navigation import OccupancyGrid
from danli_plan.sim.placement import SIZES, NoRoom, SceneBuilder, Vec
from danli_plan.sim.scene import AGENT_Y, Scene, SceneSpecError
from danli_plan.world import Agent
from danli_plan.world_io import world_from_dict


@dataclass(frozen=True)
class Piece:
    """A piece of furniture: size along the wall, height, depth from the wall; how many; where it goes."""

    cls: str
    size: Vec
    count: tuple[int, int] = (1, 1)
    place: str = "wall"  # "wall", "middle", "shelf" (on the wall, 1.2 m up) or "counter" (a vanity with a sink)
    states: tuple[tuple[str, bool], ...] = ()


@dataclass(frozen=True)
class RoomSpec:
    widths: tuple[float, float]
    depths: tuple[float, float]
    furniture: tuple[Piece, ...]
    objects: tuple[tuple[str, int, int], ...]  # class, least, most


OFF = (("isToggled", False),)
ROOM_SPECS: dict[str, RoomSpec] = {
    "living_room": RoomSpec((4.5, 6.5), (4.0, 5.5), (
        Piece("Sofa", (2.0, 0.8, 0.9)), Piece("ArmChair", (0.9, 0.9, 0.9), (1, 2)),
        Piece("CoffeeTable", (1.1, 0.45, 0.6), place="middle"), Piece("SideTable", (0.5, 0.6, 0.5), (1, 2)),
        Piece("TVStand", (1.4, 0.5, 0.45)), Piece("Dresser", (1.2, 0.9, 0.5), (0, 1)),
        Piece("Ottoman", (0.6, 0.4, 0.6), (0, 1), "middle"), Piece("FloorLamp", (0.3, 1.6, 0.3), (0, 1), states=OFF),
        Piece("HousePlant", (0.35, 0.6, 0.35), (0, 1), states=(("isFilledWithLiquid", False),)),
        Piece("GarbageCan", (0.3, 0.4, 0.3)), Piece("Shelf", (1.0, 0.03, 0.3), (1, 3), "shelf"),
    ), (("RemoteControl", 1, 3), ("Pillow", 1, 3), ("Newspaper", 0, 2), ("Book", 1, 3), ("Laptop", 0, 1),
        ("KeyChain", 1, 2), ("CreditCard", 1, 2), ("Watch", 0, 2), ("Statue", 1, 3), ("Vase", 1, 3),
        ("TissueBox", 0, 1), ("CellPhone", 0, 2), ("Box", 0, 2), ("Candle", 0, 2), ("Plate", 0, 1), ("Bowl", 0, 1))),
    "bedroom": RoomSpec((4.0, 5.5), (3.5, 5.0), (
        Piece("Bed", (1.6, 0.6, 2.1)), Piece("SideTable", (0.5, 0.6, 0.5), (1, 2)), Piece("Desk", (1.2, 0.75, 0.6)),
        Piece("Chair", (0.45, 0.9, 0.45)), Piece("Dresser", (1.2, 0.9, 0.5)), Piece("GarbageCan", (0.3, 0.4, 0.3)),
        Piece("LaundryHamper", (0.45, 0.6, 0.45), (0, 1)), Piece("Shelf", (1.0, 0.03, 0.3), (1, 2), "shelf"),
    ), (("Pillow", 1, 2), ("Laptop", 0, 1), ("Book", 1, 3), ("CellPhone", 1, 2), ("AlarmClock", 0, 1), ("CD", 0, 2),
        ("Pen", 0, 2), ("Pencil", 0, 2), ("KeyChain", 0, 2), ("CreditCard", 0, 2), ("BaseballBat", 0, 1),
        ("TennisRacket", 0, 1), ("BasketBall", 0, 1), ("TeddyBear", 0, 1), ("Watch", 0, 1), ("Cloth", 0, 1),
        ("Box", 0, 1))),
    "bathroom": RoomSpec((2.75, 4.0), (2.75, 3.75), (
        Piece("Counter", (1.2, 0.9, 0.6), place="counter"), Piece("Toilet", (0.45, 0.8, 0.7), states=(("isOpen", False),)),
        Piece("Bathtub", (1.6, 0.55, 0.75)), Piece("GarbageCan", (0.3, 0.4, 0.3)),
    ), (("SoapBar", 1, 2), ("SoapBottle", 1, 1), ("SprayBottle", 0, 1), ("Cloth", 1, 2), ("Candle", 0, 2),
        ("TissueBox", 0, 1), ("ToiletPaper", 1, 2), ("Plunger", 0, 1))),
}
EXTRA_SIZES: dict[str, Vec] = {
    "RemoteControl": (0.05, 0.03, 0.18), "Pillow": (0.45, 0.15, 0.3), "Laptop": (0.35, 0.03, 0.25),
    "AlarmClock": (0.12, 0.1, 0.06), "CD": (0.12, 0.01, 0.12), "BasketBall": (0.24, 0.24, 0.24),
    "TeddyBear": (0.25, 0.3, 0.2), "BaseballBat": (0.07, 0.07, 0.8), "TennisRacket": (0.3, 0.03, 0.65),
    "SoapBar": (0.08, 0.03, 0.05), "Plunger": (0.12, 0.45, 0.12), "ToiletPaper": (0.11, 0.1, 0.11),
    "Box": (0.3, 0.2, 0.25), "Towel": (0.4, 0.5, 0.04), "HandTowel": (0.25, 0.35, 0.04),
}
WALL_GAP = 0.02  # furniture stands this far from the wall
CLEARANCE = 0.1  # between pieces along the walls
MIDDLE_CLEARANCE = 0.75  # around a piece in the middle of the room
ATTEMPTS = 40
SHELF_HEIGHT = 1.2


class _Room:
    """Furniture being laid out in a W x D room: footprints so far, with a seeded placer."""

    def __init__(self, builder: SceneBuilder, rng: random.Random, width: float, depth: float) -> None:
        self.builder, self.rng, self.width, self.depth = builder, rng, width, depth
        self.footprints: list[tuple[float, float, float, float]] = []

    def free(self, box: tuple[float, float, float, float], gap: float) -> bool:
        x0, z0, x1, z1 = box
        if x0 < 0 or z0 < 0 or x1 > self.width or z1 > self.depth:
            return False
        return all(x0 >= b[2] + gap or b[0] >= x1 + gap or z0 >= b[3] + gap or b[1] >= z1 + gap for b in self.footprints)

    def against_wall(self, along: float, deep: float) -> tuple[str, tuple[float, float, float, float]] | None:
        """A seeded free spot along a wall for a footprint `along` x `deep`: (wall, (x0, z0, x1, z1))."""
        walls = ["north", "south", "west", "east"]
        self.rng.shuffle(walls)
        for wall in walls:
            length = self.width if wall in ("north", "south") else self.depth
            starts = [0.1 + 0.05 * k for k in range(int((length - along - 0.2) / 0.05) + 1)]
            self.rng.shuffle(starts)
            for s in starts:
                g, e = WALL_GAP, s + along
                box = {"north": (s, g, e, g + deep), "south": (s, self.depth - g - deep, e, self.depth - g),
                       "west": (g, s, g + deep, e), "east": (self.width - g - deep, s, self.width - g, e)}[wall]
                if self.free(box, CLEARANCE):
                    return wall, box
        return None

    def in_middle(self, along: float, deep: float) -> tuple[float, float, float, float] | None:
        for _ in range(200):
            x = self.rng.uniform(1.0, self.width - 1.0 - along)
            z = self.rng.uniform(1.0, self.depth - 1.0 - deep)
            box = (x, z, x + along, z + deep)
            if self.free(box, MIDDLE_CLEARANCE):
                return box
        return None

    def add(self, cls: str, box: tuple[float, float, float, float], y0: float, height: float,
            states: dict[str, bool] | None = None) -> str:
        x0, z0, x1, z1 = box
        self.footprints.append(box)
        return self.builder.add(cls, ((x0 + x1) / 2, y0 + height / 2, (z0 + z1) / 2), (x1 - x0, height, z1 - z0), states)


def _oriented(wall: str, along: float, deep: float) -> tuple[float, float]:
    return (along, deep) if wall in ("north", "south") else (deep, along)


def _furnish(room: _Room, spec: RoomSpec) -> None:
    """Place the room's furniture, then the fixtures that go with some pieces."""
    rng = room.rng
    for piece in spec.furniture:
        for _ in range(rng.randint(*piece.count)):
            along, height, deep = piece.size
            states = dict(piece.states)
            if piece.place == "middle":
                box = room.in_middle(along, deep)
                if box is None:
                    continue
                room.add(piece.cls, box, 0.0, height, states)
                continue
            spot = room.against_wall(along, deep)
            if spot is None:
                continue
            wall, box = spot
            if piece.place == "shelf":
                room.add(piece.cls, box, SHELF_HEIGHT, height)
            elif piece.place == "counter":
                _counter(room, wall, box)
            elif piece.cls == "Dresser":
                _with_drawers(room, wall, box, height)
            else:
                ident = room.add(piece.cls, box, 0.0, height, states)
                _extras(room, piece.cls, ident, wall, box, height)


def _with_drawers(room: _Room, wall: str, box: tuple[float, float, float, float], height: float) -> None:
    """A dresser: its top slab, and two drawers under it (the drawers stand in the dresser's body, as the
    kitchen's drawers stand under the countertop)."""
    x0, z0, x1, z1 = box
    room.add("Dresser", box, height - 0.05, 0.05)
    for bottom, top in ((0.05, 0.4), (0.45, height - 0.07)):
        room.builder.add("Drawer", ((x0 + x1) / 2, (bottom + top) / 2, (z0 + z1) / 2),
                         (x1 - x0 - 0.04, top - bottom, z1 - z0 - 0.04), {"isOpen": False})


def _counter(room: _Room, wall: str, box: tuple[float, float, float, float]) -> None:
    """A bathroom vanity: a countertop over two cabinets, a sink with its basin set in it, a faucet behind,
    a mirror on the wall above."""
    x0, z0, x1, z1 = box
    builder = room.builder
    builder.add("CounterTop", ((x0 + x1) / 2, 0.875, (z0 + z1) / 2), (x1 - x0, 0.05, z1 - z0))
    halves = [(x0, z0, (x0 + x1) / 2, z1), ((x0 + x1) / 2, z0, x1, z1)] if wall in ("north", "south") else \
        [(x0, z0, x1, (z0 + z1) / 2), (x0, (z0 + z1) / 2, x1, z1)]
    for a0, b0, a1, b1 in halves:
        builder.add("Cabinet", ((a0 + a1) / 2, 0.4, (b0 + b1) / 2), (a1 - a0 - 0.02, 0.7, b1 - b0 - 0.02), {"isOpen": False})
    cx, cz = (x0 + x1) / 2, (z0 + z1) / 2
    sx, sz = _oriented(wall, 0.5, 0.4)
    sink = builder.add("Sink", (cx, 0.78, cz), (sx, 0.2, sz))
    bx, bz = _oriented(wall, 0.42, 0.32)
    builder.add("SinkBasin", (cx, 0.8, cz), (bx, 0.14, bz), parent=sink)
    back = {"north": (cx, z0 + 0.04), "south": (cx, z1 - 0.04), "west": (x0 + 0.04, cz), "east": (x1 - 0.04, cz)}[wall]
    builder.add("Faucet", (back[0], 1.0, back[1]), (0.05, 0.2, 0.05), {"isToggled": False})
    mx, mz = _oriented(wall, 0.6, 0.02)
    wall_at = {"north": (cx, 0.01), "south": (cx, room.depth - 0.01), "west": (0.01, cz), "east": (room.width - 0.01, cz)}[wall]
    builder.add("Mirror", (wall_at[0], 1.5, wall_at[1]), (mx, 0.8, mz), {"isDirty": room.rng.random() < 0.3})


def _extras(room: _Room, cls: str, ident: str, wall: str, box: tuple[float, float, float, float], height: float) -> None:
    """Fixtures that come with a piece: a television on the TV stand, a lamp on a side table, a basin in the
    bathtub, a towel on a holder by the bathtub, toilet paper on a hanger by the toilet."""
    builder, rng = room.builder, room.rng
    x0, z0, x1, z1 = box
    cx, cz = (x0 + x1) / 2, (z0 + z1) / 2
    if cls == "TVStand":
        tx, tz = _oriented(wall, 1.1, 0.1)
        builder.add("Television", (cx, height + 0.33, cz), (tx, 0.65, tz), {"isToggled": False})
    elif cls == "SideTable" and rng.random() < 0.6:
        builder.add("DeskLamp", (cx, height + 0.2, cz), (0.15, 0.4, 0.15), {"isToggled": False})
    elif cls == "Bathtub":
        builder.bodies[builder.add("BathtubBasin", (cx, 0.35, cz), (x1 - x0 - 0.12, 0.35, z1 - z0 - 0.12))].parents.append(ident)
        _hanging(room, wall, box, "TowelHolder", "Towel", (0.5, 0.04, 0.08), 1.2)
    elif cls == "Toilet":
        _hanging(room, wall, box, "ToiletPaperHanger", None, (0.15, 0.06, 0.1), 0.7)


def _hanging(room: _Room, wall: str, box: tuple[float, float, float, float], holder: str, hung: str | None,
             size: Vec, y: float) -> None:
    """A holder on the wall just past one end of a piece, and what hangs on it."""
    x0, z0, x1, z1 = box
    along, height, deep = size
    if wall in ("north", "south"):
        x = x1 + 0.1 + along / 2 if x1 + 0.2 + along < room.width else x0 - 0.1 - along / 2
        z = deep / 2 if wall == "north" else room.depth - deep / 2
        dims = (along, height, deep)
    else:
        z = z1 + 0.1 + along / 2 if z1 + 0.2 + along < room.depth else z0 - 0.1 - along / 2
        x = deep / 2 if wall == "west" else room.width - deep / 2
        dims = (deep, height, along)
    ident = room.builder.add(holder, (x, y, z), dims)
    if hung is not None:
        hx, hy, hz = EXTRA_SIZES[hung]
        hdims = (hx, hy, hz) if wall in ("north", "south") else (hz, hy, hx)
        room.builder.add(hung, (x, y - hy / 2, z), hdims, parent=ident)


def _wall_fixtures(room: _Room) -> None:
    """A light switch on the south wall."""
    rng = room.rng
    room.builder.add("LightSwitch", (rng.uniform(0.5, room.width - 0.5), 1.3, room.depth - 0.01), (0.08, 0.12, 0.02),
                     {"isToggled": rng.random() < 0.8})


def _objects(builder: SceneBuilder, rng: random.Random, spec: RoomSpec) -> None:
    """The room's small objects, each in a seeded compatible receptacle with room; closed drawers and
    cabinets are receptacles too (what goes there is hidden)."""
    present = {item.cls for item in builder.bodies.values()}
    for cls, least, most in spec.objects:
        homes = sorted(builder.receptacles(cls) & present)
        for _ in range(rng.randint(least, most)):
            parents = [i.id for i in builder.bodies.values() if i.cls in homes]
            rng.shuffle(parents)
            for parent in parents:
                try:
                    builder.place(cls, parent, size=EXTRA_SIZES.get(cls) or SIZES[cls])
                    break
                except NoRoom:
                    continue


def sizes_for(split: str, spec: RoomSpec) -> list[tuple[float, float]]:
    """The (width, depth) of the split's floor plans: even (seen) or odd (unseen) cell counts."""
    parity = 0 if split == "seen" else 1
    result = []
    w = spec.widths[0]
    while w <= spec.widths[1] + 1e-9:
        d = spec.depths[0]
        while d <= spec.depths[1] + 1e-9:
            if (round(w / CELL) + round(d / CELL)) % 2 == parity:
                result.append((w, d))
            d += CELL
        w += CELL
    return result


def generate_room(seed: int, room: str, split: str) -> Scene:
    """A seeded living room, bedroom or bathroom as a Scene (see `scene_generation.generate_scene`)."""
    domain = load_domain("teach")
    spec = ROOM_SPECS[room]
    for attempt in range(ATTEMPTS):
        rng = random.Random(f"{room}-{split}-{seed}-{attempt}")
        width, depth = rng.choice(sizes_for(split, spec))
        builder = SceneBuilder(domain.ontology, rng)
        layout = _Room(builder, rng, width, depth)
        _furnish(layout, spec)
        _wall_fixtures(layout)
        _objects(builder, rng, spec)
        data = {"schema_version": 1, "domain": "teach", "agent": {"position": None, "heading": 0, "holding": None},
                "instances": [item.to_json() for item in builder.bodies.values()]}
        world = world_from_dict(data, domain.ontology, f"generated {room} {seed}")
        plan = rectangle(0.0, 0.0, width, depth, f"{room}-{width:g}x{depth:g}", room)
        grid = OccupancyGrid.from_scene(plan, world, domain.ontology)
        region = grid.largest_region()
        if len(region) < 0.6 * grid.free.sum() or len(region) < 12:
            continue
        row, column = rng.choice(region)
        x, z = grid.centre(row, column)
        agent = Agent((x, AGENT_Y, z), float(rng.choice((0, 90, 180, 270))), None)
        return Scene(plan, replace(world, agent=agent), f"{split}_{room}_{seed:04d}", split, seed)
    raise SceneSpecError(f"{room} {seed}: no layout with enough open floor in {ATTEMPTS} attempts")
