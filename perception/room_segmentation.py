"""Rooms from the occupancy grid: door detection in thin walls, then free-space components.

Usage::

    seg = segment_rooms(grid)                    # RoomSegmentation: areas, labels per cell, doors
    names = label_rooms(seg, [("bed", (9.9, 7.3)), ...], knowledge)   # one RoomLabel per area

Walls in a house are thin (about 0.1 m) and long; furniture is thick. A door is a gap of
``door_width_m`` in a row (or column) of thin wall cells. Closing every door with a line of
virtual wall splits the free space into rooms: the connected components that are large enough.
Every cell inside the house (furniture, walls, small pockets behind furniture) then joins the
nearest room, so a room's area runs to the middle of its walls, like the world file's rectangles.
Furniture never makes a door: the gap between a table and a wall is bounded by thick obstacles.

Labels come from everything mapped in the room through ``Knowledge.room_label`` (which abstains
when no room type clearly leads); a room with nothing telling in it is a hallway when its shape
says so (long and narrow, with doors to three or more rooms), otherwise "unknown" with the
knowledge's best guesses.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from executive.messages import OccupancyGrid, RoomLabel
from executive.protocols import Knowledge
from perception.bounding_rect import BoundingRect, mask_rect

logger = logging.getLogger(__name__)

UNKNOWN = "unknown"
HALLWAY = "hallway"
_FOUR = ndimage.generate_binary_structure(2, 1)
_EIGHT = ndimage.generate_binary_structure(2, 2)


@dataclass(frozen=True, slots=True)
class Door:
    center_m: tuple[float, float]
    width_m: float
    axis: str  # "x" for a door in a wall along x (a horizontal wall), "y" otherwise
    rooms: tuple[int, ...]  # indices of the areas it joins (two, normally)


@dataclass(frozen=True, slots=True, eq=False)
class RoomArea:
    index: int
    mask: np.ndarray  # bool (rows, cols): the room's cells, to the middle of its walls
    free_mask: np.ndarray  # bool: its free cells only
    polygon: tuple[tuple[float, float], ...]  # outline in the world frame, counter-clockwise
    mbr: BoundingRect  # oriented minimum-area rectangle of the mask
    aabb: BoundingRect  # axis-aligned (the thesis' Algorithm 4)
    area_m2: float
    neighbours: tuple[int, ...]  # areas reached through a door

    @property
    def mean_width_m(self) -> float:
        """Area over the long side: robust to a stray cell widening the bounding rectangle."""
        long_side = max(self.mbr.size)
        return self.area_m2 / long_side if long_side > 0 else 0.0

    @property
    def elongation(self) -> float:
        width = self.mean_width_m
        return max(self.mbr.size) / width if width > 0 else math.inf


@dataclass(frozen=True, slots=True, eq=False)
class RoomSegmentation:
    grid: OccupancyGrid
    areas: tuple[RoomArea, ...]
    labels: np.ndarray  # int (rows, cols): area index per cell, -1 outside the house
    walls: np.ndarray  # bool: thin wall cells (and the virtual walls closing doors)
    doors: tuple[Door, ...]

    def area_at(self, x_m: float, y_m: float) -> int | None:
        row, col = self.grid.world_to_cell(x_m, y_m)
        if not self.grid.in_bounds(row, col):
            return None
        index = int(self.labels[row, col])
        return None if index < 0 else index


# ------------------------------------------------------------------------------ segmentation


def _run_lengths(mask: np.ndarray, axis: int) -> np.ndarray:
    """Length of the run of True cells along ``axis`` that each cell belongs to (0 for False)."""
    structure = np.zeros((3, 3), dtype=bool)
    if axis == 0:
        structure[:, 1] = True
    else:
        structure[1, :] = True
    labels, count = ndimage.label(mask, structure=structure)
    if count == 0:
        return np.zeros(mask.shape, dtype=np.int64)
    sizes = np.bincount(labels.ravel())
    sizes[0] = 0
    return sizes[labels]


def thin_walls(
    occupied: np.ndarray, resolution_m: float, *, max_thickness_m: float = 0.25, min_length_m: float = 0.25
) -> tuple[np.ndarray, np.ndarray]:
    """(walls along x, walls along y): occupied cells in thin, long runs."""
    thick = max(1, int(round(max_thickness_m / resolution_m)))
    long = max(1, int(round(min_length_m / resolution_m)))
    along_x = occupied & (_run_lengths(occupied, axis=0) <= thick)
    along_x &= _run_lengths(along_x, axis=1) >= long
    along_y = occupied & (_run_lengths(occupied, axis=1) <= thick)
    along_y &= _run_lengths(along_y, axis=0) >= long
    return along_x, along_y


def _door_bridges(occupied: np.ndarray, wall: np.ndarray, min_cells: int, max_cells: int) -> np.ndarray:
    """Cells of free gaps of min..max cells along axis 1 whose ends are occupied, one a thin wall."""
    bridges = np.zeros(occupied.shape, dtype=bool)
    n_cols = occupied.shape[1]
    for row in np.flatnonzero(wall.any(axis=1)):
        occ = occupied[row]
        edges = np.diff(np.concatenate(([1], occ.astype(np.int8), [1])))
        starts = np.flatnonzero(edges == -1)  # first free cell of each gap
        stops = np.flatnonzero(edges == 1)  # one past the last free cell
        for start, stop in zip(starts, stops):
            length = stop - start
            if not min_cells <= length <= max_cells or start == 0 or stop >= n_cols:
                continue
            if wall[row, start - 1] or wall[row, stop]:
                bridges[row, start:stop] = True
    return bridges


def segment_rooms(
    grid: OccupancyGrid,
    *,
    door_width_m: tuple[float, float] = (0.6, 1.4),
    wall_max_thickness_m: float = 0.25,
    min_room_area_m2: float = 1.5,
) -> RoomSegmentation:
    """Split the house's free space into rooms at the doors of its thin walls."""
    occupied = np.asarray(grid.occupied, dtype=bool)
    if occupied.ndim != 2 or occupied.size == 0:
        raise ValueError(f"grid.occupied must be a non-empty 2-D array, got shape {occupied.shape}")
    unknown = np.zeros_like(occupied) if grid.unknown is None else np.asarray(grid.unknown, dtype=bool)
    res = grid.resolution_m
    walls_x, walls_y = thin_walls(occupied, res, max_thickness_m=wall_max_thickness_m)
    lo = max(1, int(math.floor(door_width_m[0] / res)))
    hi = int(math.ceil(door_width_m[1] / res))
    bridges_x = _door_bridges(occupied, walls_x, lo, hi)
    bridges_y = _door_bridges(occupied.T, walls_y.T, lo, hi).T
    bridges = (bridges_x | bridges_y) & ~occupied
    barrier = occupied | bridges

    # Outside: whatever connects to the map border without crossing a wall or a closed door.
    outside_candidates = ~barrier
    border_labels, _ = ndimage.label(outside_candidates, structure=_FOUR)
    edge = np.concatenate((border_labels[0], border_labels[-1], border_labels[:, 0], border_labels[:, -1]))
    outside = np.isin(border_labels, np.unique(edge[edge > 0]))
    inside = ~outside

    free = ~barrier & ~unknown & inside
    cores, count = ndimage.label(free, structure=_FOUR)
    min_cells = int(math.ceil(min_room_area_m2 / res**2))
    sizes = np.bincount(cores.ravel(), minlength=count + 1)
    keep = np.flatnonzero(sizes >= min_cells)
    keep = keep[keep > 0]
    labels = np.full(occupied.shape, -1, dtype=np.int64)
    if len(keep) == 0:
        logger.warning("room segmentation found no free area of %.1f m2 or more", min_room_area_m2)
        return RoomSegmentation(grid, (), labels, walls_x | walls_y | bridges, ())
    # Number rooms by their lowest-left cell (row-major order of first cell): stable per grid.
    firsts = ndimage.minimum(np.arange(cores.size).reshape(cores.shape), cores, keep)
    keep = keep[np.argsort(firsts)]
    core_index = np.full(count + 1, -1, dtype=np.int64)
    core_index[keep] = np.arange(len(keep))
    room_free = core_index[cores]

    # A piece of furniture (or a pocket behind it) joins the room it opens onto as a whole; then
    # every other inside cell (walls, pieces touching two rooms) joins the nearest room core.
    walls = walls_x | walls_y | bridges
    seeded = _assign_blobs(room_free, inside & (room_free < 0) & ~walls)
    _, (near_r, near_c) = ndimage.distance_transform_edt(seeded < 0, return_indices=True)
    labels = np.where(inside, seeded[near_r, near_c], -1)

    doors = _doors(grid, bridges, room_free)
    neighbours: dict[int, set[int]] = {i: set() for i in range(len(keep))}
    for door in doors:
        for a in door.rooms:
            neighbours[a].update(b for b in door.rooms if b != a)
    areas = tuple(
        _area(grid, i, labels == i, room_free == i, tuple(sorted(neighbours[i]))) for i in range(len(keep))
    )
    return RoomSegmentation(grid, areas, labels, walls_x | walls_y | bridges, doors)


def _assign_blobs(room_free: np.ndarray, residual: np.ndarray, *, majority: float = 0.8) -> np.ndarray:
    out = room_free.copy()
    parts, _ = ndimage.label(residual, structure=_FOUR)
    for index, window in enumerate(ndimage.find_objects(parts), start=1):
        if window is None:
            continue
        grown = tuple(slice(max(w.start - 1, 0), w.stop + 1) for w in window)
        blob = parts[grown] == index
        ring = ndimage.binary_dilation(blob, structure=_FOUR) & ~blob
        near = room_free[grown][ring]
        near = near[near >= 0]
        if len(near) == 0:
            continue
        counts = np.bincount(near)
        best = int(np.argmax(counts))
        if counts[best] >= majority * len(near):
            out[grown][blob] = best
    return out


def _doors(grid: OccupancyGrid, bridges: np.ndarray, room_free: np.ndarray) -> tuple[Door, ...]:
    parts, count = ndimage.label(bridges, structure=_EIGHT)
    doors = []
    res = grid.resolution_m
    reach = max(2, int(round(0.15 / res)))
    for index, window in enumerate(ndimage.find_objects(parts), start=1):
        if window is None:
            continue
        rows, cols = np.nonzero(parts[window] == index)
        rows = rows + window[0].start
        cols = cols + window[1].start
        height, width = int(np.ptp(rows)) + 1, int(np.ptp(cols)) + 1
        axis = "x" if width >= height else "y"
        r0, r1 = max(rows.min() - reach, 0), rows.max() + reach + 1
        c0, c1 = max(cols.min() - reach, 0), cols.max() + reach + 1
        nearby = room_free[r0:r1, c0:c1]
        rooms = tuple(int(v) for v in np.unique(nearby[nearby >= 0]))
        x = grid.origin_m[0] + (float(cols.mean()) + 0.5) * res
        y = grid.origin_m[1] + (float(rows.mean()) + 0.5) * res
        doors.append(Door((round(x, 3), round(y, 3)), round(max(width, height) * res, 3), axis, rooms))
    return tuple(doors)


def _area(grid: OccupancyGrid, index: int, mask: np.ndarray, free: np.ndarray, neighbours: tuple[int, ...]) -> RoomArea:
    return RoomArea(
        index=index,
        mask=mask,
        free_mask=free,
        polygon=mask_polygon(mask, grid),
        mbr=mask_rect(mask, grid, oriented=True),
        aabb=mask_rect(mask, grid, oriented=False),
        area_m2=float(mask.sum()) * grid.resolution_m**2,
        neighbours=neighbours,
    )


def mask_polygon(mask: np.ndarray, grid: OccupancyGrid, *, tolerance_cells: float = 1.0) -> tuple[tuple[float, float], ...]:
    """The outer outline of the mask's largest blob, through the cells' outer corners."""
    import cv2

    # Upsample by 2 so the contour runs along cell edges rather than through cell centres.
    image = np.kron(mask.astype(np.uint8), np.ones((2, 2), dtype=np.uint8))
    image = np.pad(image, 1)
    contours, _ = cv2.findContours(image, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    if not contours:
        return ()
    contour = max(contours, key=cv2.contourArea)
    contour = cv2.approxPolyDP(contour, 2.0 * tolerance_cells, True).reshape(-1, 2).astype(float)
    # A blob cell c covers padded sub-pixels 2c+1 and 2c+2, so a contour pixel p on the low side
    # (odd p) is the cell edge (p-1)/2 and on the high side (even p) the edge p/2: ceil((p-1)/2).
    corners = np.ceil((contour - 1.0) / 2.0)
    res = grid.resolution_m
    xs = grid.origin_m[0] + corners[:, 0] * res
    ys = grid.origin_m[1] + corners[:, 1] * res
    pts = [(round(float(x), 3), round(float(y), 3)) for x, y in zip(xs, ys)]
    if _signed_area(pts) < 0:
        pts.reverse()
    return tuple(pts)


def _signed_area(pts: Sequence[tuple[float, float]]) -> float:
    if len(pts) < 3:
        return 0.0
    arr = np.asarray(pts)
    x, y = arr[:, 0], arr[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


# ---------------------------------------------------------------------------------- labels


@dataclass(frozen=True, slots=True)
class HallwayShape:
    """When an area's shape alone says hallway."""

    min_elongation: float = 2.5
    max_width_m: float = 2.6
    min_neighbours: int = 3
    confidence: float = 0.7


def looks_like_hallway(area: RoomArea, shape: HallwayShape = HallwayShape()) -> bool:
    narrow = area.mean_width_m <= shape.max_width_m
    return narrow and area.elongation >= shape.min_elongation and len(area.neighbours) >= shape.min_neighbours


def label_rooms(
    segmentation: RoomSegmentation,
    things: Iterable[tuple[str, tuple[float, ...]]],
    knowledge: Knowledge | None,
    *,
    hallway: HallwayShape = HallwayShape(),
) -> list[RoomLabel]:
    """One label per area from the labels of the things (objects and furniture) mapped in it."""
    contents: list[list[str]] = [[] for _ in segmentation.areas]
    for label, position in things:
        index = segmentation.area_at(position[0], position[1])
        if index is not None and label and label != UNKNOWN:
            contents[index].append(label)
    labels = [label_one_room(area, contents[area.index], knowledge, hallway=hallway) for area in segmentation.areas]
    return resolve_unique_rooms(labels)


# A house normally has one of each of these: a second, weaker claim is read as "not that type".
SINGLE_ROOM_TYPES = ("kitchen", "living_room", "dining_room")
_RELABEL_MIN_P = 0.4
_RELABEL_MIN_MARGIN = 0.15
# An "unknown" room is relabelled only for a type its own evidence already gave this much: taking
# a taken type away must reveal a leader, not make one of a guess that had little support.
_UNKNOWN_RELABEL_MIN_OWN_P = 0.3


def resolve_unique_rooms(labels: Sequence[RoomLabel], single: Sequence[str] = SINGLE_ROOM_TYPES) -> list[RoomLabel]:
    """Where several rooms claim a one-per-house type, the strongest keeps it; the others are
    relabelled from their distribution conditioned on not being that type (or "unknown").

    The same holds for a room left "unknown" because a taken type came close to its best guess:
    large_house's bathroom (soap, toothbrush, towel, a sink, and a fridge the CNN half-saw) was
    kitchen 0.46 against bathroom 0.42, but the house's kitchen is another room, labelled with
    0.79; without the kitchen, it is a bathroom with 0.78.
    """
    out = list(labels)
    for _ in range(len(single)):
        changed = False
        for kind in single:
            claims = sorted((i for i, lab in enumerate(out) if lab.label == kind), key=lambda i: -out[i].confidence)
            for i in claims[1:]:
                out[i] = _without_taken(out, i, also=kind)
                changed = True
        if not changed:
            break
    for i, lab in enumerate(out):
        taken = {other.label for j, other in enumerate(out) if j != i and other.label in single}
        if lab.label == UNKNOWN and lab.distribution and lab.distribution[0][0] in taken:
            relabelled = _without_taken(out, i)
            own = dict(lab.distribution).get(relabelled.label, 0.0)
            if relabelled.label != UNKNOWN and own >= _UNKNOWN_RELABEL_MIN_OWN_P:
                out[i] = relabelled
    return out


def _without_taken(labels: Sequence[RoomLabel], i: int, also: str | None = None) -> RoomLabel:
    """Room ``i``'s label from its distribution without the one-per-house types other rooms hold
    (and ``also``), renormalised; "unknown" unless one type then clearly leads."""
    taken = {labels[j].label for j in range(len(labels)) if j != i and labels[j].label in SINGLE_ROOM_TYPES}
    rest = [(name, p) for name, p in labels[i].distribution if name not in taken and name != also]
    total = sum(p for _, p in rest)
    if total <= 0:
        return RoomLabel(UNKNOWN, 0.0, labels[i].distribution)
    ranked = [(name, round(p / total, 4)) for name, p in rest]
    best, p_best = ranked[0]
    p_next = ranked[1][1] if len(ranked) > 1 else 0.0
    if p_best >= _RELABEL_MIN_P and p_best - p_next >= _RELABEL_MIN_MARGIN:
        return RoomLabel(best, p_best, tuple(ranked))
    return RoomLabel(UNKNOWN, round(p_best - p_next, 4), tuple(ranked))


def label_one_room(
    area: RoomArea, labels: Sequence[str], knowledge: Knowledge | None, *, hallway: HallwayShape = HallwayShape()
) -> RoomLabel:
    inferred = knowledge.room_label(list(labels)) if knowledge is not None and labels else None
    if inferred is not None and inferred.label != UNKNOWN:
        return inferred
    distribution = inferred.distribution if inferred is not None else ()
    if looks_like_hallway(area, hallway):
        # The shape is evidence too: put the hallway first among the guesses.
        rest = tuple((name, p) for name, p in distribution if name != HALLWAY)
        return RoomLabel(HALLWAY, hallway.confidence, ((HALLWAY, hallway.confidence),) + rest)
    confidence = inferred.confidence if inferred is not None else 0.0
    return RoomLabel(UNKNOWN, confidence, distribution)


# ------------------------------------------------------------------------------ evaluation


def rect_mask(grid: OccupancyGrid, rect: tuple[float, float, float, float]) -> np.ndarray:
    """Cells whose centre lies in [x_min, y_min, x_max, y_max]."""
    rows, cols = grid.shape
    xs = grid.origin_m[0] + (np.arange(cols) + 0.5) * grid.resolution_m
    ys = grid.origin_m[1] + (np.arange(rows) + 0.5) * grid.resolution_m
    in_x = (xs >= rect[0]) & (xs <= rect[2])
    in_y = (ys >= rect[1]) & (ys <= rect[3])
    return in_y[:, None] & in_x[None, :]


def best_iou(segmentation: RoomSegmentation, rect: tuple[float, float, float, float]) -> tuple[int | None, float]:
    """The area overlapping the rectangle best, and their intersection over union."""
    truth = rect_mask(segmentation.grid, rect)
    best: tuple[int | None, float] = (None, 0.0)
    for area in segmentation.areas:
        inter = np.count_nonzero(area.mask & truth)
        if inter == 0:
            continue
        iou = inter / np.count_nonzero(area.mask | truth)
        if iou > best[1]:
            best = (area.index, float(iou))
    return best
