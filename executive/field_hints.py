"""The words a file checker puts in its messages: what a bad value is, and the name meant."""

from __future__ import annotations

import difflib
from collections.abc import Sequence


def did_you_mean(name: str, options: Sequence[str]) -> str:
    """"; did you mean 'kitchen'?" for the closest option, or "" when none is close."""
    close = difflib.get_close_matches(name, list(options), n=1, cutoff=0.5)
    return f"; did you mean {close[0]!r}?" if close else ""


def describe(value: object) -> str:
    """A bad value as a message shows it: "nothing", "a list", or its (shortened) repr."""
    if value is None:
        return "nothing"
    if isinstance(value, (dict, list)):
        return f"a {type(value).__name__}"
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."
