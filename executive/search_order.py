"""In what order: the visiting order of candidate surfaces for each search strategy.

Usage::

    plan = plan_order("errand", probabilities, travel_s, inspect_s, p_detect=0.9)
    plan.order                  # candidate indices, first visit first
    expected_time(plan.order, probabilities, travel_s, inspect_s, p_detect=0.9)

``probabilities[i]`` is P(target on candidate i) (they may sum to less than 1: the rest is
elsewhere); ``travel_s`` is an (n+1) x (n+1) matrix of travel times with row and column 0 the
robot's start and row/column i+1 candidate i; ``inspect_s`` is a time per candidate (or one for
all). A visit to i finds the target with probability ``probabilities[i] * p_detect``. For an
order (o_1 .. o_n), the expected time to first sight (or to the end of the tour) is

    E[T] = sum_k (1 - p_detect * sum_{j<k} p_{o_j}) * (travel(o_{k-1}, o_k) + inspect(o_k))

The weight of the k-th leg depends only on the *set* visited before it, so the minimum over
orders is a shortest path over (visited set, last) states: an exact bitmask DP in
O(2^n n^2), used up to ``exact_limit`` candidates (12 by default, a few milliseconds). Above it,
``errand`` starts from the ratio rule (next, the candidate with the largest p / (travel +
inspect), optimal for travel-free search) and from nearest neighbour, improves each by
best-improvement 2-opt and or-opt moves on E[T], and keeps the better.

Strategies: ``errand`` (the above), ``semantic`` (the 2018 paper: by descending similarity,
ties by probability), ``nearest`` (greedy nearest neighbour), ``tsp`` (shortest open tour from
the start: exact DP up to ``exact_limit``, else nearest neighbour + 2-opt/or-opt), ``random``
(a permutation from the given Generator) and ``oracle`` (the true candidate first, then the
errand order; a baseline only, never for the executive's own decisions).
"""

from __future__ import annotations

import difflib
from collections.abc import Sequence
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

STRATEGIES = ("errand", "semantic", "nearest", "tsp", "random", "oracle")
EXACT_LIMIT = 12
MAX_EXACT_LIMIT = 16  # 2^16 x 16 DP states is the most that stays well under a second
_PROBABILITY_SLACK = 1e-6
_MAX_LOCAL_SEARCH_ROUNDS = 1000

Vector = Sequence[float] | np.ndarray
Matrix = Sequence[Sequence[float]] | np.ndarray
Times = float | Sequence[float] | np.ndarray


class SearchOrder(NamedTuple):
    strategy: str
    order: tuple[int, ...]  # candidate indices, first visit first
    expected_time_s: float  # E[T] of the order (the errand objective, whatever the strategy)
    tour_time_s: float  # travel + inspection of the whole tour
    exact: bool  # the order is optimal for the strategy's own objective (errand, tsp)


def plan_order(
    strategy: str,
    probabilities: Vector,
    travel_s: Matrix,
    inspect_s: Times,
    *,
    p_detect: float = 0.9,
    similarity: Sequence[float | None] | np.ndarray | None = None,
    rng: np.random.Generator | None = None,
    oracle_index: int | None = None,
    exact_limit: int = EXACT_LIMIT,
) -> SearchOrder:
    """The visiting order for ``strategy`` (one of ``STRATEGIES``).

    ``similarity`` is needed by ``semantic`` (None entries count as 0, the memory's value for an
    empty surface), ``rng`` by ``random`` and ``oracle_index`` (the candidate truly holding the
    target, or None when none does) by ``oracle``.
    """
    if strategy not in STRATEGIES:
        close = difflib.get_close_matches(str(strategy), STRATEGIES, n=1, cutoff=0.5)
        hint = f"; did you mean {close[0]!r}?" if close else ""
        raise ValueError(f"unknown search strategy {strategy!r}; expected one of {', '.join(STRATEGIES)}{hint}")
    if not 0 <= exact_limit <= MAX_EXACT_LIMIT:
        raise ValueError(f"exact_limit must be in [0, {MAX_EXACT_LIMIT}], got {exact_limit}")
    problem = _Problem.checked(probabilities, travel_s, inspect_s, p_detect)
    n = problem.n
    exact = False
    if strategy == "errand":
        order, exact = _errand(problem, exact_limit)
    elif strategy == "semantic":
        if similarity is None:
            raise ValueError("strategy 'semantic' needs similarity (one cosine per candidate)")
        if len(similarity) != n:
            raise ValueError(f"similarity has {len(similarity)} entries for {n} candidates")
        sims = [0.0 if s is None else float(s) for s in similarity]
        if not all(np.isfinite(sims)):
            raise ValueError(f"similarity must be finite, got {sims}")
        order = sorted(range(n), key=lambda i: (-sims[i], -problem.found[i], i))
    elif strategy == "nearest":
        order = _nearest(problem)
    elif strategy == "tsp":
        tour_problem = problem.without_probabilities()
        if n <= exact_limit:
            order, exact = _subset_dp(tour_problem), True
        else:
            order = _improve(tour_problem, _nearest(tour_problem))
    elif strategy == "random":
        if rng is None:
            raise ValueError("strategy 'random' needs rng (a numpy.random.Generator)")
        order = [int(i) for i in rng.permutation(n)]
    else:  # oracle
        if oracle_index is None:
            order, exact = _errand(problem, exact_limit)
        else:
            if not 0 <= oracle_index < n:
                raise ValueError(f"oracle_index {oracle_index} is not a candidate index in [0, {n})")
            rest = [i for i in range(n) if i != oracle_index]
            sub_order, _ = _errand(problem.continued_after(oracle_index, rest), exact_limit)
            order = [oracle_index, *(rest[k] for k in sub_order)]
    return SearchOrder(strategy, tuple(order), problem.expected_time(order), problem.tour_time(order), exact)


def expected_time(
    order: Sequence[int],
    probabilities: Vector,
    travel_s: Matrix,
    inspect_s: Times,
    *,
    p_detect: float = 0.9,
) -> float:
    """E[time to first sight, or to the end of the tour] for visiting ``order`` (a permutation)."""
    problem = _Problem.checked(probabilities, travel_s, inspect_s, p_detect)
    return problem.expected_time(_checked_order(order, problem.n))


def tour_time(
    order: Sequence[int],
    travel_s: Matrix,
    inspect_s: Times,
) -> float:
    """Travel plus inspection time of the whole tour."""
    travel = np.asarray(travel_s, dtype=float)
    if travel.ndim != 2 or travel.shape[0] < 1:
        raise ValueError(f"travel_s must be an (n+1, n+1) matrix, got shape {travel.shape}")
    problem = _Problem.checked(np.zeros(travel.shape[0] - 1), travel, inspect_s, 1.0)
    return problem.tour_time(_checked_order(order, problem.n))


def exact_order(probabilities: Vector, travel_s: Matrix, inspect_s: Times, *, p_detect: float = 0.9) -> tuple[int, ...]:
    """The E[T]-optimal order by the subset DP (any n up to ``MAX_EXACT_LIMIT``)."""
    problem = _Problem.checked(probabilities, travel_s, inspect_s, p_detect)
    if problem.n > MAX_EXACT_LIMIT:
        raise ValueError(f"exact_order handles at most {MAX_EXACT_LIMIT} candidates, got {problem.n}")
    return tuple(_subset_dp(problem))


def ratio_order(probabilities: Vector, travel_s: Matrix, inspect_s: Times, *, p_detect: float = 0.9) -> tuple[int, ...]:
    """Greedy: next the candidate with the largest p / (travel + inspect) from where the robot is."""
    return tuple(_ratio_greedy(_Problem.checked(probabilities, travel_s, inspect_s, p_detect)))


def heuristic_order(probabilities: Vector, travel_s: Matrix, inspect_s: Times, *, p_detect: float = 0.9) -> tuple[int, ...]:
    """The errand heuristic used above ``exact_limit``, at any n."""
    return tuple(_errand(_Problem.checked(probabilities, travel_s, inspect_s, p_detect), exact_limit=0)[0])


# ---------------------------------------------------------------------------------- internals


@dataclass(frozen=True, slots=True, eq=False)
class _Problem:
    found: np.ndarray  # (n,) P(found at the visit) = p_i * p_detect
    travel: np.ndarray  # (n+1, n+1), index 0 the start
    inspect: np.ndarray  # (n,)
    start_weight: float = 1.0  # P(not found yet) at the start

    @property
    def n(self) -> int:
        return int(self.found.shape[0])

    @classmethod
    def checked(cls, probabilities: Vector, travel_s: Matrix, inspect_s: Times, p_detect: float) -> _Problem:
        p = np.asarray(probabilities, dtype=float)
        if p.ndim != 1:
            raise ValueError(f"probabilities must be a 1-D sequence, got shape {p.shape}")
        if not np.all(np.isfinite(p)) or np.any(p < 0.0):
            raise ValueError(f"probabilities must be finite and >= 0, got {p.tolist()}")
        if p.sum() > 1.0 + _PROBABILITY_SLACK:
            raise ValueError(f"probabilities sum to {p.sum():.6g} > 1; pass P(on candidate i), "
                             "leaving the rest for elsewhere")
        if not 0.0 < p_detect <= 1.0:
            raise ValueError(f"p_detect must be in (0, 1], got {p_detect}")
        n = p.shape[0]
        travel = np.asarray(travel_s, dtype=float)
        if travel.shape != (n + 1, n + 1):
            raise ValueError(f"travel_s must be ({n + 1}, {n + 1}) for {n} candidates (row/column 0 the start), "
                             f"got shape {travel.shape}")
        if not np.all(np.isfinite(travel)) or np.any(travel < 0.0):
            raise ValueError("travel_s must be finite and >= 0 (an unreachable candidate should be dropped, "
                             "not given an infinite time)")
        inspect = np.asarray(inspect_s, dtype=float)
        if inspect.ndim == 0:
            inspect = np.full(n, float(inspect))
        if inspect.shape != (n,):
            raise ValueError(f"inspect_s must be one number or {n} numbers, got shape {inspect.shape}")
        if not np.all(np.isfinite(inspect)) or np.any(inspect < 0.0):
            raise ValueError(f"inspect_s must be finite and >= 0, got {inspect.tolist()}")
        return cls(p * p_detect, travel, inspect)

    def without_probabilities(self) -> _Problem:
        return _Problem(np.zeros(self.n), self.travel, self.inspect)

    def continued_after(self, first: int, rest: list[int]) -> _Problem:
        """The problem of visiting ``rest`` starting at candidate ``first``, already visited."""
        nodes = [first + 1, *(i + 1 for i in rest)]
        return _Problem(self.found[rest], self.travel[np.ix_(nodes, nodes)], self.inspect[rest],
                        self.start_weight - float(self.found[first]))

    def legs(self, orders: np.ndarray) -> np.ndarray:
        """(m, n) time of each leg (travel then inspect) of each order in ``orders`` (m, n)."""
        previous = np.concatenate([np.zeros((orders.shape[0], 1), dtype=int), orders[:, :-1] + 1], axis=1)
        return self.travel[previous, orders + 1] + self.inspect[orders]

    def expected_times(self, orders: np.ndarray) -> np.ndarray:
        found = self.found[orders]
        not_found_before = np.clip(self.start_weight - (np.cumsum(found, axis=1) - found), 0.0, None)
        return (not_found_before * self.legs(orders)).sum(axis=1)

    def expected_time(self, order: Sequence[int]) -> float:
        if not len(order):
            return 0.0
        return float(self.expected_times(np.asarray([order], dtype=int))[0])

    def tour_time(self, order: Sequence[int]) -> float:
        if not len(order):
            return 0.0
        return float(self.legs(np.asarray([order], dtype=int)).sum())


def _checked_order(order: Sequence[int], n: int) -> list[int]:
    items = [int(i) for i in order]
    if sorted(items) != list(range(n)):
        raise ValueError(f"order must be a permutation of range({n}), got {items}")
    return items


def _errand(problem: _Problem, exact_limit: int) -> tuple[list[int], bool]:
    if problem.n <= exact_limit:
        return _subset_dp(problem), True
    starts = [_ratio_greedy(problem), _nearest(problem)]
    moves = _neighbourhood(problem.n)
    improved = [_improve(problem, start, moves) for start in starts]
    return min(improved, key=problem.expected_time), False


def _subset_dp(problem: _Problem) -> list[int]:
    """The E[T]-optimal order: best[set, last] over subsets in order of size."""
    n = problem.n
    if n == 0:
        return []
    size = 1 << n
    masks = np.arange(size)
    members = ((masks[:, None] >> np.arange(n)) & 1).astype(bool)  # (size, n)
    not_found = np.clip(problem.start_weight - members @ problem.found, 0.0, None)
    leg = problem.travel[1:, 1:] + problem.inspect[None, :]  # leg[last, next]
    best = np.full((size, n), np.inf)
    parent = np.full((size, n), -1, dtype=np.int8)
    singles = 1 << np.arange(n)
    best[singles, np.arange(n)] = problem.start_weight * (problem.travel[0, 1:] + problem.inspect)
    count = members.sum(axis=1)
    for k in range(2, n + 1):
        layer = masks[count == k]
        for nxt in range(n):
            sets = layer[members[layer, nxt]]
            before = sets ^ (1 << nxt)
            # best[before, nxt] is inf (nxt is not in before), so nxt never follows itself.
            totals = best[before] + not_found[before, None] * leg[None, :, nxt]
            last = np.argmin(totals, axis=1)
            best[sets, nxt] = totals[np.arange(len(sets)), last]
            parent[sets, nxt] = last
    mask, last = size - 1, int(np.argmin(best[size - 1]))
    order = []
    while last >= 0:
        order.append(last)
        mask, last = mask ^ (1 << last), int(parent[mask, last])
    return order[::-1]


def _nearest(problem: _Problem) -> list[int]:
    left, here, order = set(range(problem.n)), 0, []
    while left:
        nxt = min(left, key=lambda i: (problem.travel[here, i + 1], i))
        order.append(nxt)
        left.discard(nxt)
        here = nxt + 1
    return order


def _ratio_greedy(problem: _Problem) -> list[int]:
    left, here, order = set(range(problem.n)), 0, []
    while left:
        def key(i: int) -> tuple[float, float, int]:
            cost = problem.travel[here, i + 1] + problem.inspect[i]
            if cost > 0.0:
                ratio = float(problem.found[i]) / cost
            else:  # a free look: take it first if it can find anything
                ratio = np.inf if problem.found[i] > 0.0 else 0.0
            return (-ratio, float(cost), i)
        nxt = min(left, key=key)
        order.append(nxt)
        left.discard(nxt)
        here = nxt + 1
    return order


def _neighbourhood(n: int) -> np.ndarray:
    """Position permutations of every 2-opt reversal and or-opt move (segments of 1-3), (m, n)."""
    moves = []
    positions = list(range(n))
    for i in range(n - 1):
        for j in range(i + 1, n):
            moves.append(positions[:i] + positions[i : j + 1][::-1] + positions[j + 1 :])
    for length in (1, 2, 3):
        for i in range(n - length + 1):
            segment = positions[i : i + length]
            rest = positions[:i] + positions[i + length :]
            for at in range(len(rest) + 1):
                if at != i:
                    moves.append(rest[:at] + segment + rest[at:])
    if not moves:
        return np.zeros((0, n), dtype=int)
    return np.unique(np.asarray(moves, dtype=int), axis=0)


def _improve(problem: _Problem, order: list[int], moves: np.ndarray | None = None) -> list[int]:
    """Best-improvement local search over 2-opt and or-opt moves on E[T]."""
    if problem.n < 2:
        return order
    if moves is None:
        moves = _neighbourhood(problem.n)
    current = np.asarray(order, dtype=int)
    value = problem.expected_time(order)
    for _ in range(_MAX_LOCAL_SEARCH_ROUNDS):
        candidates = current[moves]
        values = problem.expected_times(candidates)
        k = int(np.argmin(values))
        if values[k] >= value - 1e-9 * max(1.0, value):
            break
        current, value = candidates[k], float(values[k])
    return [int(i) for i in current]
