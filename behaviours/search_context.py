"""What the search behaviours share: the evidence per mapped surface and the visiting order.

    evidence = surface_evidence(services, "glass", searched={"furn_3"})
    belief = belief_for(services, "glass", evidence)
    order = visiting_order(services, belief, evidence, strategy="errand")   # furniture ids

The evidence comes from the robot's own semantic map and passive-learning memory (never the world
file); priors from the ontology. Travel times use the planner's real path length from the robot to
each surface and, between surfaces, the straight-line distance times ``DETOUR`` (planning every
pair costs about 20 ms each on a large house; the order is re-planned after every inspection, so
the first leg, the one that is driven next, is always a planned one).
"""

from __future__ import annotations

import math
from collections.abc import Iterable

import numpy as np

from executive.messages import Pose2D
from executive.search_belief import SearchBelief, SurfaceEvidence, build_belief, priors_from
from executive.search_order import plan_order
from executive.services import Services

BASE_SPEED_MPS = 0.45  # average speed along a path (the follower's cruise speed less turns and stops)
INSPECT_S = 4.0  # look at a surface: aim the head, let the detector confirm
DETOUR = 1.3  # path length / straight-line distance between surfaces, typical of a house
P_DETECT = 0.9  # chance the camera confirms the target when it is on the inspected surface
# Furniture whose top is out of the camera's and the arm's range holds nothing to search.
MIN_TOP_M, MAX_TOP_M = 0.25, 1.6


def target_class(services: Services, target: str) -> str:
    """The ontology class of the target as said ("coke" -> "cola"), or the term itself (open vocabulary)."""
    if services.knowledge is None:
        return target
    grounding = services.knowledge.resolve(target, kinds=("object", "category"))
    return grounding.ontology_class or target


def surface_evidence(services: Services, target: str, *, searched: Iterable[str] = ()) -> list[SurfaceEvidence]:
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
            views=memory.views(fid) if memory is not None else 0,
            last_seen_target_s=max((s.stamp_s for s in sightings), default=None),
            similarity=None if similarity is None else max(-1.0, min(1.0, float(similarity))),
            searched=fid in done,
        ))
    return out


def belief_for(services: Services, target: str, evidence: list[SurfaceEvidence]) -> SearchBelief:
    if services.knowledge is not None:
        furniture_prior, room_prior = priors_from(services.knowledge, target)
    else:
        furniture_prior, room_prior = {}, {}
    return build_belief(target, evidence, furniture_prior=furniture_prior, room_prior=room_prior,
                        now_s=services.clock.now_s, p_detect=P_DETECT)


def travel_times(services: Services, evidence: list[SurfaceEvidence], start: Pose2D) -> np.ndarray:
    """(n+1)x(n+1) seconds; row/column 0 is the robot. Unreachable surfaces get a large time."""
    n = len(evidence)
    points = [(start.x_m, start.y_m), *(e.xy_m for e in evidence)]
    travel = np.zeros((n + 1, n + 1))
    for i in range(n + 1):
        for j in range(i + 1, n + 1):
            d = DETOUR * math.dist(points[i], points[j]) / BASE_SPEED_MPS
            travel[i, j] = travel[j, i] = d
    for j, e in enumerate(evidence, start=1):
        place = services.places.find(e.furniture_id)
        goal = services.goal_poses.pose_beside(place, start)
        if goal is None:
            travel[0, j] = travel[j, 0] = 1e4  # no pose beside it: visited last, if ever
            continue
        plan = services.planner.plan(start, goal)
        if plan.ok and plan.path is not None:
            travel[0, j] = travel[j, 0] = plan.path.length_m / BASE_SPEED_MPS
        else:
            travel[0, j] = travel[j, 0] = 1e4
    return travel


def visiting_order(services: Services, belief: SearchBelief, evidence: list[SurfaceEvidence], *,
                   strategy: str, seed: int = 0, oracle_support: str | None = None) -> list[str]:
    """The furniture ids not yet searched, in the order ``strategy`` visits them."""
    todo = [e for e in evidence if not e.searched]
    if not todo:
        return []
    probabilities = belief.probabilities([e.furniture_id for e in todo])
    travel = travel_times(services, todo, services.base.pose())
    ids = [e.furniture_id for e in todo]
    oracle_index = ids.index(oracle_support) if oracle_support in ids else None
    order = plan_order(strategy, probabilities, travel, [INSPECT_S] * len(todo), p_detect=P_DETECT,
                       similarity=[e.similarity for e in todo], rng=np.random.default_rng(seed),
                       oracle_index=oracle_index)
    return [ids[i] for i in order.order]
