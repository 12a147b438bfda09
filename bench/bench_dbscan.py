"""Map-aware DBSCAN speed on synthetic objects, and semantic-map integration cost per frame.

Usage:
    PYTHONPATH=. .venv/bin/python bench/bench_dbscan.py [--repeat 3] [--json]

Objects are scattered in clumps over a 40 x 40 m grid of 4 x 4 m rooms (0.1 m walls with a
1 m door in each); eps 0.8 m, min_samples 3. Target: well under a second for 10 000 objects.
"""

from __future__ import annotations

import argparse
import json
import statistics
import time

import numpy as np

from executive.messages import Detection, OccupancyGrid
from perception.map_dbscan import map_aware_dbscan
from perception.semantic_map import SemanticMap

RES = 0.05


def house_grid(size_m: float = 40.0, room_m: float = 4.0) -> OccupancyGrid:
    n = int(size_m / RES)
    occ = np.zeros((n, n), dtype=bool)
    step = int(room_m / RES)
    door = int(1.0 / RES)
    for k in range(0, n + 1, step):
        k = min(k, n - 2)
        occ[k : k + 2, :] = True
        occ[:, k : k + 2] = True
    for k in range(step, n - 1, step):  # a door in every wall piece
        for m in range(0, n - step + 1, step):
            mid = m + step // 2
            occ[k : k + 2, mid - door // 2 : mid + door // 2] = False
            occ[mid - door // 2 : mid + door // 2, k : k + 2] = False
    return OccupancyGrid(occupied=occ, resolution_m=RES, origin_m=(0.0, 0.0))


def synthetic_objects(count: int, rng: np.random.Generator, size_m: float = 40.0) -> np.ndarray:
    clumps = rng.uniform(0.5, size_m - 0.5, (max(count // 10, 1), 2))
    pts = clumps[rng.integers(0, len(clumps), count)] + rng.normal(0, 0.25, (count, 2))
    return np.clip(pts, 0.05, size_m - 0.05)


def time_dbscan(count: int, repeat: int) -> dict[str, float]:
    grid = house_grid()
    pts = synthetic_objects(count, np.random.default_rng(count))
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        labels = map_aware_dbscan(pts, grid, eps_m=0.8, min_samples=3)
        times.append(time.perf_counter() - t0)
    return {"objects": count, "median_s": statistics.median(times), "clusters": int(labels.max() + 1),
            "noise": int((labels < 0).sum())}


def time_integrate(repeat: int) -> dict[str, float]:
    rng = np.random.default_rng(0)
    truth = rng.uniform(0, 20, (200, 2))
    smap = SemanticMap(objects_need_support=False)  # synthetic frames carry no furniture
    frames = []
    for f in range(100):
        pick = rng.choice(len(truth), 25, replace=False)
        frames.append([
            Detection("cup", 0.8, "object", (float(truth[i, 0] + rng.normal(0, 0.02)), float(truth[i, 1] + rng.normal(0, 0.02)), 0.8),
                      (0.08, 0.08, 0.08), (0, 0, 1, 1), float(f)) for i in pick
        ])
    t0 = time.perf_counter()
    for f, frame in enumerate(frames):
        smap.integrate(frame, now_s=float(f))
    per_frame = (time.perf_counter() - t0) / len(frames)
    return {"detections_per_frame": 25, "mapped_objects": len(smap.objects), "per_frame_ms": per_frame * 1e3}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    results = {"dbscan": [time_dbscan(n, args.repeat) for n in (1_000, 10_000)], "integrate": time_integrate(args.repeat)}
    if args.json:
        print(json.dumps(results))
        return
    for row in results["dbscan"]:
        print(f"map-aware DBSCAN {row['objects']:>6} objects: {row['median_s'] * 1e3:7.1f} ms "
              f"({row['clusters']} clusters, {row['noise']} noise)")
    r = results["integrate"]
    print(f"SemanticMap.integrate: {r['per_frame_ms']:.2f} ms a frame of {r['detections_per_frame']} detections "
          f"({r['mapped_objects']} objects mapped)")


if __name__ == "__main__":
    main()
