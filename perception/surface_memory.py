"""The 2018 paper's passive-learning memory: per furniture surface, what was seen on it.

Usage::

    memory = SurfaceMemory(knowledge)
    memory.observe("furn_2", detections_on_it, now_s=12.4)     # the surface was in view
    memory.surface_in_view_without("furn_2", now_s=30.0)       # in view, nothing on it
    memory.rank("cup")                                          # [("furn_2", 0.71), ...]

Each surface keeps the history of sightings (label, confidence, sim time, position) and a weight
per label: a sighting adds its confidence; a view of the surface in which a remembered label is
*not* seen multiplies that label's weight by ``miss_decay`` (negative evidence: things move).
The semantic vector is the weight-averaged embedding of the labels (``Knowledge.embed``),
the paper's "average semantic vector"; search ranks surfaces by its cosine with the target.
Call ``observe`` only for surfaces wholly in view, or absent things will be forgotten too early.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

import numpy as np

from executive.messages import Detection
from executive.protocols import Knowledge


@dataclass(frozen=True, slots=True)
class Sighting:
    label: str
    confidence: float
    stamp_s: float
    position_m: tuple[float, float, float]

    def to_json(self) -> dict[str, object]:
        return {
            "label": self.label,
            "confidence": round(self.confidence, 4),
            "stamp_s": round(self.stamp_s, 3),
            "position": [round(v, 4) for v in self.position_m],
        }


@dataclass(slots=True)
class SurfaceRecord:
    history: list[Sighting] = field(default_factory=list)
    weights: dict[str, float] = field(default_factory=dict)
    totals: dict[str, float] = field(default_factory=dict)  # every sighting's confidence, never decayed
    views: int = 0
    last_view_s: float = -math.inf


class SurfaceMemory:
    def __init__(self, knowledge: Knowledge, *, miss_decay: float = 0.7, max_history: int = 200) -> None:
        if not 0.0 <= miss_decay <= 1.0:
            raise ValueError(f"miss_decay must be in [0, 1], got {miss_decay}")
        if max_history < 1:
            raise ValueError(f"max_history must be >= 1, got {max_history}")
        self._knowledge = knowledge
        self.miss_decay = miss_decay
        self.max_history = max_history
        self.label_evidence = 2.0
        self._surfaces: dict[str, SurfaceRecord] = {}
        self._vectors: dict[str, np.ndarray] = {}

    # ------------------------------------------------------------------ updates

    def observe(self, furniture_id: str, detections: Iterable[Detection], now_s: float) -> None:
        """The surface was in view and these detections lay on it (possibly none)."""
        record = self._surfaces.setdefault(furniture_id, SurfaceRecord())
        record.views += 1
        record.last_view_s = now_s
        seen: dict[str, float] = {}
        for det in detections:
            if not det.label or det.label == "unknown":
                continue
            sighting = Sighting(det.label, float(det.confidence), now_s, tuple(float(v) for v in det.position_m))  # type: ignore[arg-type]
            record.history.append(sighting)
            seen[det.label] = max(seen.get(det.label, 0.0), float(det.confidence))
        if len(record.history) > self.max_history:
            del record.history[: len(record.history) - self.max_history]
        for label in list(record.weights):
            if label not in seen:
                record.weights[label] *= self.miss_decay
        for label, confidence in seen.items():
            record.weights[label] = record.weights.get(label, 0.0) + confidence
            record.totals[label] = record.totals.get(label, 0.0) + confidence

    def surface_in_view_without(self, furniture_id: str, now_s: float) -> None:
        """Negative evidence: the surface was in view and nothing was seen on it."""
        self.observe(furniture_id, (), now_s)

    def forget(self, furniture_id: str) -> None:
        self._surfaces.pop(furniture_id, None)

    # ------------------------------------------------------------------ queries

    def surfaces(self) -> list[str]:
        return sorted(self._surfaces)

    def history(self, furniture_id: str) -> tuple[Sighting, ...]:
        record = self._surfaces.get(furniture_id)
        return tuple(record.history) if record else ()

    def label_weights(self, furniture_id: str) -> dict[str, float]:
        record = self._surfaces.get(furniture_id)
        return dict(record.weights) if record else {}

    def views(self, furniture_id: str) -> int:
        record = self._surfaces.get(furniture_id)
        return record.views if record else 0

    def _vector(self, label: str) -> np.ndarray:
        vector = self._vectors.get(label)
        if vector is None:
            vector = np.asarray(self._knowledge.embed([label.replace("_", " ")])[0], dtype=np.float64)
            self._vectors[label] = vector
        return vector

    def semantic_vector(self, furniture_id: str) -> np.ndarray | None:
        """The average embedding of the labels ever seen on the surface (the 2018 paper's semantic
        vector: what *kind* of surface it is); None when nothing was.

        Each label counts once it was seen with a total confidence of ``label_evidence`` (a one-off
        misreading counts little), however often: a laptop seen in every frame must not outweigh
        the pencil seen in a few. Unlike ``label_weights`` these do not decay when a thing is
        missed: an office table stays an office table when its pencil is moved or too small to see
        from the door.
        """
        record = self._surfaces.get(furniture_id)
        if not record or not record.totals:
            return None
        weights = {label: min(1.0, total / self.label_evidence) for label, total in record.totals.items()}
        total = sum(weights.values())
        if total <= 1e-9:
            return None
        return sum(w * self._vector(label) for label, w in weights.items()) / total  # type: ignore[return-value]

    def similarity(self, furniture_id: str, target: str) -> float:
        """Cosine between the target's embedding and the surface's vector (0 when empty)."""
        vector = self.semantic_vector(furniture_id)
        if vector is None:
            return 0.0
        norm = float(np.linalg.norm(vector))
        return float(self._vector(target) @ vector) / norm if norm > 0 else 0.0

    def rank(self, target: str, furniture_ids: Sequence[str] | None = None) -> list[tuple[str, float]]:
        """Surfaces by similarity to ``target``, best first (the paper's search order)."""
        ids = self.surfaces() if furniture_ids is None else list(furniture_ids)
        scored = [(fid, round(self.similarity(fid, target), 6)) for fid in ids]
        return sorted(scored, key=lambda item: (-item[1], item[0]))

    # ------------------------------------------------------------------ persistence

    def to_json(self, furniture_id: str) -> dict[str, object]:
        """Fields for the semantic map's furniture entry (semantic_vector and the memory)."""
        record = self._surfaces.get(furniture_id)
        if record is None:
            return {}
        vector = self.semantic_vector(furniture_id)
        return {
            "semantic_vector": [] if vector is None else [round(float(v), 5) for v in vector],
            "memory": {
                "views": record.views,
                "last_view_s": None if math.isinf(record.last_view_s) else round(record.last_view_s, 3),
                "weights": {k: round(v, 5) for k, v in sorted(record.weights.items())},
                "totals": {k: round(v, 5) for k, v in sorted(record.totals.items())},
                "history": [s.to_json() for s in record.history],
            },
        }

    def restore(self, furniture_id: str, memory: dict[str, object]) -> None:
        """Inverse of ``to_json(...)["memory"]`` (already validated by the map loader)."""
        record = SurfaceRecord()
        record.views = int(memory.get("views", 0))  # type: ignore[arg-type]
        last = memory.get("last_view_s")
        record.last_view_s = -math.inf if last is None else float(last)  # type: ignore[arg-type]
        record.weights = {str(k): float(v) for k, v in dict(memory.get("weights", {})).items()}  # type: ignore[arg-type]
        totals = memory.get("totals")
        if totals is None:  # a map from before totals were kept: the history is what is left
            totals = {}
            for item in memory.get("history", []):  # type: ignore[union-attr]
                totals[str(item["label"])] = totals.get(str(item["label"]), 0.0) + float(item["confidence"])
        record.totals = {str(k): float(v) for k, v in dict(totals).items()}  # type: ignore[arg-type]
        for item in memory.get("history", []):  # type: ignore[union-attr]
            record.history.append(
                Sighting(str(item["label"]), float(item["confidence"]), float(item["stamp_s"]),
                         tuple(float(v) for v in item["position"]))  # type: ignore[arg-type]
            )
        self._surfaces[furniture_id] = record
