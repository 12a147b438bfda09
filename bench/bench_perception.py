"""Perception speed at 320x240: render rates, proposal and detection time per frame.

Usage:
    PYTHONPATH=. .venv/bin/python bench/bench_perception.py [--frames 60] [--seed 0]

Renders seed_apartment from a few poses facing its tables (set directly: a benchmark, not a
run), then times: each image kind alone and a full capture, with shadows off (the default) and
on (shadow map 4096, the sun casting); the proposal routes; the ProposalDetector with a dummy
classifier (so the CNN's cost is excluded) and the OracleDetector.
"""

from __future__ import annotations

import argparse
import math
import statistics
import time
from collections.abc import Callable

import numpy as np

import sim  # noqa: F401  (sets MUJOCO_GL before mujoco loads)
from perception.detector import ProposalDetector
from perception.instance_proposals import InstanceProposer
from perception.surface_segmentation import SurfaceSegmenter
from sim.camera import HeadCamera
from sim.oracle_detector import OracleDetector
from sim.session import MujocoSession
from sim.world_file import load_world
from tests.rendered_views import face

VIEWS = (("table_a", -math.pi / 2, 1.1), ("table_d", 0.0, 1.2), ("table_b", math.pi, 1.2),
         ("table_e", math.pi / 2, 1.2), ("coffee_table_1", math.pi / 2, 1.0))


def per_second(fn: Callable[[], object], n: int) -> float:
    fn()
    start = time.perf_counter()
    for _ in range(n):
        fn()
    return n / (time.perf_counter() - start)


def median_ms(fn: Callable[[], object], n: int) -> float:
    times = []
    for _ in range(n):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return 1000.0 * statistics.median(times)


def dummy_classifier(crops: list[np.ndarray], kind: str) -> list[list[tuple[str, float]]]:
    return [[("unknown", 1.0)] for _ in crops]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=60)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    n = args.frames

    session = MujocoSession(load_world("seed_apartment"), seed=args.seed)
    world = session.world
    frames = []
    for furniture_id, bearing, distance in VIEWS:
        item = world.furniture_by_id(furniture_id)
        face(session, (item.pose.x_m, item.pose.y_m, item.size_m[2]), distance_m=distance,
             bearing_rad=bearing)
        frames.append(HeadCamera(session.model, session.data, clock=session).capture())
    face(session, (8.3, 10.3, 0.75), distance_m=1.1, bearing_rad=-math.pi / 2)

    print("render, 320x240, frames/s (one view)")
    for label, shadows in (("shadows off", False), ("shadows on", True)):
        if shadows:
            session.model.vis.quality.shadowsize = 4096
            session.model.light_castshadow[:] = 1
        camera = HeadCamera(session.model, session.data, clock=session, shadows=shadows)
        rates = {
            "rgb": per_second(lambda: camera.render(depth=False, instances=False), n),
            "depth": per_second(lambda: camera.render(rgb=False, instances=False), n),
            "seg": per_second(lambda: camera.render(rgb=False, depth=False), n),
            "capture (all three)": per_second(camera.capture, n),
        }
        print(f"  {label:12s} " + "  ".join(f"{k} {v:6.0f}" for k, v in rates.items()))
        camera.close()
    session.model.vis.quality.shadowsize = 0
    session.model.light_castshadow[:] = 0

    rng = np.random.default_rng(args.seed)
    segmenter = SurfaceSegmenter(rng=rng)
    proposer = InstanceProposer()
    detector = ProposalDetector(dummy_classifier, rng=rng)
    oracle = OracleDetector(session.model, session.data, world, rng=rng)
    reps = max(1, n // len(frames))
    rows = {
        "instance proposals": lambda f: proposer.propose(f),
        "surface segmentation (no hypothesis)": lambda f: segmenter.segment(f, None),
        "ProposalDetector + dummy classifier": lambda f: detector.detect(f),
        "OracleDetector": lambda f: oracle.detect(f),
    }
    print(f"per frame, median ms over {reps * len(frames)} frames of {len(frames)} views")
    for name, fn in rows.items():
        times = [median_ms(lambda f=f: fn(f), reps) for f in frames]
        print(f"  {name:38s} {statistics.median(times):6.1f}  (max view {max(times):.1f})")
    counts = [sum(d.kind == "object" for d in detector.detect(f)) for f in frames]
    print(f"object detections per view: {counts}")


if __name__ == "__main__":
    main()
