"""Planning speed on a large house: median and max wall time of random plans.

Usage:
    PYTHONPATH=. .venv/bin/python bench/bench_planning.py [--map MAP.yaml] [--plans 50] [--seed 0]

Without ``--map`` it builds a synthetic 20 x 15 m house at 0.05 m (12 rooms of 5 x 5 m in a
4 x 3 block, 0.1 m walls, 0.9 m doors, a few furniture blocks per room). Start and goal are drawn
from the free (non-lethal) cells with one seeded generator.
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

from executive.messages import OccupancyGrid, Place, Pose2D, Rect
from perception.occupancy.costmap import Costmap
from perception.occupancy.goal_poses import GridGoalPoseSelector
from perception.occupancy.map_io import load_nav2_map
from perception.occupancy.planner import GridPlanner

RES = 0.05
ROOM_M = 5.0
ROOMS_X, ROOMS_Y = 4, 3
WALL_M = 0.1
DOOR_M = 0.9


def synthetic_house(rng: np.random.Generator) -> tuple[OccupancyGrid, list[Rect], list[Place]]:
    width, height = ROOMS_X * ROOM_M, ROOMS_Y * ROOM_M
    occ = np.zeros((int(round(height / RES)), int(round(width / RES))), dtype=bool)
    xs = (np.arange(occ.shape[1]) + 0.5) * RES
    ys = (np.arange(occ.shape[0]) + 0.5) * RES

    def fill(x0: float, y0: float, x1: float, y1: float, value: bool = True) -> None:
        occ[np.ix_((ys >= y0) & (ys <= y1), (xs >= x0) & (xs <= x1))] = value

    half = WALL_M / 2
    for i in range(ROOMS_X + 1):
        x = min(max(i * ROOM_M, half), width - half)
        fill(x - half, 0.0, x + half, height)
    for j in range(ROOMS_Y + 1):
        y = min(max(j * ROOM_M, half), height - half)
        fill(0.0, y - half, width, y + half)
    # Doors between horizontal neighbours everywhere and vertical neighbours in one column
    # per row boundary: a connected house with some long detours.
    for j in range(ROOMS_Y):
        for i in range(1, ROOMS_X):
            x, y = i * ROOM_M, j * ROOM_M + rng.uniform(1.0, ROOM_M - 1.0)
            fill(x - half, y - DOOR_M / 2, x + half, y + DOOR_M / 2, False)
    for j in range(1, ROOMS_Y):
        i = int(rng.integers(ROOMS_X))
        x, y = i * ROOM_M + rng.uniform(1.0, ROOM_M - 1.0), j * ROOM_M
        fill(x - DOOR_M / 2, y - half, x + DOOR_M / 2, y + half, False)

    rooms: list[Rect] = []
    furniture: list[Place] = []
    for j in range(ROOMS_Y):
        for i in range(ROOMS_X):
            room = Rect(i * ROOM_M, j * ROOM_M, (i + 1) * ROOM_M, (j + 1) * ROOM_M)
            rooms.append(room)
            for k in range(int(rng.integers(1, 4))):
                length, depth = rng.uniform(0.5, 1.6), rng.uniform(0.4, 0.9)
                cx = rng.uniform(room.x_min_m + 1.2, room.x_max_m - 1.2)
                cy = rng.uniform(room.y_min_m + 1.2, room.y_max_m - 1.2)
                rect = Rect(cx - length / 2, cy - depth / 2, cx + length / 2, cy + depth / 2)
                fill(rect.x_min_m, rect.y_min_m, rect.x_max_m, rect.y_max_m)
                furniture.append(Place(
                    kind="furniture", id=f"f{len(furniture)}", type="table", rect=rect,
                    pose=Pose2D(cx, cy, 0.0), size_m=(length, depth, 0.75),
                ))
    return OccupancyGrid(occupied=occ, resolution_m=RES), rooms, furniture


def _ms(values: list[float]) -> str:
    return f"median {1e3 * statistics.median(values):6.1f} ms, max {1e3 * max(values):6.1f} ms"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--map", help="a Nav2 map YAML to plan on instead of the synthetic house")
    parser.add_argument("--plans", type=int, default=50)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    rng = np.random.default_rng(args.seed)

    rooms: list[Rect] = []
    furniture: list[Place] = []
    if args.map:
        grid = load_nav2_map(args.map)
        label = args.map
    else:
        grid, rooms, furniture = synthetic_house(rng)
        label = "synthetic 20 x 15 m, 12 rooms"
    rows, cols = grid.shape
    print(f"map: {label}: {cols} x {rows} cells at {grid.resolution_m} m")

    t0 = time.perf_counter()
    costmap = Costmap.from_grid(grid)
    t_costmap = time.perf_counter() - t0
    t0 = time.perf_counter()
    planner = GridPlanner(costmap)
    t_planner = time.perf_counter() - t0
    print(f"costmap build {1e3 * t_costmap:.1f} ms, planner build {1e3 * t_planner:.1f} ms")

    free_rows, free_cols = np.nonzero(~costmap.lethal)
    if free_rows.size < 2:
        raise SystemExit("the map has fewer than two free cells")

    def random_pose() -> Pose2D:
        k = int(rng.integers(free_rows.size))
        x, y = grid.cell_to_world(int(free_rows[k]), int(free_cols[k]))
        return Pose2D(x, y, 0.0)

    times: list[float] = []
    ok = 0
    lengths: list[float] = []
    for _ in range(args.plans):
        t0 = time.perf_counter()
        result = planner.plan(random_pose(), random_pose())
        times.append(time.perf_counter() - t0)
        if result.ok:
            ok += 1
            lengths.append(result.path.length_m)
    print(f"plan x{args.plans}: {_ms(times)} ({ok} found, "
          f"median length {statistics.median(lengths) if lengths else 0.0:.1f} m)")

    t_reach: list[float] = []
    for _ in range(10):
        start = random_pose()
        t0 = time.perf_counter()
        planner.reachable_cost(start)
        t_reach.append(time.perf_counter() - t0)
    print(f"reachable_cost x10: {_ms(t_reach)}")

    if rooms:
        selector = GridGoalPoseSelector(planner)
        t_room, t_beside = [], []
        for room in rooms:
            t0 = time.perf_counter()
            selector.pose_in_room(room, random_pose())
            t_room.append(time.perf_counter() - t0)
        for place in furniture:
            t0 = time.perf_counter()
            selector.pose_beside(place, random_pose())
            t_beside.append(time.perf_counter() - t0)
        print(f"pose_in_room x{len(t_room)}: {_ms(t_room)}")
        print(f"pose_beside x{len(t_beside)}: {_ms(t_beside)}")


if __name__ == "__main__":
    main()
