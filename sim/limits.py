"""Checking controller limits at construction: every one of them must be a positive number."""

from __future__ import annotations


def require_positive(owner: str, **limits: float) -> None:
    """ValueError naming ``owner`` and the first limit that is not > 0."""
    for key, value in limits.items():
        if not value > 0.0:
            raise ValueError(f"{owner}: {key} must be > 0, got {value}")
