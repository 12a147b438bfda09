"""A parsed request: what the person asked for, as a task sequence.

This is the ``parse --json`` object of DESIGN.md; the mission tree is built from it.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

ACTIONS = ("navigate", "search", "approach", "grasp_ready", "return")


@dataclass(frozen=True, slots=True)
class TaskStep:
    action: str
    target: str | None = None

    def __post_init__(self) -> None:
        if self.action not in ACTIONS:
            raise ValueError(f"unknown action {self.action!r}; expected one of {', '.join(ACTIONS)}")

    def to_json(self) -> dict[str, Any]:
        return {"action": self.action, "target": self.target}


@dataclass(frozen=True, slots=True)
class Candidate:
    """One grounding of a phrase of the command; ``ontology_class`` "unknown" when none fits."""

    term: str
    kind: str  # "object" | "furniture" | "room" | "need"
    ontology_class: str
    score: float

    def to_json(self) -> dict[str, Any]:
        return {"term": self.term, "kind": self.kind, "class": self.ontology_class, "score": round(self.score, 4)}


@dataclass(frozen=True, slots=True)
class ParsedRequest:
    command: str
    level: int
    steps: tuple[TaskStep, ...]
    location: str | None = None
    object: str | None = None
    need: str | None = None
    candidates: tuple[Candidate, ...] = field(default=())

    def to_json(self) -> dict[str, Any]:
        return {
            "level": self.level,
            "steps": [s.to_json() for s in self.steps],
            "location": self.location,
            "object": self.object,
            "need": self.need,
            "candidates": [c.to_json() for c in self.candidates],
        }
