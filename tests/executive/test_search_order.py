"""Search order: the exact DP against brute force, the heuristic against its baselines, every strategy."""

from __future__ import annotations

import itertools
import time

import numpy as np
import pytest

from executive.search_order import (
    STRATEGIES,
    SearchOrder,
    exact_order,
    expected_time,
    heuristic_order,
    plan_order,
    ratio_order,
    tour_time,
)

Instance = tuple[np.ndarray, np.ndarray, np.ndarray]


def instance(n: int, seed: int, *, elsewhere: float = 0.1, speed_m_s: float = 0.5) -> Instance:
    """Candidates in a 12 x 8 m house, Euclidean travel at ``speed_m_s``, 4-12 s per inspection."""
    rng = np.random.default_rng(seed)
    points = rng.uniform((0.0, 0.0), (12.0, 8.0), (n + 1, 2))
    travel = np.linalg.norm(points[:, None] - points[None], axis=2) / speed_m_s
    probabilities = rng.dirichlet(np.full(n, 0.7)) * (1.0 - elsewhere)
    return probabilities, travel, rng.uniform(4.0, 12.0, n)


def brute_force(p: np.ndarray, travel: np.ndarray, inspect: np.ndarray, p_detect: float) -> float:
    """min E[T] over every permutation, evaluated leg by leg independently of the module."""
    orders = np.array(list(itertools.permutations(range(len(p)))))
    here = np.zeros(len(orders), dtype=int)
    not_found = np.ones(len(orders))
    total = np.zeros(len(orders))
    for k in range(len(p)):
        visit = orders[:, k]
        total += not_found * (travel[here, visit + 1] + inspect[visit])
        not_found -= p_detect * p[visit]
        here = visit + 1
    return float(total.min())


def test_expected_time_by_hand() -> None:
    # start -> A 10 s, A -> B 4 s, start -> B 6 s; inspect 2 s; P(A) 0.5, P(B) 0.3, p_detect 0.8.
    travel = np.array([[0.0, 10.0, 6.0], [10.0, 0.0, 4.0], [6.0, 4.0, 0.0]])
    p, inspect = [0.5, 0.3], 2.0
    assert expected_time([0, 1], p, travel, inspect, p_detect=0.8) == pytest.approx(12.0 + (1 - 0.4) * 6.0)
    assert expected_time([1, 0], p, travel, inspect, p_detect=0.8) == pytest.approx(8.0 + (1 - 0.24) * 6.0)
    assert tour_time([1, 0], travel, inspect) == pytest.approx(14.0)
    assert plan_order("errand", p, travel, inspect, p_detect=0.8).order == (1, 0)


@pytest.mark.parametrize("n", range(1, 8))
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_dp_matches_brute_force(n: int, seed: int) -> None:
    p_detect = (0.9, 0.6, 1.0)[seed]
    p, travel, inspect = instance(n, seed * 100 + n, elsewhere=0.05 * seed)
    order = exact_order(p, travel, inspect, p_detect=p_detect)
    assert sorted(order) == list(range(n))
    assert expected_time(order, p, travel, inspect, p_detect=p_detect) == pytest.approx(
        brute_force(p, travel, inspect, p_detect), rel=1e-12)


def test_dp_handles_asymmetric_travel() -> None:
    rng = np.random.default_rng(7)
    p = rng.dirichlet(np.ones(6)) * 0.8
    travel = rng.uniform(1.0, 30.0, (7, 7))  # one-way doors, ramps
    inspect = rng.uniform(0.0, 5.0, 6)
    order = exact_order(p, travel, inspect, p_detect=0.85)
    assert expected_time(order, p, travel, inspect, p_detect=0.85) == pytest.approx(
        brute_force(p, travel, inspect, 0.85))


@pytest.mark.parametrize("seed", range(5))
def test_tsp_is_the_shortest_open_tour(seed: int) -> None:
    p, travel, inspect = instance(6, seed)
    plan = plan_order("tsp", p, travel, inspect)
    shortest = min(tour_time(o, travel, inspect) for o in itertools.permutations(range(6)))
    assert plan.exact and plan.tour_time_s == pytest.approx(shortest)


@pytest.mark.parametrize("seed", range(8))
def test_errand_beats_or_ties_every_other_strategy(seed: int) -> None:
    p, travel, inspect = instance(9, seed)
    similarity = np.random.default_rng(seed).uniform(0.2, 0.8, 9)
    errand = plan_order("errand", p, travel, inspect, p_detect=0.9)
    assert errand.exact
    for strategy in ("semantic", "nearest", "tsp", "random"):
        other = plan_order(strategy, p, travel, inspect, p_detect=0.9, similarity=similarity,
                           rng=np.random.default_rng(seed))
        assert errand.expected_time_s <= other.expected_time_s + 1e-9, strategy


@pytest.mark.parametrize("seed", range(3))
def test_heuristic_is_close_to_the_optimum_where_both_run(seed: int) -> None:
    p, travel, inspect = instance(10, seed)
    best = expected_time(exact_order(p, travel, inspect), p, travel, inspect)
    heuristic = expected_time(heuristic_order(p, travel, inspect), p, travel, inspect)
    assert best <= heuristic + 1e-9
    assert heuristic <= 1.03 * best


@pytest.mark.parametrize("seed", range(3))
def test_heuristic_for_twenty_is_no_worse_than_its_greedy_baselines(seed: int) -> None:
    p, travel, inspect = instance(20, seed)
    started = time.perf_counter()
    plan = plan_order("errand", p, travel, inspect)
    assert time.perf_counter() - started < 0.5
    assert not plan.exact and sorted(plan.order) == list(range(20))
    nearest = plan_order("nearest", p, travel, inspect).expected_time_s
    ratio = expected_time(ratio_order(p, travel, inspect), p, travel, inspect)
    assert plan.expected_time_s <= min(nearest, ratio) + 1e-9
    assert plan.expected_time_s < ratio  # the local search does improve on the ratio rule


@pytest.mark.parametrize("n", [0, 1, 2, 5, 13])
@pytest.mark.parametrize("strategy", STRATEGIES)
def test_every_strategy_returns_a_permutation(strategy: str, n: int) -> None:
    p, travel, inspect = instance(n, n) if n else (np.zeros(0), np.zeros((1, 1)), np.zeros(0))
    plan = plan_order(strategy, p, travel, inspect, similarity=[0.5] * n, rng=np.random.default_rng(0),
                      oracle_index=n - 1 if n else None)
    assert isinstance(plan, SearchOrder) and plan.strategy == strategy
    assert sorted(plan.order) == list(range(n))
    assert plan.expected_time_s == pytest.approx(expected_time(plan.order, p, travel, inspect))


def test_semantic_follows_similarity_then_probability() -> None:
    p, travel, inspect = instance(5, 3)
    p = np.array([0.1, 0.3, 0.2, 0.15, 0.05])
    plan = plan_order("semantic", p, travel, inspect, similarity=[0.4, 0.4, None, 0.9, 0.4])
    assert plan.order == (3, 1, 0, 4, 2)  # None counts as 0, the memory's value for an empty surface


def test_nearest_goes_to_the_closest_next() -> None:
    xs = np.array([0.0, 5.0, 1.0, 3.0])  # start at 0 on a line
    travel = np.abs(xs[:, None] - xs[None])
    assert plan_order("nearest", [0.1, 0.1, 0.1], travel, 1.0).order == (1, 2, 0)


def test_oracle_goes_to_the_truth_first_then_errand() -> None:
    p, travel, inspect = instance(7, 11)
    plan = plan_order("oracle", p, travel, inspect, oracle_index=4)
    assert plan.order[0] == 4
    rest = [i for i in range(7) if i != 4]
    best_rest = min((tuple([4, *o]) for o in itertools.permutations(rest)),
                    key=lambda o: expected_time(o, p, travel, inspect))
    assert plan.expected_time_s == pytest.approx(expected_time(best_rest, p, travel, inspect))
    assert plan_order("oracle", p, travel, inspect).order == plan_order("errand", p, travel, inspect).order


def test_random_is_reproducible_from_the_seed() -> None:
    p, travel, inspect = instance(8, 0)
    first = plan_order("random", p, travel, inspect, rng=np.random.default_rng(42)).order
    again = plan_order("random", p, travel, inspect, rng=np.random.default_rng(42)).order
    other = plan_order("random", p, travel, inspect, rng=np.random.default_rng(43)).order
    assert first == again and first != other


def test_a_near_certain_far_candidate_comes_first_and_distance_breaks_even_odds() -> None:
    xs = np.array([0.0, 3.0, 4.0, -20.0])  # the likely one lies the other way
    travel = np.abs(xs[:, None] - xs[None])
    assert plan_order("errand", [0.01, 0.01, 0.95], travel, 1.0).order[0] == 2
    assert plan_order("nearest", [0.01, 0.01, 0.95], travel, 1.0).order[0] == 0
    assert plan_order("errand", [0.3, 0.3, 0.3], travel, 1.0).order == (0, 1, 2)  # the near ones first


P3, T3, I3 = np.array([0.2, 0.3, 0.1]), np.ones((4, 4)), np.ones(3)


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: plan_order("greedy", P3, T3, I3), "unknown search strategy 'greedy'"),
        (lambda: plan_order("semantc", P3, T3, I3), "did you mean 'semantic'"),
        (lambda: plan_order("errand", [0.6, 0.6, 0.1], T3, I3), "sum to"),
        (lambda: plan_order("errand", [-0.1, 0.3, 0.1], T3, I3), ">= 0"),
        (lambda: plan_order("errand", [[0.1, 0.2]], T3, I3), "1-D"),
        (lambda: plan_order("errand", P3, np.ones((3, 3)), I3), r"\(4, 4\)"),
        (lambda: plan_order("errand", P3, -np.ones((4, 4)), I3), "travel_s"),
        (lambda: plan_order("errand", P3, np.full((4, 4), np.inf), I3), "unreachable"),
        (lambda: plan_order("errand", P3, T3, [1.0, 2.0]), "inspect_s"),
        (lambda: plan_order("errand", P3, T3, -1.0), "inspect_s"),
        (lambda: plan_order("errand", P3, T3, I3, p_detect=0.0), "p_detect"),
        (lambda: plan_order("errand", P3, T3, I3, exact_limit=30), "exact_limit"),
        (lambda: plan_order("semantic", P3, T3, I3), "needs similarity"),
        (lambda: plan_order("semantic", P3, T3, I3, similarity=[0.1]), "1 entries for 3"),
        (lambda: plan_order("random", P3, T3, I3), "needs rng"),
        (lambda: plan_order("oracle", P3, T3, I3, oracle_index=3), "oracle_index"),
        (lambda: expected_time([0, 0, 1], P3, T3, I3), "permutation"),
        (lambda: tour_time([0, 1], T3, I3), "permutation"),
        (lambda: exact_order(np.full(17, 0.05), np.ones((18, 18)), 1.0), "at most 16"),
    ],
)
def test_bad_inputs_raise(call: object, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        call()  # type: ignore[operator]
