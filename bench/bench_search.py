"""Search benchmark: "find the X" on a mapped house with each search strategy.

Usage:
    PYTHONPATH=. .venv/bin/python bench/bench_search.py [--world seed_apartment] [--targets 8]
        [--strategies errand semantic nearest tsp random oracle] [--condition unseen|seen]
        [--detector oracle|cnn] [--json OUT.jsonl]

Each mission starts from the robot's start pose in a fresh session on the world's cached map.
``unseen`` (the 2018 paper's setting) removes the target's own sightings from the map and the
memory first, so the search has only what else was seen on each surface (semantic similarity),
the ontology priors and distances; ``seen`` keeps them (the passive-learning memory at work).
Per strategy: success, first-attempt success (the first surface inspected held the target), the
number of surfaces inspected, sim time to first sight, and its ratio to the ``oracle`` strategy's
time for the same target (DESIGN.md, Measures).
"""

from __future__ import annotations

import argparse
import json
import shutil
import statistics
import tempfile
import time
from pathlib import Path

import sim  # noqa: F401  (sets MUJOCO_GL before mujoco loads)
from executive.compose import open_session, parse_command, search_oracle
from executive.execute import execute_request
from executive.mapping import cached_map
from sim.world_file import load_world

STRATEGIES = ("errand", "semantic", "nearest", "tsp", "random", "oracle")


def without_target(doc: dict, target: str) -> dict:
    """The map with every sighting of ``target`` removed: objects and each surface's memory."""
    doc = json.loads(json.dumps(doc))
    doc["objects"] = [o for o in doc["objects"] if o["label"] != target]
    for furniture in doc["furniture"]:
        memory = furniture.get("memory")
        if memory:
            memory["weights"] = {k: v for k, v in memory["weights"].items() if k != target}
            memory["history"] = [h for h in memory["history"] if h["label"] != target]
    return doc


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--world", default="seed_apartment")
    ap.add_argument("--targets", type=int, default=8, help="how many object types (spread over the list)")
    ap.add_argument("--strategies", nargs="+", default=list(STRATEGIES), choices=STRATEGIES)
    ap.add_argument("--condition", default="unseen", choices=["unseen", "seen"])
    ap.add_argument("--detector", default="oracle", choices=["oracle", "cnn"])
    ap.add_argument("--max-sim-time", type=float, default=600.0)
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args()

    world = load_world(args.world)
    map_path = cached_map(world, detector=args.detector)
    doc = json.loads(map_path.read_text())
    types = sorted({o.type for o in world.objects})
    step = max(1, len(types) // args.targets)
    targets = types[::step][: args.targets]
    rows = []
    folder = Path(tempfile.mkdtemp(prefix="bench-search-"))
    for sibling in map_path.parent.iterdir():  # the Nav2 grid the map refers to
        if sibling.name != map_path.name and sibling.is_file():
            shutil.copy(sibling, folder / sibling.name)
    for target in targets:
        path = folder / f"{target}.json"
        path.write_text(json.dumps(without_target(doc, target) if args.condition == "unseen" else doc))
        for strategy in args.strategies:
            session = open_session(world, map_ref=path, detector=args.detector)
            request = parse_command(f"find the {target.replace('_', ' ')}", world)
            started = time.perf_counter()
            result = execute_request(request, session, strategy=strategy, max_sim_time_s=args.max_sim_time,
                                     oracle=search_oracle(session) if strategy == "oracle" else None)
            found = result.get("found")
            row = {"target": target, "strategy": strategy, "status": result["status"],
                   "visited": result["visited"], "found_on": found["support"] if found else None,
                   "first_attempt": bool(found and result["visited"][:1] == [found["support"]]),
                   "time_to_sight_s": found["sim_time_s"] if found else None,
                   "sim_time_s": result["sim_time_s"], "wall_s": round(time.perf_counter() - started, 2)}
            rows.append(row)
            print(f"{target:16s} {strategy:9s} {row['status']:8s} inspected {len(row['visited']):2d} "
                  f"sight {row['time_to_sight_s'] if found else '-':>7} s  wall {row['wall_s']:6.2f} s", flush=True)
    if args.json:
        args.json.write_text("".join(json.dumps(r) + "\n" for r in rows))
    oracle_time = {r["target"]: r["time_to_sight_s"] for r in rows if r["strategy"] == "oracle"}
    print(f"\n{args.world}, condition {args.condition}, {len(targets)} targets, detector {args.detector}")
    print(f"{'strategy':9s} {'success':>8s} {'first':>6s} {'inspected':>9s} {'sight_s':>8s} {'ratio':>6s}")
    for strategy in args.strategies:
        mine = [r for r in rows if r["strategy"] == strategy]
        ok = [r for r in mine if r["time_to_sight_s"] is not None]
        ratios = [r["time_to_sight_s"] / oracle_time[r["target"]] for r in ok
                  if oracle_time.get(r["target"])]
        print(f"{strategy:9s} {len(ok)}/{len(mine):<6d} {sum(r['first_attempt'] for r in mine) / len(mine):6.2f} "
              f"{statistics.mean(len(r['visited']) for r in mine):9.1f} "
              f"{statistics.mean(r['time_to_sight_s'] for r in ok) if ok else float('nan'):8.1f} "
              f"{statistics.mean(ratios) if ratios else float('nan'):6.2f}")


if __name__ == "__main__":
    main()
