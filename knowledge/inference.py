"""Location and need inference over the ontology (plain data in, plain data out).

The thesis' Algorithm 5 lets objects vote for the locations they are typically in. Here the votes
are weighted (``typicallyIn`` counts more than ``sometimesIn``, an object's own statements more
than those it inherits from its categories) and turned into a smoothed probability distribution
over every room type, so that nothing is impossible and a search can still rank the rest.

    room_distribution(onto, [("glass", 1.0)])      -> {"kitchen": 0.42, "dining_room": 0.33, ...}
    objects_for_needs(onto, [("thirst", 1.0)], sim) -> [("water_bottle", 1.0), ...]
    room_label(onto, groundings)                   -> RoomLabel("bedroom", 0.82, ...)
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Sequence

from executive.messages import Grounding, RoomLabel
from knowledge.ontology import Ontology

TYPICAL_WEIGHT = 1.0  # typicallyIn / typicallyOn / fulfills
OCCASIONAL_WEIGHT = 0.35  # sometimesIn / sometimesOn
CATEGORY_FACTOR = 0.5  # each step up the category hierarchy halves a vote
SMOOTHING = 0.1  # share of probability spread evenly over all types (nothing is impossible)

NEED_DIRECT = 1.0
NEED_PARTLY = 0.55
NEED_CATEGORY = 0.8
NEED_CATEGORY_PARTLY = 0.45

FURNITURE_EVIDENCE = 2.0  # a bed says "bedroom" more than a mug says "kitchen"
ROOM_PRIOR_MASS = 0.5  # pseudo-evidence spread evenly over rooms before any votes
LABEL_MIN_PROBABILITY = 0.4
LABEL_MIN_MARGIN = 0.15
UNKNOWN_LABEL_MIN_SIMILARITY = 0.5

Distribution = dict[str, float]


def _relation_votes(onto: Ontology, name: str, typical: str, occasional: str) -> dict[str, float]:
    """Unnormalised votes of ``name`` and (discounted) of its categories over targets."""
    votes: dict[str, float] = {}
    chain = [(name, 1.0)] + [
        (category, CATEGORY_FACTOR ** (depth + 1)) for depth, category in enumerate(onto.ancestors.get(name, ()))
    ]
    for cls_name, factor in chain:
        cls = onto.classes[cls_name]
        for target in getattr(cls, typical):
            votes[target] = votes.get(target, 0.0) + factor * TYPICAL_WEIGHT
        for target in getattr(cls, occasional):
            votes[target] = votes.get(target, 0.0) + factor * OCCASIONAL_WEIGHT
    return votes


def _normalised(votes: dict[str, float]) -> dict[str, float]:
    total = sum(votes.values())
    return {k: v / total for k, v in votes.items()} if total > 0 else {}


def room_votes(onto: Ontology, name: str) -> dict[str, float]:
    """Normalised evidence (sums to 1, or empty when the class says nothing) over room types."""
    cls = onto.classes[name]
    if cls.kind == "room":
        return {name: 1.0}
    if cls.kind == "need":
        return _mixture(
            [(room_votes(onto, obj), score) for obj, score in objects_for_needs(onto, [(name, 1.0)])[:8]]
        )
    own = _normalised(_relation_votes(onto, name, "typically_in", "sometimes_in"))
    if cls.kind == "category":
        members = onto.members(name)
        member_votes = _mixture([(room_votes(onto, m), 1.0) for m in members])
        if own and member_votes:
            return _mixture([(own, 1.0), (member_votes, 1.0)])
        return own or member_votes
    return own


def furniture_votes(onto: Ontology, name: str) -> dict[str, float]:
    cls = onto.classes[name]
    if cls.kind == "furniture":
        return {name: 1.0}
    if cls.kind == "room":
        return _normalised(
            {f: 1.0 for f in onto.furniture if name in onto.classes[f].typically_in}
            | {f: OCCASIONAL_WEIGHT for f in onto.furniture if name in onto.classes[f].sometimes_in}
        )
    if cls.kind == "need":
        return _mixture(
            [(furniture_votes(onto, obj), score) for obj, score in objects_for_needs(onto, [(name, 1.0)])[:8]]
        )
    own = _normalised(_relation_votes(onto, name, "typically_on", "sometimes_on"))
    if cls.kind == "category":
        member_votes = _mixture([(furniture_votes(onto, m), 1.0) for m in onto.members(name)])
        if own and member_votes:
            return _mixture([(own, 1.0), (member_votes, 1.0)])
        return own or member_votes
    return own


def _mixture(parts: Sequence[tuple[dict[str, float], float]]) -> dict[str, float]:
    total = sum(w for d, w in parts if d)
    if total <= 0:
        return {}
    out: dict[str, float] = {}
    for dist, weight in parts:
        for key, value in dist.items():
            out[key] = out.get(key, 0.0) + value * weight / total
    return out


def _smoothed(votes: dict[str, float], support: Sequence[str]) -> Distribution:
    if not votes:
        return {k: 1.0 / len(support) for k in support}
    floor = SMOOTHING / len(support)
    return {k: (1.0 - SMOOTHING) * votes.get(k, 0.0) + floor for k in support}


def room_distribution(onto: Ontology, classes: Iterable[tuple[str, float]]) -> Distribution:
    """P(room type | thing) over all room types, summing to 1; ``classes`` weighted by similarity."""
    return _smoothed(_mixture([(room_votes(onto, n), w) for n, w in classes]), onto.rooms)


def furniture_distribution(onto: Ontology, classes: Iterable[tuple[str, float]]) -> Distribution:
    """P(furniture type | thing) over all furniture types, summing to 1."""
    return _smoothed(_mixture([(furniture_votes(onto, n), w) for n, w in classes]), onto.furniture)


def need_strength(onto: Ontology, obj: str, need: str) -> float:
    """How well object class ``obj`` fulfils ``need`` (0 when it does not)."""
    cls = onto.classes[obj]
    best = 0.0
    if need in cls.fulfills:
        best = NEED_DIRECT
    elif need in cls.partly_fulfills:
        best = NEED_PARTLY
    for depth, category in enumerate(onto.ancestors.get(obj, ())):
        discount = 1.0 if depth == 0 else CATEGORY_FACTOR
        parent = onto.classes[category]
        if need in parent.fulfills:
            best = max(best, NEED_CATEGORY * discount)
        elif need in parent.partly_fulfills:
            best = max(best, NEED_CATEGORY_PARTLY * discount)
    return best


def objects_for_needs(
    onto: Ontology,
    needs: Iterable[tuple[str, float]],
    similarity: Callable[[str, str], float] | None = None,
) -> list[tuple[str, float]]:
    """Object classes fulfilling the weighted needs, best first, scores in (0, 1].

    Ties between equally strong objects are broken by label similarity to the need (a tenth of
    the score), so "thirst" puts the water bottle before the glass.
    """
    scores: dict[str, float] = {}
    for need, weight in needs:
        for obj in onto.objects:
            strength = need_strength(onto, obj, need)
            if strength <= 0:
                continue
            closeness = max(similarity(need, obj), 0.0) if similarity is not None else 0.5
            score = weight * strength * (0.9 + 0.1 * closeness)
            scores[obj] = max(scores.get(obj, 0.0), score)
    ranked = sorted(scores.items(), key=lambda item: (-item[1], item[0]))
    return [(name, round(min(score, 1.0), 4)) for name, score in ranked if score > 0]


def _entropy_informativeness(dist: dict[str, float], count: int) -> float:
    """1 for a vote on one room, 0 for a vote spread evenly over all of them."""
    if not dist or count < 2:
        return 0.0
    entropy = -sum(p * math.log(p) for p in dist.values() if p > 0)
    return max(0.0, 1.0 - entropy / math.log(count))


def room_label(onto: Ontology, groundings: Iterable[Grounding]) -> RoomLabel:
    """The room type a multiset of seen things points to (Algorithm 5 with calibrated abstention).

    Each thing votes with its room evidence, weighted by how telling it is (entropy) and how sure
    its grounding is; furniture counts double. The label is given only when one room clearly leads;
    otherwise it is "unknown" with a low confidence and the distribution as best guesses.
    """
    rooms = onto.rooms
    scores = {room: 0.0 for room in rooms}
    evidence = 0.0
    for grounding in groundings:
        if grounding.known:
            candidates = [(grounding.ontology_class, grounding.score)]
        else:
            candidates = [(n, s) for n, s in grounding.nearest[:1] if s >= UNKNOWN_LABEL_MIN_SIMILARITY]
        for name, sureness in candidates:
            if name is None or onto.classes[name].kind == "need":
                continue
            votes = room_votes(onto, name)
            weight = _entropy_informativeness(votes, len(rooms)) * sureness
            if onto.classes[name].kind == "furniture":
                weight *= FURNITURE_EVIDENCE
            for room, share in votes.items():
                scores[room] += weight * share
            evidence += weight
    distribution = {room: (scores[room] + ROOM_PRIOR_MASS / len(rooms)) / (evidence + ROOM_PRIOR_MASS) for room in rooms}
    ranked = sorted(distribution.items(), key=lambda item: (-item[1], item[0]))
    ranked_t = tuple((room, round(p, 4)) for room, p in ranked)
    best, p_best = ranked[0]
    p_second = ranked[1][1] if len(ranked) > 1 else 0.0
    if p_best >= LABEL_MIN_PROBABILITY and p_best - p_second >= LABEL_MIN_MARGIN:
        return RoomLabel(label=best, confidence=round(p_best, 4), distribution=ranked_t)
    return RoomLabel(label="unknown", confidence=round(p_best - p_second, 4), distribution=ranked_t)
