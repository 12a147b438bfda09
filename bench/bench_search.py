"""Search benchmark: the 2018 paper's experiment, redone with every strategy.

Usage:
    PYTHONPATH=. .venv/bin/python bench/bench_search.py [--world seed_apartment] [--per-table 4]
        [--strategies errand semantic nearest tsp random oracle] [--condition unseen|seen]
        [--detector oracle|cnn] [--workers 2] [--out DIR]

The protocol: a mapped house with five category tables (seed_apartment's table_a .. table_e:
tools, gadgets, office supplies, kitchen things, toys); 4 objects from each table (20), each asked
for by name ("find the stapler") from the robot's fixed start, in a fresh session on the world's
cached map. ``unseen`` (the paper's setting, the default) removes the target's own sightings from
the map and the memory first: the robot knows what else it saw on every surface (semantic
similarity), the ontology's priors and the distances, but has never seen the object it is asked
for — as for an object put there after mapping. ``seen`` keeps them (the memory at work).

Per strategy: first-attempt success (the first surface inspected held the target), mean surfaces
inspected, mean sim time to first sight, the mean ratio of that time to the ``oracle`` strategy's
on the same query, and mean path length; plus success by attempt and the time distribution as
PNG (the paper's figures 4 and 5), and every mission's row as JSONL, in ``--out``.
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
import shutil
import statistics
import tempfile
import time
from pathlib import Path

STRATEGIES = ("errand", "semantic", "nearest", "tsp", "random", "oracle")
CATEGORY_TABLES = ("table_a", "table_b", "table_c", "table_d", "table_e")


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


def targets_of(world, per_table: int) -> list[str]:
    """``per_table`` object types from each category table, in the world file's order."""
    out: list[str] = []
    for table in CATEGORY_TABLES:
        types = [o.type for o in world.objects if o.support == table]
        out += [t for t in dict.fromkeys(types)][:per_table]
    return out


def run_one(job: tuple[str, str, str, str, str, float, int]) -> dict:
    world_ref, map_path, target, strategy, detector, max_sim_time_s, seed = job
    import sim  # noqa: F401  (sets MUJOCO_GL before mujoco loads)
    from executive.compose import open_session, parse_command, search_oracle
    from executive.execute import execute_request
    from sim.world_file import load_world

    world = load_world(world_ref)
    session = open_session(world, map_ref=map_path, detector=detector)
    request = parse_command(f"find the {target.replace('_', ' ')}", world)
    started = time.perf_counter()
    result = execute_request(request, session, strategy=strategy, max_sim_time_s=max_sim_time_s, seed=seed,
                             oracle=search_oracle(session) if strategy == "oracle" else None)
    found = result.get("found")
    return {"target": target, "strategy": strategy, "status": result["status"], "visited": result["visited"],
            "found_on": found["support"] if found else None,
            "attempt": (result["visited"].index(found["support"]) + 1
                        if found and found["support"] in result["visited"] else None),
            "time_to_sight_s": found["sim_time_s"] if found else None,
            "path_length_m": result["path_length_m"], "sim_time_s": result["sim_time_s"],
            "wall_s": round(time.perf_counter() - started, 2)}


def summary(rows: list[dict], strategies: list[str]) -> list[dict]:
    oracle_time = {r["target"]: r["time_to_sight_s"] for r in rows if r["strategy"] == "oracle"}
    out = []
    for strategy in strategies:
        mine = [r for r in rows if r["strategy"] == strategy]
        ok = [r for r in mine if r["time_to_sight_s"] is not None]
        ratios = [r["time_to_sight_s"] / oracle_time[r["target"]] for r in ok if oracle_time.get(r["target"])]
        out.append({
            "strategy": strategy, "missions": len(mine), "found": len(ok),
            "first_attempt": sum(r["attempt"] == 1 for r in mine) / max(1, len(mine)),
            "inspected": statistics.mean(len(r["visited"]) for r in mine) if mine else float("nan"),
            "time_s": statistics.mean(r["time_to_sight_s"] for r in ok) if ok else float("nan"),
            "ratio_to_oracle": statistics.mean(ratios) if ratios else float("nan"),
            "path_m": statistics.mean(r["path_length_m"] for r in mine) if mine else float("nan"),
            "wall_s": statistics.mean(r["wall_s"] for r in mine) if mine else float("nan"),
        })
    return out


def plots(rows: list[dict], strategies: list[str], folder: Path) -> list[Path]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    written = []
    fig, ax = plt.subplots(figsize=(6, 4))
    most = max((len(r["visited"]) for r in rows), default=1)
    for strategy in strategies:
        mine = [r for r in rows if r["strategy"] == strategy]
        share = [sum(1 for r in mine if r["attempt"] is not None and r["attempt"] <= k) / max(1, len(mine))
                 for k in range(1, most + 1)]
        ax.plot(range(1, most + 1), share, marker="o", label=strategy)
    ax.set_xlabel("surfaces inspected")
    ax.xaxis.get_major_locator().set_params(integer=True)
    ax.set_ylabel("share of targets found")
    ax.set_title("Success by attempt")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    written.append(folder / "success_by_attempt.png")
    fig.savefig(written[-1], dpi=120)
    plt.close(fig)
    fig, ax = plt.subplots(figsize=(6, 4))
    data = [[r["time_to_sight_s"] for r in rows if r["strategy"] == s and r["time_to_sight_s"] is not None]
            for s in strategies]
    ax.boxplot(data, tick_labels=strategies)
    ax.set_ylabel("sim time to first sight (s)")
    ax.set_title("Time to first sight")
    ax.grid(alpha=0.3, axis="y")
    fig.tight_layout()
    written.append(folder / "time_to_sight.png")
    fig.savefig(written[-1], dpi=120)
    plt.close(fig)
    return written


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--world", default="seed_apartment")
    ap.add_argument("--per-table", type=int, default=4, help="objects per category table (the paper: 4)")
    ap.add_argument("--strategies", nargs="+", default=list(STRATEGIES), choices=STRATEGIES)
    ap.add_argument("--condition", default="unseen", choices=["unseen", "seen"])
    ap.add_argument("--detector", default="oracle", choices=["oracle", "cnn"])
    ap.add_argument("--workers", type=int, default=1)
    ap.add_argument("--max-sim-time", type=float, default=600.0)
    ap.add_argument("--out", type=Path, default=None, help="folder for rows.jsonl and the PNG plots")
    args = ap.parse_args()

    import sim  # noqa: F401
    from executive.mapping import cached_map
    from sim.world_file import load_world

    world = load_world(args.world)
    map_path = cached_map(world, detector=args.detector)
    doc = json.loads(map_path.read_text())
    targets = targets_of(world, args.per_table)
    folder = Path(tempfile.mkdtemp(prefix="bench-search-"))
    for sibling in map_path.parent.iterdir():  # the Nav2 grid the map refers to
        if sibling.name != map_path.name and sibling.is_file():
            shutil.copy(sibling, folder / sibling.name)
    jobs = []
    for k, target in enumerate(targets):
        path = folder / f"{target}.json"
        path.write_text(json.dumps(without_target(doc, target) if args.condition == "unseen" else doc))
        # the seed only matters to ``random``: a different shuffle for every query
        jobs += [(args.world, str(path), target, s, args.detector, args.max_sim_time, k) for s in args.strategies]
    started = time.perf_counter()
    rows = []
    if args.workers > 1:
        with multiprocessing.get_context("spawn").Pool(args.workers) as pool:
            for row in pool.imap(run_one, jobs):
                rows.append(row)
                print(_line(row), flush=True)
    else:
        for job in jobs:
            rows.append(run_one(job))
            print(_line(rows[-1]), flush=True)
    wall = time.perf_counter() - started
    print(f"\n{args.world}, condition {args.condition}, {len(targets)} targets, detector {args.detector}, "
          f"{len(rows)} missions in {wall:.0f} s wall ({args.workers} worker(s))")
    print(f"{'strategy':9s} {'found':>7s} {'first':>6s} {'inspected':>9s} {'sight_s':>8s} {'/oracle':>8s} "
          f"{'path_m':>7s} {'wall_s':>7s}")
    for s in summary(rows, args.strategies):
        print(f"{s['strategy']:9s} {s['found']:>3d}/{s['missions']:<3d} {s['first_attempt']:6.2f} {s['inspected']:9.1f} "
              f"{s['time_s']:8.1f} {s['ratio_to_oracle']:8.2f} {s['path_m']:7.1f} {s['wall_s']:7.2f}")
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / "rows.jsonl").write_text("".join(json.dumps(r) + "\n" for r in rows))
        for path in plots(rows, args.strategies, args.out):
            print(path)


def _line(row: dict) -> str:
    sight = f"{row['time_to_sight_s']:7.1f}" if row["time_to_sight_s"] is not None else "      -"
    return (f"{row['target']:16s} {row['strategy']:9s} {row['status']:8s} attempt {row['attempt'] or '-':>2} "
            f"inspected {len(row['visited']):2d} sight {sight} s wall {row['wall_s']:6.2f} s")


if __name__ == "__main__":
    main()
