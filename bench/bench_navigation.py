"""Navigation benchmark: wall seconds per "go to" mission, sim/wall ratio, tick overhead.

Usage: .venv/bin/python bench/bench_navigation.py [--world seed_apartment] [--places world|map]

Runs "go to the ROOM" for every room of the world, each from the robot's start in a fresh
session, and prints per-mission and summary figures. By default places come from the world file
and no camera renders (navigation alone); ``--places map`` resolves them on the cached semantic
map and maps while moving, as ``errand run`` does.
"""

from __future__ import annotations

import argparse
import statistics
import time

import py_trees

from executive.compose import open_session, parse_command
from executive.execute import execute_request


class TimedSim:
    """Wraps the session's advance() to split wall time between physics and the tree."""

    def __init__(self, sim) -> None:
        self.sim = sim
        self.physics_wall_s = 0.0

    @property
    def now_s(self) -> float:
        return self.sim.now_s

    def advance(self, duration_s: float) -> None:
        start = time.perf_counter()
        self.sim.advance(duration_s)
        self.physics_wall_s += time.perf_counter() - start

    def __getattr__(self, name):
        return getattr(self.sim, name)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--world", default="seed_apartment")
    parser.add_argument("--places", default="world", choices=["world", "map"],
                        help="world: ground-truth places, no camera (navigation alone, the default); "
                        "map: the world's cached semantic map, mapping while moving")
    args = parser.parse_args()

    setup_start = time.perf_counter()
    session = open_session(args.world, places=args.places)
    setup_s = time.perf_counter() - setup_start
    rooms = [r.id for r in session.world.rooms]
    print(f"world {args.world}: {len(rooms)} rooms; session set-up (compile + ray-cast map) {setup_s:.2f} s")
    print(f"{'room':16s} {'status':8s} {'sim_s':>7s} {'wall_s':>7s} {'ratio':>6s} {'path_m':>7s} {'tick_ms':>8s}")
    ratios, walls, tick_ms = [], [], []
    for room in rooms:
        session = open_session(args.world, places=args.places)
        timed = TimedSim(session.sim)
        session.sim = timed
        py_trees.blackboard.Blackboard.clear()
        result = execute_request(parse_command(f"go to the {room}", session.world), session)
        tree_wall = result["wall_time_s"] - timed.physics_wall_s
        per_tick = 1000.0 * tree_wall / max(1, result["ticks"])
        ratio = result["sim_time_s"] / result["wall_time_s"]
        ratios.append(ratio)
        walls.append(result["wall_time_s"])
        tick_ms.append(per_tick)
        print(
            f"{room:16s} {result['status']:8s} {result['sim_time_s']:7.1f} {result['wall_time_s']:7.2f} "
            f"{ratio:6.0f} {result['path_length_m']:7.2f} {per_tick:8.3f}"
        )
    print(
        f"median wall per mission {statistics.median(walls):.2f} s; sim/wall ratio median "
        f"{statistics.median(ratios):.0f}x (min {min(ratios):.0f}x); tree tick overhead median "
        f"{statistics.median(tick_ms):.3f} ms per tick"
    )


if __name__ == "__main__":
    main()
