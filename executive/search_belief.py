"""Where could it be: a belief over the mapped surfaces, and elsewhere, for one search target.

Usage::

    furniture_prior, room_prior = priors_from(knowledge, "glass")
    belief = build_belief("glass", evidence, furniture_prior=furniture_prior,
                          room_prior=room_prior, now_s=clock.now_s)
    belief = bayes_update(belief, "furn_2")        # furn_2 inspected, no glass on it
    print(explain_table(belief))                    # errand run --explain

The model is a product of experts (a log-linear score) per surface ``i``::

    w_i = F_i * R_i * S_i * M_i * D_i

    F_i = max(P(furniture_class_i | target), prior_floor) ** furniture_weight
    R_i = max(P(room_class_i | target), prior_floor) ** room_weight     (1/|rooms| if unmapped)
    S_i = exp(similarity_gain * (s_i - similarity_neutral))            (1 if nothing seen on it)
    M_i = max(miss_floor, (1 - passive_detect) ** views_i)
          + sighting_gain * (1 - exp(-target_weight_i)) * rho(age_i)
    rho(a) = recency_floor + (1 - recency_floor) * 2 ** (-a / recency_half_life_s)
    D_i = 1 - p_detect if the surface was searched this mission, else 1

    p_elsewhere before searching = elsewhere_unviewed * (1 - c) + elsewhere_viewed * c
    p_i before searching         = (1 - p_elsewhere) * w_i' / sum_j w_j'   (w' = w without D)

where ``c`` is the share of the house seen so far; searched surfaces then take the search-theory
update (see ``bayes_update``), which moves their lost mass to every other hypothesis.

Why this shape:
- The two ontology priors are not independent (a counter implies a kitchen), so multiplying
  them would count the same knowledge twice; weights below 1/2 make their product a tempered
  geometric opinion pool. Priors are per-surface propensities, not shared among surfaces of one
  class: the search ends at the first instance of a class, and a house holds several glasses.
- The similarity is the 2018 paper's cosine, sharpened: MiniLM cosines of unrelated household
  labels sit near 0.3, related ones near 0.5, near-synonyms near 0.7, so a gain of 16 around a
  neutral 0.35 makes a related surface about 10x and an unrelated one about 0.5x a surface on
  which nothing was seen. What a surface holds says more about a thing put there than the
  ontology's typical places do (a tool table in an office, a toy table in the living room).
  The gain and the prior weights (0.3) were chosen on seed_apartment's 30 category-table objects
  (``bench/bench_search.py``): 29 of 30 ranked their table first, against 26 with the first
  guess (8 and 0.5).
- The memory is a likelihood ratio. A passive view that did not show the target is weak
  negative evidence (a glance detects it with probability ``passive_detect``), floored because
  things are put down after one looked. A sighting adds a term that saturates with the
  accumulated confidence and fades with age towards ``recency_floor`` (things go back to their
  places); ``sighting_gain`` is set so that one fresh sighting at confidence 0.8 (about 55x)
  outweighs the largest spread of the tempered priors (about 45x), so a seen target ranks first.
- A fixed share is kept for "not on any mapped surface" (inside a cupboard, on the floor, on a
  surface the map missed); it shrinks as more of the house has been seen.

The memory's own misses (``target_weight`` decayed by ``SurfaceMemory.miss_decay``) and this
mission's inspection (``searched``) may both reflect one look; that is deliberate: an inspection
from beside the surface is a far stronger test than a passing view.
"""

from __future__ import annotations

import difflib
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, fields

from executive.protocols import Knowledge

TERM_NAMES = ("furniture_prior", "room_prior", "similarity", "memory", "search")


@dataclass(frozen=True, slots=True)
class SurfaceEvidence:
    """What is known about one mapped furniture surface, for one target."""

    furniture_id: str
    furniture_class: str  # an ontology furniture type, e.g. "table"
    room_class: str | None  # the mapped room's label; None when the surface is in no mapped room
    xy_m: tuple[float, float]
    target_weight: float = 0.0  # the memory's weight of the target label: sum of confidences, decayed by misses
    views: int = 0  # times the surface was in view
    last_seen_target_s: float | None = None  # sim time of the latest sighting of the target on it
    similarity: float | None = None  # cosine(target, surface's semantic vector); None when nothing was seen
    searched: bool = False  # inspected without success during this mission

    def __post_init__(self) -> None:
        where = f"surface {self.furniture_id!r}"
        if not self.furniture_id:
            raise ValueError("SurfaceEvidence.furniture_id must be a non-empty string")
        if not self.furniture_class:
            raise ValueError(f"{where}: furniture_class must be a non-empty string")
        if len(self.xy_m) != 2 or not all(math.isfinite(v) for v in self.xy_m):
            raise ValueError(f"{where}: xy_m must be two finite numbers, got {self.xy_m!r}")
        if not (math.isfinite(self.target_weight) and self.target_weight >= 0.0):
            raise ValueError(f"{where}: target_weight must be finite and >= 0, got {self.target_weight}")
        if self.views < 0:
            raise ValueError(f"{where}: views must be >= 0, got {self.views}")
        if self.last_seen_target_s is not None and not math.isfinite(self.last_seen_target_s):
            raise ValueError(f"{where}: last_seen_target_s must be finite or None, got {self.last_seen_target_s}")
        if self.similarity is not None and not (-1.0 - 1e-6 <= self.similarity <= 1.0 + 1e-6):
            raise ValueError(f"{where}: similarity is a cosine in [-1, 1], got {self.similarity}")


@dataclass(frozen=True, slots=True)
class BeliefModel:
    """The constants of the model in the module docstring; the defaults are argued there."""

    furniture_weight: float = 0.3
    room_weight: float = 0.3
    prior_floor: float = 1e-4
    similarity_gain: float = 16.0
    similarity_neutral: float = 0.35
    sighting_gain: float = 100.0
    passive_detect: float = 0.25
    miss_floor: float = 0.1
    recency_half_life_s: float = 1800.0
    recency_floor: float = 0.2
    elsewhere_unviewed: float = 0.3
    elsewhere_viewed: float = 0.05

    def __post_init__(self) -> None:
        for f in fields(self):
            value = getattr(self, f.name)
            if not math.isfinite(value) or value < 0.0:
                raise ValueError(f"BeliefModel.{f.name} must be finite and >= 0, got {value}")
        for name in ("prior_floor", "passive_detect", "miss_floor", "recency_floor"):
            if getattr(self, name) > 1.0:
                raise ValueError(f"BeliefModel.{name} must be in [0, 1], got {getattr(self, name)}")
        for name in ("elsewhere_unviewed", "elsewhere_viewed"):
            if not 0.0 < getattr(self, name) < 1.0:
                raise ValueError(f"BeliefModel.{name} must be in (0, 1), got {getattr(self, name)}")
        if self.recency_half_life_s <= 0.0:
            raise ValueError(f"BeliefModel.recency_half_life_s must be > 0, got {self.recency_half_life_s}")

    def to_json(self) -> dict[str, float]:
        return {f.name: getattr(self, f.name) for f in fields(self)}


@dataclass(frozen=True, slots=True)
class CandidateBelief:
    """One surface: the factors of its score (``TERM_NAMES``) and its probability of holding the target."""

    furniture_id: str
    terms: dict[str, float]
    probability: float
    furniture_class: str = ""
    room_class: str | None = None

    def to_json(self) -> dict[str, object]:
        return {
            "id": self.furniture_id,
            "class": self.furniture_class,
            "room": self.room_class,
            "terms": {k: round(v, 6) for k, v in self.terms.items()},
            "probability": round(self.probability, 6),
        }


@dataclass(frozen=True, slots=True)
class SearchBelief:
    """Candidates best first, and the mass left for elsewhere; all probabilities sum to 1."""

    target: str
    candidates: tuple[CandidateBelief, ...]
    p_elsewhere: float
    now_s: float
    model: BeliefModel = field(default_factory=BeliefModel)

    def ids(self) -> list[str]:
        return [c.furniture_id for c in self.candidates]

    def candidate(self, furniture_id: str) -> CandidateBelief:
        for candidate in self.candidates:
            if candidate.furniture_id == furniture_id:
                return candidate
        close = difflib.get_close_matches(furniture_id, self.ids(), n=3, cutoff=0.5)
        hint = f"; did you mean {', '.join(repr(c) for c in close)}?" if close else ""
        raise ValueError(f"no candidate {furniture_id!r} in the belief for {self.target!r}{hint}")

    def probabilities(self, furniture_ids: Sequence[str] | None = None) -> list[float]:
        """P(on surface) in the order of ``furniture_ids`` (default: best first)."""
        if furniture_ids is None:
            return [c.probability for c in self.candidates]
        return [self.candidate(fid).probability for fid in furniture_ids]

    def to_json(self) -> dict[str, object]:
        return {
            "target": self.target,
            "now_s": round(self.now_s, 3),
            "p_elsewhere": round(self.p_elsewhere, 6),
            "candidates": [c.to_json() for c in self.candidates],
            "model": self.model.to_json(),
        }


def priors_from(knowledge: Knowledge, target: str) -> tuple[dict[str, float], dict[str, float]]:
    """(P(furniture type | target), P(room type | target)) from the ontology."""
    return dict(knowledge.furniture_distribution(target)), dict(knowledge.room_distribution(target))


def build_belief(
    target: str,
    surfaces: Sequence[SurfaceEvidence],
    *,
    furniture_prior: Mapping[str, float],
    room_prior: Mapping[str, float],
    now_s: float,
    p_detect: float = 0.9,
    viewed_fraction: float | None = None,
    model: BeliefModel | None = None,
) -> SearchBelief:
    """The belief for ``target`` (see the module docstring for the model).

    ``viewed_fraction`` is the share of the house the camera has seen (e.g. known cells of the
    occupancy grid); by default, the share of the given surfaces that were ever in view.
    """
    model = model or BeliefModel()
    _check_p_detect(p_detect)
    if not math.isfinite(now_s):
        raise ValueError(f"now_s must be finite, got {now_s}")
    _check_distribution("furniture_prior", furniture_prior)
    _check_distribution("room_prior", room_prior)
    seen_ids: set[str] = set()
    for index, surface in enumerate(surfaces):
        if not isinstance(surface, SurfaceEvidence):
            raise ValueError(f"surfaces[{index}] must be a SurfaceEvidence, got {type(surface).__name__}")
        if surface.furniture_id in seen_ids:
            raise ValueError(f"surfaces[{index}]: furniture_id {surface.furniture_id!r} appears twice")
        seen_ids.add(surface.furniture_id)
    if viewed_fraction is None:
        viewed_fraction = sum(s.views > 0 for s in surfaces) / len(surfaces) if surfaces else 0.0
    elif not 0.0 <= viewed_fraction <= 1.0:
        raise ValueError(f"viewed_fraction must be in [0, 1], got {viewed_fraction}")

    terms = [_terms(s, furniture_prior, room_prior, now_s, p_detect, model) for s in surfaces]
    elsewhere = model.elsewhere_unviewed * (1.0 - viewed_fraction) + model.elsewhere_viewed * viewed_fraction
    prior_scores = [math.prod(v for k, v in t.items() if k != "search") for t in terms]
    total = sum(prior_scores)
    if total <= 0.0:  # only when prior_floor is 0 and every prior is 0
        prior_scores, total = [1.0] * len(terms), float(len(terms))
    masses = [(1.0 - elsewhere) * score / total * t["search"] for score, t in zip(prior_scores, terms)]
    norm = sum(masses) + elsewhere
    candidates = [
        CandidateBelief(s.furniture_id, t, mass / norm, s.furniture_class, s.room_class)
        for s, t, mass in zip(surfaces, terms, masses)
    ]
    return SearchBelief(target, _best_first(candidates), elsewhere / norm, now_s, model)


def bayes_update(belief: SearchBelief, inspected_id: str, p_detect: float = 0.9) -> SearchBelief:
    """The posterior after ``inspected_id`` was inspected and the target was not seen.

    P(on i | not seen at i) = p_i (1 - p_detect) / (1 - p_i p_detect); every other hypothesis,
    elsewhere included, is divided by the same normaliser, so it rises.
    """
    _check_p_detect(p_detect)
    inspected = belief.candidate(inspected_id)
    miss = 1.0 - p_detect
    norm = 1.0 - inspected.probability * p_detect
    candidates = []
    for c in belief.candidates:
        if c.furniture_id == inspected.furniture_id:
            terms = dict(c.terms, search=c.terms.get("search", 1.0) * miss)
            candidates.append(CandidateBelief(c.furniture_id, terms, c.probability * miss / norm,
                                              c.furniture_class, c.room_class))
        else:
            candidates.append(CandidateBelief(c.furniture_id, c.terms, c.probability / norm,
                                              c.furniture_class, c.room_class))
    return SearchBelief(belief.target, _best_first(candidates), belief.p_elsewhere / norm, belief.now_s, belief.model)


def explain_table(belief: SearchBelief) -> str:
    """A fixed-width table of the candidates and their factors, best first, then elsewhere."""
    header = ["id", "class", "room", *TERM_NAMES, "p"]
    rows = [
        [c.furniture_id, c.furniture_class, c.room_class or "-",
         *(f"{c.terms.get(name, 1.0):.3g}" for name in TERM_NAMES), f"{c.probability:.4f}"]
        for c in belief.candidates
    ]
    rows.append(["(elsewhere)", "", "", *([""] * len(TERM_NAMES)), f"{belief.p_elsewhere:.4f}"])
    widths = [max(len(row[k]) for row in [header, *rows]) for k in range(len(header))]
    text_columns = 3

    def line(row: list[str]) -> str:
        cells = [cell.ljust(w) if k < text_columns else cell.rjust(w) for k, (cell, w) in enumerate(zip(row, widths))]
        return "  ".join(cells).rstrip()

    title = f"where could {belief.target!r} be (t = {belief.now_s:.1f} s)"
    rule = "-" * len(line(header))
    return "\n".join([title, line(header), rule, *(line(r) for r in rows)])


# ---------------------------------------------------------------------------------- internals


def _terms(
    surface: SurfaceEvidence,
    furniture_prior: Mapping[str, float],
    room_prior: Mapping[str, float],
    now_s: float,
    p_detect: float,
    model: BeliefModel,
) -> dict[str, float]:
    furniture_p = _lookup(furniture_prior, surface.furniture_class)
    if surface.room_class is None:
        room_p = 1.0 / len(room_prior) if room_prior else 1.0
    else:
        room_p = _lookup(room_prior, surface.room_class)
    if surface.similarity is None:
        similarity = 1.0
    else:
        similarity = math.exp(model.similarity_gain * (surface.similarity - model.similarity_neutral))
    return {
        "furniture_prior": max(furniture_p, model.prior_floor) ** model.furniture_weight,
        "room_prior": max(room_p, model.prior_floor) ** model.room_weight,
        "similarity": similarity,
        "memory": _memory_factor(surface, now_s, model),
        "search": (1.0 - p_detect) if surface.searched else 1.0,
    }


def _memory_factor(surface: SurfaceEvidence, now_s: float, model: BeliefModel) -> float:
    not_seen = max(model.miss_floor, (1.0 - model.passive_detect) ** surface.views)
    if surface.target_weight <= 0.0:
        return not_seen
    if surface.last_seen_target_s is None:
        recency = model.recency_floor  # a sighting of unknown age counts as an old one
    else:
        # A map saved in an earlier session may carry stamps past this session's clock.
        age_s = max(0.0, now_s - surface.last_seen_target_s)
        fresh = 2.0 ** (-age_s / model.recency_half_life_s)
        recency = model.recency_floor + (1.0 - model.recency_floor) * fresh
    return not_seen + model.sighting_gain * (1.0 - math.exp(-surface.target_weight)) * recency


def _lookup(distribution: Mapping[str, float], key: str) -> float:
    """P(key); a class the distribution does not list is no likelier than its least likely one."""
    if not distribution:
        return 1.0
    value = distribution.get(key)
    return min(distribution.values()) if value is None else value


def _best_first(candidates: list[CandidateBelief]) -> tuple[CandidateBelief, ...]:
    return tuple(sorted(candidates, key=lambda c: (-c.probability, c.furniture_id)))


def _check_p_detect(p_detect: float) -> None:
    if not 0.0 < p_detect <= 1.0:
        raise ValueError(f"p_detect must be in (0, 1], got {p_detect}")


def _check_distribution(name: str, distribution: Mapping[str, float]) -> None:
    for key, value in distribution.items():
        if not (math.isfinite(value) and value >= 0.0):
            raise ValueError(f"{name}[{key!r}] must be a finite probability >= 0, got {value}")
