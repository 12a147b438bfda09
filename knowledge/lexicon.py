"""English word relatives from WordNet 3.0 (``lexicon.tsv.gz``, built by ``build_lexicon``).

    lexicon = Lexicon.load()
    lexicon.knows("snip")                 # True: an English word ("flurble" is not)
    lexicon.relatives("snip", "v")        # ("cut", "nip", "nip off", "clip", ...), most likely first
    lexicon.label_of("scribble", "v", labels)   # "write": the first relative that is one of labels

The parser grounds words by embedding similarity, which is weak for rare words ("snip" is 0.32
from "cut"). WordNet's hypernyms and synonyms carry such a word to one errand has a label for.
"""

from __future__ import annotations

import gzip
from collections.abc import Container
from pathlib import Path

LEXICON_PATH = Path(__file__).with_name("lexicon.tsv.gz")
POS = frozenset({"n", "v", "a"})
SPACY_POS = {"NOUN": "n", "PROPN": "n", "VERB": "v", "ADJ": "a", "AUX": "v"}


class Lexicon:
    """Lemma and part of speech -> relatives; lines are split on first use of a lemma."""

    def __init__(self, rows: dict[tuple[str, str], str]) -> None:
        self._rows = rows
        self._lemmas = frozenset(lemma for lemma, _ in rows)

    @classmethod
    def load(cls, path: Path = LEXICON_PATH) -> Lexicon:
        rows: dict[tuple[str, str], str] = {}
        with gzip.open(path, "rt", encoding="utf-8") as f:
            for line in f:
                lemma, pos, relatives = line.rstrip("\n").split("\t")
                rows[(lemma, pos)] = relatives
        return cls(rows)

    def knows(self, lemma: str) -> bool:
        """Whether WordNet has the word (with relatives) in any part of speech."""
        return lemma.lower() in self._lemmas

    def relatives(self, lemma: str, pos: str) -> tuple[str, ...]:
        if pos not in POS:
            raise ValueError(f"part of speech must be one of {sorted(POS)}, not {pos!r}")
        row = self._rows.get((lemma.lower(), pos))
        return tuple(row.split(",")) if row else ()

    def label_of(self, lemma: str, pos: str, labels: Container[str], *, within: int | None = None) -> str | None:
        """The first of the word's relatives (the first ``within`` of them) that is in ``labels``."""
        relatives = self.relatives(lemma, pos)
        for word in relatives[:within] if within is not None else relatives:
            if word in labels:
                return word
        return None
