"""Search-order speed, and how each strategy's time to first sight compares with errand's.

Usage:
    PYTHONPATH=. .venv/bin/python bench/bench_search_order.py [--repeat 5] [--instances 100] [--seed 0] [--json]

Instances: n candidate surfaces and the start uniform in a 12 x 8 m house, straight-line travel
at 0.5 m/s (the caller would use planner path lengths), 4-12 s per inspection, P(on surface)
Dirichlet(0.7) scaled to leave 10 % for elsewhere, p_detect 0.9. ``semantic`` gets a similarity
that is a noisy increasing function of the probability (the 2018 cue is informative but blind to
distance). Reported per strategy, relative to errand: E[T] under the belief (the mean of per-instance
ratios; not shown for oracle, whose order is chosen by the truth, not the belief), and the mean
realised time to first sight when the truth is drawn from the belief (the target missed or
elsewhere costs the whole tour; a ratio of means, since single draws are heavy-tailed), with the
first-attempt success rate.
"""

from __future__ import annotations

import argparse
import json
import statistics
import time

import numpy as np

from executive.search_order import STRATEGIES, exact_order, expected_time, heuristic_order, plan_order

P_DETECT = 0.9
ELSEWHERE = 0.1


def instance(n: int, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    points = rng.uniform((0.0, 0.0), (12.0, 8.0), (n + 1, 2))
    travel = np.linalg.norm(points[:, None] - points[None], axis=2) / 0.5
    probabilities = rng.dirichlet(np.full(n, 0.7)) * (1.0 - ELSEWHERE)
    similarity = np.clip(0.45 + 0.06 * np.log(probabilities * n) + rng.normal(0.0, 0.05, n), -1.0, 1.0)
    return probabilities, travel, rng.uniform(4.0, 12.0, n), similarity


def median_time(fn: object, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        started = time.perf_counter()
        fn()  # type: ignore[operator]
        times.append(time.perf_counter() - started)
    return statistics.median(times)


def timings(repeat: int, seed: int) -> dict[str, list[dict[str, float]]]:
    rng = np.random.default_rng(seed)
    exact, heuristic = [], []
    for n in (8, 10, 12):
        p, travel, inspect, _ = instance(n, rng)
        exact.append({"n": n, "median_ms": 1e3 * median_time(lambda: exact_order(p, travel, inspect), repeat)})
    for n in (12, 20, 40):
        p, travel, inspect, _ = instance(n, rng)
        row = {"n": n, "median_ms": 1e3 * median_time(lambda: heuristic_order(p, travel, inspect), repeat)}
        if n == 12:  # where both run: how far the heuristic is from the optimum
            gaps = []
            for _ in range(20):
                p, travel, inspect, _ = instance(n, rng)
                best = expected_time(exact_order(p, travel, inspect), p, travel, inspect)
                gaps.append(expected_time(heuristic_order(p, travel, inspect), p, travel, inspect) / best - 1.0)
            row.update(mean_gap=statistics.mean(gaps), max_gap=max(gaps))
        heuristic.append(row)
    return {"exact": exact, "heuristic": heuristic}


def realised_time(order: tuple[int, ...], truth: int, detected: bool, travel: np.ndarray, inspect: np.ndarray) -> float:
    elapsed, here = 0.0, 0
    for i in order:
        elapsed += travel[here, i + 1] + inspect[i]
        if i == truth and detected:
            return elapsed
        here = i + 1
    return elapsed


def compare(n: int, instances: int, seed: int) -> dict[str, dict[str, float | None]]:
    rng = np.random.default_rng(seed + 1000 * n)
    expected: dict[str, list[float]] = {s: [] for s in STRATEGIES}
    realised: dict[str, list[float]] = {s: [] for s in STRATEGIES}
    first: dict[str, list[bool]] = {s: [] for s in STRATEGIES}
    for _ in range(instances):
        p, travel, inspect, similarity = instance(n, rng)
        truth = int(rng.choice(n + 1, p=np.append(p, ELSEWHERE)))  # n: elsewhere
        detected = bool(rng.random() < P_DETECT)
        plans = {s: plan_order(s, p, travel, inspect, p_detect=P_DETECT, similarity=similarity,
                               rng=np.random.default_rng(int(rng.integers(2**32))),
                               oracle_index=truth if truth < n else None) for s in STRATEGIES}
        for s, plan in plans.items():
            expected[s].append(plan.expected_time_s / plans["errand"].expected_time_s)
            realised[s].append(realised_time(plan.order, truth, detected, travel, inspect))
            first[s].append(plan.order[0] == truth and detected)
    base = statistics.mean(realised["errand"])
    return {s: {"expected_vs_errand": None if s == "oracle" else statistics.mean(expected[s]),
                "realised_vs_errand": statistics.mean(realised[s]) / base,
                "realised_mean_s": statistics.mean(realised[s]),
                "first_attempt": statistics.mean(first[s])} for s in STRATEGIES}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--instances", type=int, default=100)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    results = {"timings": timings(args.repeat, args.seed),
               "strategies": {str(n): compare(n, args.instances, args.seed) for n in (6, 10, 20)}}
    if args.json:
        print(json.dumps(results))
        return
    for row in results["timings"]["exact"]:
        print(f"exact DP        n = {row['n']:>2}: {row['median_ms']:7.1f} ms")
    for row in results["timings"]["heuristic"]:
        gap = (f"  (vs exact on 20 instances: mean +{100 * row['mean_gap']:.2f} %, max +{100 * row['max_gap']:.2f} %)"
               if "mean_gap" in row else "")
        print(f"heuristic       n = {row['n']:>2}: {row['median_ms']:7.1f} ms{gap}")
    for n, table in results["strategies"].items():
        print(f"\n{args.instances} instances, n = {n}: relative to errand")
        print(f"  {'strategy':<9} {'E[T]':>7} {'realised':>9} {'(mean s)':>9} {'first try':>10}")
        for s, row in table.items():
            e = "n/a" if row["expected_vs_errand"] is None else f"{row['expected_vs_errand']:.3f}"
            print(f"  {s:<9} {e:>7} {row['realised_vs_errand']:9.3f} {row['realised_mean_s']:9.1f} "
                  f"{row['first_attempt']:10.2f}")


if __name__ == "__main__":
    main()
