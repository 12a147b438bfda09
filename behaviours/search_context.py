"""What the search behaviours share: the evidence per mapped surface and the visiting order.

    evidence = surface_evidence(services, "glass", searched={"furn_3"})
    belief = belief_for(services, "glass", evidence)
    travel = TravelModel(services, evidence)
    order = visiting_order(services, belief, evidence, strategy="errand", travel=travel)   # ids

The evidence comes from the robot's own semantic map and passive-learning memory (never the world
file); priors from the ontology. Travel times come from the planner's cost fields between the
surfaces' view poses (path lengths around walls, ``TravelModel``: one search per surface, once per
search), divided by the base's average speed.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterable

import numpy as np

from executive.messages import Pose2D
from executive.search_belief import CandidateBelief, SearchBelief, SurfaceEvidence, build_belief, priors_from
from executive.search_order import plan_order
from executive.services import Services

BASE_SPEED_MPS = 0.45  # average speed along a path (the follower's cruise speed less turns and stops)
INSPECT_S = 4.0  # look at a surface: aim the head, let the detector confirm
P_DETECT = 0.9  # chance the camera confirms the target when it is on the inspected surface
# Furniture whose top is out of the camera's and the arm's range holds nothing to search.
MIN_TOP_M, MAX_TOP_M = 0.25, 1.6


def target_class(services: Services, target: str) -> str:
    """The ontology class of the target as said ("coke" -> "cola"), or the term itself (open vocabulary)."""
    if services.knowledge is None:
        return target
    grounding = services.knowledge.resolve(target, kinds=("object", "category"))
    return grounding.ontology_class or target


def surface_evidence(services: Services, target: str, *, searched: Iterable[str] = (),
                     views_baseline: dict[str, int] | None = None) -> list[SurfaceEvidence]:
    """One ``SurfaceEvidence`` per mapped surface in reach; ``views`` counts only views since
    ``views_baseline`` (the memory's counts when the search began)."""
    smap, memory = services.semantic_map, services.memory
    done = set(searched)
    out = []
    for furniture in smap.furniture:
        if not MIN_TOP_M <= furniture.top_z_m <= MAX_TOP_M:
            continue
        fid = furniture.id
        weights = memory.label_weights(fid) if memory is not None else {}
        sightings = [s for s in memory.history(fid) if s.label == target] if memory is not None else []
        similarity = memory.similarity(fid, target) if memory is not None and weights else None
        room = smap.room(furniture.room).label if furniture.room else None
        x, y, _ = furniture.pose
        out.append(SurfaceEvidence(
            furniture_id=fid, furniture_class=furniture.label, room_class=room if room != "unknown" else None,
            xy_m=(x, y), target_weight=float(weights.get(target, 0.0)),
            views=max(0, memory.views(fid) - (views_baseline or {}).get(fid, 0)) if memory is not None else 0,
            last_seen_target_s=max((s.stamp_s for s in sightings), default=None),
            similarity=None if similarity is None else max(-1.0, min(1.0, float(similarity))),
            searched=fid in done,
        ))
    return out


def evidence_for_any(services: Services, targets: list[tuple[str, float]], *,
                     views_baseline: dict[str, int] | None = None,
                     searched: Iterable[str] = ()) -> list[list[SurfaceEvidence]]:
    """``surface_evidence`` for each of ``targets`` ((class, weight), a need's objects), in order."""
    done = list(searched)
    return [surface_evidence(services, cls, searched=done, views_baseline=views_baseline) for cls, _ in targets]


def merge_evidence(per_target: list[list[SurfaceEvidence]]) -> list[SurfaceEvidence]:
    """One evidence per surface for several targets: the strongest similarity (for the
    ``semantic`` order); ids and ``searched`` flags are the same for every target."""
    if len(per_target) == 1:
        return per_target[0]
    merged = []
    for k, first in enumerate(per_target[0]):
        sims = [ev[k].similarity for ev in per_target if ev[k].similarity is not None]
        merged.append(dataclasses.replace(first, similarity=max(sims) if sims else None))
    return merged


def belief_for_any(services: Services, targets: list[tuple[str, float]],
                   per_target: list[list[SurfaceEvidence]]) -> SearchBelief:
    """The belief that *some* target is on each surface, for a need any of several objects fulfil:
    each target's belief weighted by how well it fulfils the need (``targets``: (class, weight);
    ``per_target``: their evidence, from ``evidence_for_any``)."""
    beliefs = [belief_for(services, cls, evidence) for (cls, _), evidence in zip(targets, per_target)]
    if len(beliefs) == 1:
        return beliefs[0]
    weights = [w for _, w in targets]
    total_w = sum(weights)
    candidates = []
    for e in per_target[0]:
        fid = e.furniture_id
        parts = [(w * b.candidate(fid).probability, b.candidate(fid)) for w, b in zip(weights, beliefs)]
        best = max(parts, key=lambda part: part[0])[1]
        candidates.append(CandidateBelief(fid, best.terms, sum(p for p, _ in parts) / total_w,
                                          best.furniture_class, best.room_class))
    candidates.sort(key=lambda c: (-c.probability, c.furniture_id))
    elsewhere = sum(w * b.p_elsewhere for w, b in zip(weights, beliefs)) / total_w
    return SearchBelief("/".join(cls for cls, _ in targets), tuple(candidates), elsewhere,
                        beliefs[0].now_s, beliefs[0].model)


def belief_for(services: Services, target: str, evidence: list[SurfaceEvidence]) -> SearchBelief:
    if services.knowledge is not None:
        furniture_prior, room_prior = priors_from(services.knowledge, target)
    else:
        furniture_prior, room_prior = {}, {}
    return build_belief(target, evidence, furniture_prior=furniture_prior, room_prior=room_prior,
                        now_s=services.clock.now_s, p_detect=P_DETECT)


class TravelModel:
    """Travel times between the candidate surfaces' view poses, from the planner's cost fields
    (around walls, one search per surface, computed once per search and cached here)."""

    def __init__(self, services: Services, evidence: list[SurfaceEvidence]) -> None:
        self._services = services
        start = services.base.pose()
        self.view: dict[str, Pose2D | None] = {}
        for e in evidence:
            self.view[e.furniture_id] = services.goal_poses.pose_beside(services.places.find(e.furniture_id), start)
        self._rows: dict[str, dict[str, float]] = {}

    def _row(self, fid: str) -> dict[str, float]:
        if fid not in self._rows:
            origin = self.view[fid]
            ids = [k for k, v in self.view.items() if v is not None]
            costs = (self._services.planner.travel_costs(origin, [self.view[k] for k in ids])
                     if origin is not None else [math.inf] * len(ids))
            self._rows[fid] = dict(zip(ids, costs))
        return self._rows[fid]

    def matrix(self, ids: list[str], start: Pose2D) -> np.ndarray:
        """(n+1)x(n+1) seconds; row/column 0 is ``start``. Unreachable legs get ``UNREACHABLE_S``."""
        n = len(ids)
        travel = np.zeros((n + 1, n + 1))
        goals = [self.view[i] for i in ids]
        known = [g for g in goals if g is not None]
        from_start = iter(self._services.planner.travel_costs(start, known)) if known else iter(())
        for j, goal in enumerate(goals, start=1):
            cost = next(from_start) if goal is not None else math.inf
            travel[0, j] = travel[j, 0] = _seconds(cost)
        for a, fa in enumerate(ids, start=1):
            row = self._row(fa)
            for b, fb in enumerate(ids, start=1):
                if a != b:
                    travel[a, b] = _seconds(row.get(fb, math.inf))
        return travel


UNREACHABLE_S = 1e4  # a surface with no view pose or path: visited last, if ever


def _seconds(cost_m: float) -> float:
    return cost_m / BASE_SPEED_MPS if math.isfinite(cost_m) else UNREACHABLE_S


def visiting_order(services: Services, belief: SearchBelief, evidence: list[SurfaceEvidence], *,
                   strategy: str, travel: TravelModel, seed: int = 0,
                   oracle_support: str | None = None) -> list[str]:
    """The furniture ids not yet searched, in the order ``strategy`` visits them."""
    todo = [e for e in evidence if not e.searched]
    if not todo:
        return []
    # Conditioned on the target being on one of them: the "elsewhere" mass would otherwise weigh
    # the whole tour's length into the order and pull it towards the shortest tour.
    probabilities = np.asarray(belief.probabilities([e.furniture_id for e in todo]), dtype=float)
    total = float(probabilities.sum())
    probabilities = probabilities / total if total > 0 else np.full(len(todo), 1.0 / len(todo))
    probabilities = np.minimum(probabilities, 1.0 - 1e-9).tolist()
    ids = [e.furniture_id for e in todo]
    times = travel.matrix(ids, services.base.pose())
    oracle_index = ids.index(oracle_support) if oracle_support in ids else None
    order = plan_order(strategy, probabilities, times, [INSPECT_S] * len(todo), p_detect=P_DETECT,
                       similarity=[e.similarity for e in todo], rng=np.random.default_rng(seed),
                       oracle_index=oracle_index)
    return [ids[i] for i in order.order]
