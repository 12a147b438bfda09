"""A table of words as said and as standard English writes them, applied to a text word for word."""

from __future__ import annotations

import re
from collections.abc import Mapping


class WordTable:
    """Respells every whole word of ``table`` in a text, case-insensitively.

    ``before_s`` also respells a word before an "'s" ("the wean's dummy" -> "the child's dummy");
    ``keep_capital`` writes the standard word capitalised when the word was said so.
    """

    def __init__(self, table: Mapping[str, str], *, before_s: bool = False, keep_capital: bool = True) -> None:
        self._table = table
        self._keep_capital = keep_capital
        words = "|".join(re.escape(w) for w in sorted(table, key=len, reverse=True))
        after = r"(?![\w]|'(?!s\b))" if before_s else r"(?![\w'])"
        self._pattern = re.compile(r"(?<![\w'])(" + words + r")" + after, re.IGNORECASE)

    def __call__(self, text: str) -> str:
        return self._pattern.sub(self._respelled, text)

    def _respelled(self, match: re.Match[str]) -> str:
        word = match.group(1)
        standard = self._table[word.lower()]
        return standard.capitalize() if self._keep_capital and word[0].isupper() else standard
