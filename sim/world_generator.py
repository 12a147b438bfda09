"""Random but valid house layouts (schema ``errand/world/v1``), for testing on unseen houses.

    data = generate_world(7, rooms=8)          # a dict, as read from a world file
    world = parse_world(data, file="gen7.yaml")

Rooms tile a rectangle by recursive splitting (varied sizes, sometimes a long thin hallway,
sometimes a corner dropped for an L-shaped outline); doors on shared walls connect every room
(a spanning tree plus a few extra doors); furniture suited to the room type stands along the
walls or in the middle (catalog default sizes); objects rest on the furniture (auto-arranged
by the loader). The generator keeps the house *fair* for a 0.55 m robot: after every piece of
furniture it checks on a grid that the free space, shrunk by ``FAIR_CLEARANCE_M``, still
connects every room (through its doors) and leaves each room a reachable spot well inside its
rectangle. Deterministic per seed; an invalid draw is retried with the same generator.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from scipy import ndimage

from executive.messages import Pose2D, Rect
from sim.catalog_loader import load_catalog
from sim.world_file import (
    DOOR_CLEARANCE_M,
    SCHEMA,
    WALL_THICKNESS_M,
    WorldFileError,
    footprint_corners,
    parse_world,
    point_to_polygon_m,
    rects_overlap,
    shared_wall,
)

MIN_ROOM_SIDE_M = 2.2
HALLWAY_WIDTH_M = (1.4, 2.0)
DOOR_WIDTH_M = (0.9, 1.1)
DOOR_CORNER_GAP_M = 0.3  # a door's edge keeps this far from the corners of its wall
FAIR_CLEARANCE_M = 0.42  # free space shrunk by this stays connected: passages >= 0.84 m
FAIR_SLACK_M = 0.03  # clearance threshold = min_passage_m / 2 - this
GRID_M = 0.025
GOAL_MARGIN_M = 0.3  # each room keeps a reachable fair cell this far inside its rectangle
MAX_ATTEMPTS = 25
_Q = 4  # decimals in the written file

# Furniture per room type: (furniture type, placement, weight). Placement "wall" stands it
# against a wall (long side along it, back to the wall), "bed" head to the wall, "center"
# in the middle of the room, "free" anywhere at any angle.
ROOM_FURNITURE: dict[str, list[tuple[str, str, float]]] = {
    "kitchen": [("counter", "wall", 3), ("fridge", "wall", 2), ("stove", "wall", 2),
                ("sink", "wall", 2), ("dishwasher", "wall", 1), ("table", "center", 2),
                ("dining_table", "center", 1), ("chair", "free", 1), ("cabinet", "wall", 1)],
    "living_room": [("sofa", "wall", 3), ("coffee_table", "center", 3), ("tv_stand", "wall", 2),
                    ("armchair", "free", 2), ("side_table", "free", 1), ("bookshelf", "wall", 1),
                    ("shelf", "wall", 1)],
    "dining_room": [("dining_table", "center", 4), ("chair", "free", 2), ("cabinet", "wall", 2),
                    ("table", "center", 1), ("shelf", "wall", 1)],
    "bedroom": [("bed", "bed", 4), ("bedside_table", "wall", 2), ("wardrobe", "wall", 2),
                ("desk", "wall", 1), ("chair", "free", 1), ("armchair", "free", 1)],
    "office": [("desk", "wall", 3), ("chair", "free", 2), ("bookshelf", "wall", 2),
               ("table", "center", 1), ("shelf", "wall", 1), ("cabinet", "wall", 1)],
    "bathroom": [("sink", "wall", 3), ("cabinet", "wall", 2), ("shelf", "wall", 1)],
    "hallway": [("cabinet", "wall", 2), ("side_table", "wall", 1), ("shelf", "wall", 1)],
    "workshop": [("workbench", "wall", 3), ("shelf", "wall", 2), ("table", "center", 2),
                 ("cabinet", "wall", 1)],
    "playroom": [("table", "center", 2), ("shelf", "wall", 2), ("chair", "free", 2),
                 ("armchair", "free", 1), ("bookshelf", "wall", 1)],
}

ROOM_OBJECTS: dict[str, list[str]] = {
    "kitchen": ["glass", "cup", "mug", "bowl", "plate", "fork", "knife", "spoon", "pan", "kettle",
                "cutting_board", "water_bottle", "milk_carton", "apple", "banana", "orange",
                "cereal_box", "soup_can"],
    "living_room": ["remote_control", "book", "glass", "mug", "plant", "candle", "speaker",
                    "tablet", "phone", "soda_can", "chips_bag"],
    "dining_room": ["plate", "glass", "fork", "knife", "spoon", "bowl", "water_bottle",
                    "juice_box", "orange", "candle"],
    "bedroom": ["alarm_clock", "lamp", "book", "phone", "pillow", "headphones", "glass"],
    "office": ["laptop", "keyboard", "computer_mouse", "monitor", "notebook", "pen", "pencil",
               "stapler", "scissors", "paper_stack", "mug", "book"],
    "bathroom": ["soap", "sponge", "towel", "toothbrush", "cleaning_spray"],
    "hallway": ["plant", "basket", "phone", "book"],
    "workshop": ["hammer", "screwdriver", "wrench", "pliers", "tape_measure", "drill", "saw",
                 "tape_roll"],
    "playroom": ["teddy_bear", "ball", "toy_car", "rubiks_cube", "dice", "toy_blocks", "book"],
}

NO_OBJECTS_ON = ("chair", "armchair", "sofa")  # seats: objects there roll about


@dataclass
class _Room:
    id: str
    type: str
    rect: Rect


@dataclass
class _Layout:
    rooms: list[_Room]
    doors: list[dict[str, Any]]
    door_centres: list[tuple[float, float]] = field(default_factory=list)


def _q(v: float) -> float:
    return round(float(v), _Q) + 0.0  # + 0.0: no "-0.0" in the file


# ---------------------------------------------------------------------------------------------
# Rooms.


def _split_rects(rng: np.random.Generator, n: int) -> list[tuple[Rect, bool]] | None:
    """``n`` rectangles tiling a region; the flag marks a hallway strip."""
    area = n * rng.uniform(10.0, 20.0)
    aspect = rng.uniform(0.6, 1.7)
    width = max(2 * MIN_ROOM_SIDE_M, math.sqrt(area * aspect))
    height = max(2 * MIN_ROOM_SIDE_M, area / width)
    x0, y0 = rng.uniform(-6.0, 6.0), rng.uniform(-6.0, 6.0)
    x0, y0 = round(x0, 2), round(y0, 2)
    width, height = round(width, 2), round(height, 2)
    rects: list[tuple[Rect, bool]] = [(Rect(x0, y0, x0 + width, y0 + height), False)]
    hallway_done = False
    for _ in range(200):
        if len(rects) >= n:
            return rects
        # Split a large rectangle: biased towards the largest, but not always.
        areas = np.array([r.width_m * r.height_m * (0.0 if hall else 1.0) for r, hall in rects])
        if areas.sum() <= 0:
            return None
        weights = areas**2 / (areas**2).sum()
        k = int(rng.choice(len(rects), p=weights))
        rect, _ = rects[k]
        long_x = rect.width_m >= rect.height_m
        if rng.random() < 0.25:
            long_x = not long_x
        side = rect.width_m if long_x else rect.height_m
        make_hall = (
            not hallway_done and n >= 5 and len(rects) <= n - 2 and rng.random() < 0.6
            and side >= 2 * MIN_ROOM_SIDE_M + HALLWAY_WIDTH_M[0]
        )
        if make_hall:
            # A corridor strip through the middle, splitting the rectangle in three.
            hw = round(rng.uniform(*HALLWAY_WIDTH_M), 2)
            lo_max = side - hw - MIN_ROOM_SIDE_M
            if lo_max < MIN_ROOM_SIDE_M:
                continue
            a = round(rng.uniform(MIN_ROOM_SIDE_M, lo_max), 2)
            cuts = [a, a + hw]
            flags = [False, True, False]
            hallway_done = True
        else:
            if side < 2 * MIN_ROOM_SIDE_M:
                long_x = not long_x
                side = rect.width_m if long_x else rect.height_m
                if side < 2 * MIN_ROOM_SIDE_M:
                    continue
            a = rng.uniform(max(MIN_ROOM_SIDE_M, 0.3 * side), min(side - MIN_ROOM_SIDE_M, 0.7 * side))
            a = round(a, 2)
            if a < MIN_ROOM_SIDE_M - 1e-9 or side - a < MIN_ROOM_SIDE_M - 1e-9:
                continue
            cuts = [a]
            flags = [False, False]
        pieces: list[tuple[Rect, bool]] = []
        bounds = [0.0, *cuts, side]
        for i, flag in enumerate(flags):
            lo, hi = bounds[i], bounds[i + 1]
            if long_x:
                pieces.append((Rect(rect.x_min_m + lo, rect.y_min_m, rect.x_min_m + hi, rect.y_max_m), flag))
            else:
                pieces.append((Rect(rect.x_min_m, rect.y_min_m + lo, rect.x_max_m, rect.y_min_m + hi), flag))
        rects[k : k + 1] = pieces
    return rects if len(rects) >= n else None


def _assign_types(rng: np.random.Generator, rects: list[tuple[Rect, bool]]) -> list[str]:
    order = sorted(range(len(rects)), key=lambda i: -rects[i][0].width_m * rects[i][0].height_m)
    types = [""] * len(rects)
    for i, (r, hall) in enumerate(rects):
        thin = max(r.width_m, r.height_m) / min(r.width_m, r.height_m) >= 3.0
        if hall or (thin and rng.random() < 0.7):
            types[i] = "hallway"
    wanted = ["living_room", "kitchen", "bedroom", "bathroom", "dining_room", "office",
              "bedroom", "bathroom", "playroom", "workshop", "bedroom", "office"]
    free = [i for i in order if not types[i]]
    # The smallest free room is a bathroom; the largest ones get the main rooms.
    if len(free) >= 4:
        types[free[-1]] = "bathroom"
        wanted.remove("bathroom")
        free = free[:-1]
    others = list(ROOM_FURNITURE)
    for i in free:
        types[i] = wanted.pop(0) if wanted and rng.random() < 0.85 else str(rng.choice(others))
    return types


def _layout(rng: np.random.Generator, n: int, door_width_m: tuple[float, float]) -> _Layout | None:
    rects = _split_rects(rng, n + (1 if n >= 5 and rng.random() < 0.3 else 0))
    if rects is None:
        return None
    adjacency = _door_candidates([r for r, _ in rects])
    if len(rects) > n:
        # Drop a corner room for an L-shaped outline, if the rest stays connected.
        bx = Rect(min(r.x_min_m for r, _ in rects), min(r.y_min_m for r, _ in rects),
                  max(r.x_max_m for r, _ in rects), max(r.y_max_m for r, _ in rects))
        corner = [i for i, (r, hall) in enumerate(rects) if not hall and (
            (abs(r.x_min_m - bx.x_min_m) < 1e-6 or abs(r.x_max_m - bx.x_max_m) < 1e-6)
            and (abs(r.y_min_m - bx.y_min_m) < 1e-6 or abs(r.y_max_m - bx.y_max_m) < 1e-6))]
        rng.shuffle(corner)
        dropped = False
        for k in corner:
            keep = [i for i in range(len(rects)) if i != k]
            edges = [(a, b) for a, b in adjacency if a != k and b != k]
            if _connected(keep, edges):
                rects = [rects[i] for i in keep]
                dropped = True
                break
        if not dropped:
            rects = rects[:n]  # cannot happen often; keeps n rooms (the tiling minus one)
        adjacency = _door_candidates([r for r, _ in rects])
    if not _connected(list(range(len(rects))), adjacency):
        return None
    types = _assign_types(rng, rects)
    counts: dict[str, int] = {}
    rooms = []
    for (rect, _), kind in zip(rects, types):
        counts[kind] = counts.get(kind, 0) + 1
        ident = kind if counts[kind] == 1 else f"{kind}_{counts[kind]}"
        rooms.append(_Room(ident, kind, rect))
    # Spanning tree (random Kruskal, hallways preferred), then a few extra doors.
    weights = {e: rng.random() - (0.5 if "hallway" in (types[e[0]], types[e[1]]) else 0.0)
               for e in adjacency}
    parent = list(range(len(rooms)))

    def find(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    chosen = []
    for e in sorted(adjacency, key=lambda e: weights[e]):
        ra, rb = find(e[0]), find(e[1])
        if ra != rb:
            parent[ra] = rb
            chosen.append(e)
    extra = [e for e in adjacency if e not in chosen]
    rng.shuffle(extra)
    chosen.extend(extra[: int(rng.integers(0, 1 + max(1, len(rooms) // 3)))])
    doors = []
    for a, b in chosen:
        axis, line, lo, hi = shared_wall(rooms[a].rect, rooms[b].rect)
        width = round(rng.uniform(*door_width_m), 2)
        lo_c, hi_c = lo + DOOR_CORNER_GAP_M + width / 2, hi - DOOR_CORNER_GAP_M - width / 2
        if hi_c < lo_c:
            return None
        # Doors sit near a corner more often than not, as in real houses.
        u = rng.random()
        t = rng.choice([0.0, 1.0]) * 1.0 if u < 0.35 else rng.uniform(0, 1)
        along = round((lo_c + t * (hi_c - lo_c)) * 100) / 100
        along = min(max(along, lo_c), hi_c)
        centre = (line, along) if axis == "x" else (along, line)
        doors.append({"rooms": [rooms[a].id, rooms[b].id],
                      "center": [_q(centre[0]), _q(centre[1])], "width": _q(width)})
    return _Layout(rooms, doors, [tuple(d["center"]) for d in doors])


def _door_candidates(rects: list[Rect]) -> list[tuple[int, int]]:
    need = 1.2 + 2 * DOOR_CORNER_GAP_M
    edges = []
    for i in range(len(rects)):
        for j in range(i + 1, len(rects)):
            wall = shared_wall(rects[i], rects[j])
            if wall is not None and wall[3] - wall[2] >= need:
                edges.append((i, j))
    return edges


def _connected(nodes: list[int], edges: list[tuple[int, int]]) -> bool:
    if not nodes:
        return True
    seen = {nodes[0]}
    stack = [nodes[0]]
    allowed = set(nodes)
    while stack:
        u = stack.pop()
        for a, b in edges:
            for x, y in ((a, b), (b, a)):
                if x == u and y in allowed and y not in seen:
                    seen.add(y)
                    stack.append(y)
    return seen == allowed


# ---------------------------------------------------------------------------------------------
# Fairness grid: walls, furniture and the outside are obstacles.


def _clearance(blocked: np.ndarray) -> np.ndarray:
    """A lower bound of each free cell centre's distance to the obstacles' edges."""
    return np.maximum(ndimage.distance_transform_edt(~blocked) * GRID_M - 0.71 * GRID_M, 0.0)


class _FairGrid:
    def __init__(self, layout: _Layout, clearance_m: float = FAIR_CLEARANCE_M) -> None:
        self.clearance_m = clearance_m
        rects = [r.rect for r in layout.rooms]
        self.x0 = min(r.x_min_m for r in rects) - 0.3
        self.y0 = min(r.y_min_m for r in rects) - 0.3
        x1 = max(r.x_max_m for r in rects) + 0.3
        y1 = max(r.y_max_m for r in rects) + 0.3
        self.nx = int(math.ceil((x1 - self.x0) / GRID_M))
        self.ny = int(math.ceil((y1 - self.y0) / GRID_M))
        xs = self.x0 + (np.arange(self.nx) + 0.5) * GRID_M
        ys = self.y0 + (np.arange(self.ny) + 0.5) * GRID_M
        self.cx, self.cy = np.meshgrid(xs, ys, indexing="xy")  # shape (ny, nx)
        self.rooms = layout.rooms
        inside = np.zeros((self.ny, self.nx), dtype=bool)
        for r in rects:
            inside |= self._rect_mask(r)
        blocked = ~inside
        half = WALL_THICKNESS_M / 2
        # Every room border is a wall, except the door openings.
        for r in rects:
            for edge in (Rect(r.x_min_m - half, r.y_min_m - half, r.x_max_m + half, r.y_min_m + half),
                         Rect(r.x_min_m - half, r.y_max_m - half, r.x_max_m + half, r.y_max_m + half),
                         Rect(r.x_min_m - half, r.y_min_m - half, r.x_min_m + half, r.y_max_m + half),
                         Rect(r.x_max_m - half, r.y_min_m - half, r.x_max_m + half, r.y_max_m + half)):
                blocked |= self._rect_mask(edge)
        for door in layout.doors:
            a = next(r for r in layout.rooms if r.id == door["rooms"][0]).rect
            b = next(r for r in layout.rooms if r.id == door["rooms"][1]).rect
            axis, line, _, _ = shared_wall(a, b)
            cx, cy = door["center"]
            w = door["width"] / 2
            hole = (Rect(line - half - 0.01, cy - w, line + half + 0.01, cy + w) if axis == "x"
                    else Rect(cx - w, line - half - 0.01, cx + w, line + half + 0.01))
            blocked &= ~self._rect_mask(hole)
        self.base = blocked
        self.furniture = np.zeros_like(blocked)

    def _rect_mask(self, r: Rect) -> np.ndarray:
        return ((self.cx >= r.x_min_m) & (self.cx <= r.x_max_m)
                & (self.cy >= r.y_min_m) & (self.cy <= r.y_max_m))

    def polygon_mask(self, poly: list[tuple[float, float]]) -> np.ndarray:
        mask = np.zeros((self.ny, self.nx), dtype=bool)
        xs, ys = zip(*poly)
        win = self.window(Rect(min(xs), min(ys), max(xs), max(ys)), GRID_M)
        cx, cy = self.cx[win], self.cy[win]
        inside = np.ones(cx.shape, dtype=bool)
        for i in range(len(poly)):
            (x0, y0), (x1, y1) = poly[i], poly[(i + 1) % len(poly)]
            inside &= (x1 - x0) * (cy - y0) - (y1 - y0) * (cx - x0) >= -1e-9
        mask[win] = inside
        return mask

    def window(self, r: Rect, pad_m: float) -> tuple[slice, slice]:
        c0 = max(0, int((r.x_min_m - pad_m - self.x0) / GRID_M))
        c1 = min(self.nx, int(math.ceil((r.x_max_m + pad_m - self.x0) / GRID_M)))
        r0 = max(0, int((r.y_min_m - pad_m - self.y0) / GRID_M))
        r1 = min(self.ny, int(math.ceil((r.y_max_m + pad_m - self.y0) / GRID_M)))
        return slice(r0, r1), slice(c0, c1)

    def room_fair(self, room: _Room, doors: list[tuple[float, float]], extra: np.ndarray) -> bool:
        """Quick local check: within the room (and a little beyond its walls), the room's doors
        and a spot well inside it lie in one component of the shrunk free space."""
        win = self.window(room.rect, 0.7)
        blocked = self.base[win] | self.furniture[win] | extra[win]
        ok = _clearance(blocked) > self.clearance_m
        labels, _ = ndimage.label(ok)
        r = room.rect
        inner = Rect(r.x_min_m + GOAL_MARGIN_M, r.y_min_m + GOAL_MARGIN_M,
                     r.x_max_m - GOAL_MARGIN_M, r.y_max_m - GOAL_MARGIN_M)
        cx, cy = self.cx[win], self.cy[win]
        in_room = ((cx >= inner.x_min_m) & (cx <= inner.x_max_m)
                   & (cy >= inner.y_min_m) & (cy <= inner.y_max_m))
        ids = set(int(i) for i in np.unique(labels[in_room & ok])) - {0}
        for dx, dy in doors:
            near = (np.abs(cx - dx) <= 0.06) & (np.abs(cy - dy) <= 0.06)
            ids &= set(int(i) for i in np.unique(labels[near & ok])) - {0}
        return bool(ids)

    def fair(self, extra: np.ndarray | None = None) -> tuple[bool, np.ndarray]:
        """Whether every room has a reachable spot inside it, all in one component."""
        blocked = self.base | self.furniture
        if extra is not None:
            blocked = blocked | extra
        clearance = _clearance(blocked)
        ok = clearance > self.clearance_m
        labels, _ = ndimage.label(ok)
        component = None
        for room in self.rooms:
            r = room.rect
            inner = Rect(r.x_min_m + GOAL_MARGIN_M, r.y_min_m + GOAL_MARGIN_M,
                         r.x_max_m - GOAL_MARGIN_M, r.y_max_m - GOAL_MARGIN_M)
            ids = np.unique(labels[self._rect_mask(inner) & ok])
            ids = ids[ids > 0]
            if component is None:
                if len(ids) == 0:
                    return False, labels
                # Any component of the first room will do if the others share it.
                candidates = set(int(i) for i in ids)
            else:
                candidates &= set(int(i) for i in ids)
                if not candidates:
                    return False, labels
            component = candidates
        return True, np.isin(labels, sorted(component)) if component else labels > 0


# ---------------------------------------------------------------------------------------------
# Furniture and objects.


LONG_PIECES = ("counter", "bookshelf", "shelf", "sofa", "workbench", "desk", "wardrobe", "cabinet",
               "tv_stand")


def _furniture(rng: np.random.Generator, layout: _Layout, grid: _FairGrid,
               per_room: tuple[int, int], passage_m: float) -> list[dict[str, Any]]:
    catalog = load_catalog()
    placed: list[tuple[dict[str, Any], list[tuple[float, float]]]] = []
    counter: dict[str, int] = {}
    for room in layout.rooms:
        options = ROOM_FURNITURE[room.type]
        weights = np.array([w for _, _, w in options], dtype=float)
        lo, hi = per_room
        count = int(rng.integers(lo, hi + 1))
        area = room.rect.width_m * room.rect.height_m
        if room.type == "hallway":
            count = min(count, 3)
        count = min(count, max(1, int(area / 2.5)))
        doors = [d for d, door in zip(layout.door_centres, layout.doors) if room.id in door["rooms"]]
        for _ in range(count):
            kind, mode, _ = options[int(rng.choice(len(options), p=weights / weights.sum()))]
            size = catalog.furniture_types[kind].default_size_m
            # Harder variants: a piece next to a door, a long piece sticking out of a wall (an
            # L-shaped way round it), a piece pulled out from the wall (a passage behind it).
            u = rng.random()
            if mode == "wall" and u < 0.25 and doors:
                mode = "door_flank"
            elif mode == "wall" and kind in LONG_PIECES and u < 0.45:
                mode = "peninsula"
            elif mode in ("wall", "center") and u < 0.6:
                mode = "pulled_out"
            for _try in range(15):
                pose = _furniture_pose(rng, room.rect, mode, size, doors, passage_m)
                if pose is None:
                    continue
                quad = footprint_corners(pose, size[0], size[1])
                if not _fits(room.rect, quad, placed, layout.door_centres):
                    continue
                mask = grid.polygon_mask(quad)
                if room.type == "hallway" and not _hallway_clear(grid, mask, room.rect, passage_m):
                    continue
                if not grid.room_fair(room, doors, mask):
                    continue
                grid.furniture |= mask
                counter[kind] = counter.get(kind, 0) + 1
                item = {"id": f"{kind}_{counter[kind]}", "type": kind, "room": room.id,
                        "pose": [_q(pose.x_m), _q(pose.y_m), _q(pose.yaw_rad)]}
                placed.append((item, quad))
                break
    return [item for item, _ in placed]


def _hallway_clear(grid: _FairGrid, mask: np.ndarray, rect: Rect, passage_m: float) -> bool:
    """Furniture in a hallway leaves at least ``passage_m`` of it clear across."""
    ys, xs = np.nonzero(mask)
    if len(xs) == 0:
        return True
    if rect.width_m >= rect.height_m:
        depth = (ys.max() - ys.min() + 1) * GRID_M
        return rect.height_m - WALL_THICKNESS_M - depth >= passage_m
    depth = (xs.max() - xs.min() + 1) * GRID_M
    return rect.width_m - WALL_THICKNESS_M - depth >= passage_m


_WALL_YAW = (0.0, math.pi / 2, math.pi, -math.pi / 2)  # back to the south, east, north, west wall


def _against(rect: Rect, side: int, along: float, depth_m: float, gap_m: float) -> tuple[float, float]:
    """Centre of a piece ``depth_m`` deep standing ``gap_m`` off wall ``side`` at ``along``."""
    inset = WALL_THICKNESS_M / 2 + 0.01 + gap_m + depth_m / 2
    if side == 0:
        return along, rect.y_min_m + inset
    if side == 2:
        return along, rect.y_max_m - inset
    if side == 1:
        return rect.x_max_m - inset, along
    return rect.x_min_m + inset, along


def _along_range(rect: Rect, side: int, half_m: float) -> tuple[float, float]:
    inset = WALL_THICKNESS_M / 2 + 0.01 + half_m
    if side in (0, 2):
        return rect.x_min_m + inset, rect.x_max_m - inset
    return rect.y_min_m + inset, rect.y_max_m - inset


def _furniture_pose(rng: np.random.Generator, rect: Rect, mode: str, size: tuple[float, float, float],
                    doors: list[tuple[float, float]], passage_m: float) -> Pose2D | None:
    length, width, _ = size
    side = int(rng.integers(4))  # 0 south, 1 east, 2 north, 3 west
    if mode in ("wall", "bed", "pulled_out", "peninsula"):
        if mode == "bed":  # headboard (+x) to the wall
            along_half, depth = width / 2, length
            yaw = _WALL_YAW[side] - math.pi / 2
        elif mode == "peninsula":  # short end to the wall, sticking into the room
            along_half, depth = width / 2, length
            yaw = _WALL_YAW[side] + math.pi / 2
        else:
            along_half, depth = length / 2, width
            yaw = _WALL_YAW[side]
        gap = rng.uniform(passage_m, passage_m + 0.15) if mode == "pulled_out" else rng.uniform(0.0, 0.04)
        lo, hi = _along_range(rect, side, along_half)
        if hi < lo:
            return None
        x, y = _against(rect, side, rng.uniform(lo, hi), depth, gap)
        return Pose2D(x, y, math.atan2(math.sin(yaw), math.cos(yaw)))
    if mode == "door_flank":
        # Along the wall of one of the room's doors, just clear of it (the loader's 0.6 m).
        dx, dy = doors[int(rng.integers(len(doors)))]
        candidates = []
        for s, on in ((0, abs(dy - rect.y_min_m) < 1e-3), (2, abs(dy - rect.y_max_m) < 1e-3),
                      (3, abs(dx - rect.x_min_m) < 1e-3), (1, abs(dx - rect.x_max_m) < 1e-3)):
            if on:
                candidates.append(s)
        if not candidates:
            return None
        side = candidates[0]
        along_door = dx if side in (0, 2) else dy
        sign = 1.0 if rng.random() < 0.5 else -1.0
        gap = rng.uniform(DOOR_CLEARANCE_M + 0.03, DOOR_CLEARANCE_M + 0.2)
        along = along_door + sign * (gap + length / 2)
        lo, hi = _along_range(rect, side, length / 2)
        if not lo <= along <= hi:
            return None
        x, y = _against(rect, side, along, width, rng.uniform(0.0, 0.04))
        return Pose2D(x, y, _WALL_YAW[side])
    if mode == "center":
        cx, cy = rect.center
        jx, jy = 0.25 * rect.width_m, 0.25 * rect.height_m
        yaw = 0.0 if rect.width_m >= rect.height_m else math.pi / 2
        if rng.random() < 0.3:
            yaw = math.pi / 2 - yaw
        return Pose2D(cx + rng.uniform(-jx, jx), cy + rng.uniform(-jy, jy), yaw)
    # free: anywhere, any angle
    r = math.hypot(length, width) / 2 + WALL_THICKNESS_M / 2 + 0.01
    if rect.width_m < 2 * r or rect.height_m < 2 * r:
        return None
    return Pose2D(rng.uniform(rect.x_min_m + r, rect.x_max_m - r),
                  rng.uniform(rect.y_min_m + r, rect.y_max_m - r), rng.uniform(-math.pi, math.pi))


def _fits(rect: Rect, quad: list[tuple[float, float]], placed: list, doors: list) -> bool:
    inset = WALL_THICKNESS_M / 2
    if not all(rect.contains(x, y, margin_m=inset + 0.005) for x, y in quad):
        return False
    if any(rects_overlap(quad, other) for _, other in placed):
        return False
    # Touching pieces are fine; otherwise keep a sliver-free gap (>= 0.05 m).
    for _, other in placed:
        if min(point_to_polygon_m(p, other) for p in quad) < 0.05 and not rects_overlap(
            _grow(quad, 0.001), other
        ):
            return False
    return all(point_to_polygon_m(d, quad) >= DOOR_CLEARANCE_M + 0.02 for d in doors)


def _grow(quad: list[tuple[float, float]], d: float) -> list[tuple[float, float]]:
    cx = sum(x for x, _ in quad) / 4
    cy = sum(y for _, y in quad) / 4
    out = []
    for x, y in quad:
        n = math.hypot(x - cx, y - cy)
        out.append((x + d * (x - cx) / n, y + d * (y - cy) / n))
    return out


def _objects(rng: np.random.Generator, furniture: list[dict[str, Any]], rooms: dict[str, _Room],
             per_furniture: tuple[int, int]) -> list[dict[str, Any]]:
    objects = []
    counter: dict[str, int] = {}
    for item in furniture:
        if item["type"] in NO_OBJECTS_ON:
            continue
        kinds = ROOM_OBJECTS[rooms[item["room"]].type]
        lo, hi = per_furniture
        for _ in range(int(rng.integers(lo, hi + 1))):
            kind = str(rng.choice(kinds))
            counter[kind] = counter.get(kind, 0) + 1
            objects.append({"id": f"{kind}_{counter[kind]}", "type": kind, "support": item["id"]})
    return objects


def _free_pose(rng: np.random.Generator, grid: _FairGrid, reachable: np.ndarray,
               tight: bool) -> Pose2D | None:
    """A cell of the fair component; ``tight``: one next to it with only 0.32-0.42 m clearance
    (the robot's footprint is 0.275 m), e.g. squeezed beside furniture or in a corner."""
    cells = reachable
    if tight:
        blocked = grid.base | grid.furniture
        clearance = _clearance(blocked)
        near = ndimage.binary_dilation(reachable, iterations=6)
        squeezed = near & ~blocked & (clearance >= 0.32) & (clearance <= max(0.36, grid.clearance_m))
        if squeezed.any():
            cells = squeezed
    ys, xs = np.nonzero(cells)
    if len(xs) == 0:
        return None
    k = int(rng.integers(len(xs)))
    x = round(float(grid.cx[ys[k], xs[k]]), 3)
    y = round(float(grid.cy[ys[k], xs[k]]), 3)
    return Pose2D(x, y, round(float(rng.uniform(-math.pi, math.pi)), 4))


# ---------------------------------------------------------------------------------------------


def generate_world(
    seed: int,
    *,
    rooms: int = 6,
    furniture_per_room: tuple[int, int] = (1, 4),
    objects_per_furniture: tuple[int, int] = (0, 3),
    door_width_m: tuple[float, float] = DOOR_WIDTH_M,
    tight_start: bool | None = None,
    min_passage_m: float = 0.9,
) -> dict:
    """A random valid world-file dict (schema errand/world/v1); the same for the same seed.

    ``door_width_m``: the range door widths are drawn from (the loader accepts 0.7 m and up).
    ``tight_start``: start the robot squeezed next to an obstacle (None: for about a third of
    the seeds). ``min_passage_m``: the narrowest clear passage the house may rely on (approximately:
    checked on a 5 cm grid), furniture pulled out from a wall leaves about this much behind it.
    """
    if rooms < 1:
        raise ValueError("rooms must be at least 1")
    rng = np.random.default_rng(seed)
    last_error: Exception | None = None
    for attempt in range(MAX_ATTEMPTS):
        layout = _layout(rng, rooms, door_width_m)
        if layout is None or len(layout.rooms) != rooms:
            continue
        grid = _FairGrid(layout, min_passage_m / 2 - FAIR_SLACK_M)
        ok, _ = grid.fair()
        if not ok:
            continue
        furniture = _furniture(rng, layout, grid, furniture_per_room, min_passage_m)
        ok, reachable = grid.fair()
        if not ok:
            continue
        by_id = {r.id: r for r in layout.rooms}
        objects = _objects(rng, furniture, by_id, objects_per_furniture)
        tight = rng.random() < 0.35 if tight_start is None else tight_start
        start = _free_pose(rng, grid, reachable, tight)
        user = _free_pose(rng, grid, reachable, False)
        if start is None or user is None:
            continue
        data = {
            "schema": SCHEMA,
            "name": f"generated_{seed}",
            "rooms": [{"id": r.id, "type": r.type,
                       "rect": [_q(r.rect.x_min_m), _q(r.rect.y_min_m), _q(r.rect.x_max_m), _q(r.rect.y_max_m)]}
                      for r in layout.rooms],
            "doors": layout.doors,
            "furniture": furniture,
            "objects": objects,
            "robot": {"start": [start.x_m, start.y_m, start.yaw_rad]},
            "user": {"pose": [user.x_m, user.y_m, user.yaw_rad]},
        }
        for _shrink in range(len(data["objects"]) + 1):
            try:
                parse_world(data, file=f"generated_{seed}.yaml", source=f"generated:{seed}")
                return data
            except WorldFileError as error:
                last_error = error
                if error.field.startswith("objects[") and data["objects"]:
                    # No room left on a support: drop that object and try again.
                    index = int(error.field[len("objects["):].split("]")[0])
                    data["objects"] = [o for i, o in enumerate(data["objects"]) if i != index]
                    continue
                break
    raise RuntimeError(f"no valid world for seed {seed} after {MAX_ATTEMPTS} attempts: {last_error}")
