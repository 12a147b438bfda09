"""An interim level-1 parser: "go to the ROOM|FURNITURE" (and "... and then the X").

The spaCy parser of the language issue replaces this; it produces the same ParsedRequest.
"""

from __future__ import annotations

import re

from executive.errors import CommandError
from executive.requests import ParsedRequest, TaskStep

_POLITE = re.compile(
    r"^(?:(?:hey|hi|ok|okay|robot|errand|please)[,!.]?\s+)*"
    r"(?:(?:could|can|would|will) you(?: please)?\s+|please\s+|i(?:'d| would) like you to\s+)?",
    re.IGNORECASE,
)
_GO = re.compile(
    r"^(?:go|navigate|move|drive|head|walk|get)(?:\s+(?:over|back))?\s+(?:in)?to\s+(?P<rest>.+)$"
    r"|^(?:enter|visit)\s+(?P<rest2>.+)$",
    re.IGNORECASE,
)
_THEN = re.compile(r"\s*(?:,\s*)?(?:\band then\b|\bthen\b|\band\b)\s*", re.IGNORECASE)
_ARTICLE = re.compile(r"^(?:the|a|an|my|our)\s+", re.IGNORECASE)
_TRAILING = re.compile(r"[\s.!?,]+$|\s+please$", re.IGNORECASE)


def _clean_target(phrase: str) -> str:
    phrase = _TRAILING.sub("", phrase.strip())
    phrase = re.sub(r"^(?:go\s+|navigate\s+|move\s+)?(?:in)?to\s+", "", phrase, flags=re.IGNORECASE)
    phrase = _ARTICLE.sub("", phrase.strip())
    return phrase.strip().lower()


def parse_go_to(command: str) -> ParsedRequest:
    """Parse a level-1 navigation command; raise CommandError naming what was not understood."""
    text = command.strip()
    if not text:
        raise CommandError("empty command; try: go to the kitchen", code="EMPTY")
    body = _POLITE.sub("", text, count=1).strip()
    match = _GO.match(body)
    if not match:
        raise CommandError(
            f"could not understand {text!r}; this version understands 'go to the ROOM' or "
            "'go to the FURNITURE' (e.g. 'go to the kitchen')",
            code="NONSENSE",
        )
    rest = match.group("rest") or match.group("rest2") or ""
    targets = [t for t in (_clean_target(p) for p in _THEN.split(rest)) if t]
    if not targets:
        raise CommandError(f"{text!r} names no place to go to", code="MISSING_TARGET")
    steps = tuple(TaskStep("navigate", t) for t in targets)
    return ParsedRequest(command=text, level=1, steps=steps, location=targets[-1])
