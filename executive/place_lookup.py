"""Finding a place by a normalised name, with the nearest names when it is not there.

Shared by every PlaceIndex (the world file's, the semantic map's) so they fail alike.
"""

from __future__ import annotations

import difflib
import re
from collections.abc import Mapping

from executive.messages import Place
from executive.protocols import UnknownPlaceError


_ARTICLES = ("the", "a", "an", "my", "our", "your", "this", "that")
_SEPARATORS = re.compile(r"[\s_\-]+")


def normalise_place_name(name: str) -> str:
    """Lower case, single spaces for ``_``/``-``/whitespace, no leading article or apostrophes."""
    words = _SEPARATORS.sub(" ", name.lower().replace("'", "")).strip().split(" ")
    while len(words) > 1 and words[0] in _ARTICLES:
        words = words[1:]
    return " ".join(words)


def find_place(lookup: Mapping[str, Place], key: str, said: str) -> Place:
    """``lookup[key]``; else UnknownPlaceError naming ``said`` and up to three close names."""
    place = lookup.get(key)
    if place is None:
        raise UnknownPlaceError(said, difflib.get_close_matches(key, list(lookup), n=3, cutoff=0.6))
    return place
