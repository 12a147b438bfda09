"""English word relatives from WordNet 3.0 (``lexicon.tsv.gz``, built by ``build_lexicon``).

    lexicon = Lexicon.load()
    lexicon.knows("snip")                 # True: an English word ("flurble" is not)
    lexicon.relatives("snip", "v")        # ("cut", "nip", "nip off", "clip", ...), most likely first
    lexicon.label_of("scribble", "v", labels)   # "write": the first relative that is one of labels

The parser grounds words by embedding similarity, which is weak for rare words ("snip" is 0.32
from "cut"). WordNet's hypernyms and synonyms carry such a word to one errand has a label for.
"""

from __future__ import annotations

import bisect
import gzip
from collections.abc import Container
from pathlib import Path

LEXICON_PATH = Path(__file__).with_name("lexicon.tsv.gz")
POS = frozenset({"n", "v", "a"})
SPACY_POS = {"NOUN": "n", "PROPN": "n", "VERB": "v", "ADJ": "a", "AUX": "v"}


class Lexicon:
    """Lemma and part of speech -> relatives, looked up by bisection in the file's sorted lines.

    Splitting the 148 000 lines into a dict took 0.27 s of the parser's load; the lines are
    written sorted, so a lookup is a bisection instead (a few microseconds) and loading is the
    decompression alone (about 0.07 s).
    """

    def __init__(self, lines: list[str]) -> None:
        self._lines = lines  # "lemma\tpos\trelative,relative,...", sorted as strings

    @classmethod
    def load(cls, path: Path = LEXICON_PATH) -> Lexicon:
        lines = gzip.decompress(path.read_bytes()).decode("utf-8").split("\n")
        lines = [line for line in lines if line]
        if any(a > b for a, b in zip(lines, lines[1:])):  # a table not written by build_lexicon
            lines.sort()
        return cls(lines)

    def _first_line(self, prefix: str) -> str | None:
        at = bisect.bisect_left(self._lines, prefix)
        if at < len(self._lines) and self._lines[at].startswith(prefix):
            return self._lines[at]
        return None

    def knows(self, lemma: str) -> bool:
        """Whether WordNet has the word (with relatives) in any part of speech."""
        return self._first_line(lemma.lower() + "\t") is not None

    def relatives(self, lemma: str, pos: str) -> tuple[str, ...]:
        if pos not in POS:
            raise ValueError(f"part of speech must be one of {sorted(POS)}, not {pos!r}")
        line = self._first_line(f"{lemma.lower()}\t{pos}\t")
        return tuple(line.split("\t", 2)[2].split(",")) if line else ()

    def label_of(self, lemma: str, pos: str, labels: Container[str], *, within: int | None = None) -> str | None:
        """The first of the word's relatives (the first ``within`` of them) that is in ``labels``."""
        relatives = self.relatives(lemma, pos)
        for word in relatives[:within] if within is not None else relatives:
            if word in labels:
                return word
        return None
