"""Search benchmark: the 2018 paper's experiment, redone with every strategy.

Usage:
    PYTHONPATH=. .venv/bin/python bench/bench_search.py [--world seed_apartment] [--per-table 4]
        [--strategies errand semantic nearest tsp random oracle] [--condition unseen|seen]
        [--detector oracle|cnn] [--workers 2] [--out DIR]

The same run as ``errand eval bench/suites/search.yaml`` (the suite file is the protocol; this
script keeps its knobs as options and runs it through ``executive.evaluation``).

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
PNG (the paper's figures 4 and 5), and every mission's row as ``results.jsonl``, in ``--out``.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from executive.evaluation_suite import (  # noqa: F401  (without_target: kept importable from here)
    STRATEGIES,
    CommandItem,
    SearchTargets,
    Suite,
    expand_jobs,
    search_targets,
    without_target,
)

CATEGORY_TABLES = ("table_a", "table_b", "table_c", "table_d", "table_e")


def targets_of(world: object, per_table: int) -> list[str]:
    """``per_table`` object types from each category table, in the world file's order."""
    return search_targets(world, SearchTargets(per_table=per_table, tables=CATEGORY_TABLES))


def search_suite(*, world: str, per_table: int, strategies: list[str], condition: str, detector: str,
                 max_sim_time_s: float) -> Suite:
    """bench/suites/search.yaml, with these knobs."""
    spec = SearchTargets(per_table=per_table, condition=condition, tables=CATEGORY_TABLES, seed_per_target=True)
    return Suite(name="search", file="bench_search.py", worlds=(world,),
                 items=(CommandItem(field="commands[0]", search=spec),), strategies=tuple(strategies),
                 seeds=(0,), detector=detector, max_sim_time_s=max_sim_time_s)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--world", default="seed_apartment")
    ap.add_argument("--per-table", type=int, default=4, help="objects per category table (the paper: 4)")
    ap.add_argument("--strategies", nargs="+", default=list(STRATEGIES), choices=STRATEGIES)
    ap.add_argument("--condition", default="unseen", choices=["unseen", "seen"])
    ap.add_argument("--detector", default="oracle", choices=["oracle", "cnn"])
    ap.add_argument("--workers", type=int, default=1)
    ap.add_argument("--max-sim-time", type=float, default=600.0)
    ap.add_argument("--out", type=Path, default=None, help="folder for results.jsonl, summary.txt and the PNG plots")
    args = ap.parse_args()

    import sim  # noqa: F401  (sets MUJOCO_GL before mujoco loads)
    from executive.atomic import write_text_atomic
    from executive.evaluation import prepare_bundles, run_jobs
    from executive.evaluation_report import row_line, summary_text, write_plots

    suite = search_suite(world=args.world, per_table=args.per_table, strategies=args.strategies,
                         condition=args.condition, detector=args.detector, max_sim_time_s=args.max_sim_time)
    jobs = expand_jobs(suite)
    bundles = prepare_bundles(jobs)
    done = 0

    def show(row: dict) -> None:
        nonlocal done
        done += 1
        print(row_line(row, done, len(jobs)), flush=True)

    run = run_jobs(jobs, bundles, workers=args.workers, on_row=show)
    table = summary_text(run, args.strategies,
                         title=f"search, condition {args.condition}, {len(jobs) // len(args.strategies)} targets")
    print()
    sys.stdout.write(table)
    if args.out:
        write_text_atomic(args.out / "results.jsonl", "".join(json.dumps(r) + "\n" for r in run.rows))
        write_text_atomic(args.out / "summary.txt", table)
        for path in write_plots(run.rows, args.strategies, args.out):
            print(path)


if __name__ == "__main__":
    main()
