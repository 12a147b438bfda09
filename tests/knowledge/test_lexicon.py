"""The WordNet lexicon the parser falls back on for words it has no label for."""

from __future__ import annotations

import gzip

import pytest

from knowledge.lexicon import LEXICON_PATH, Lexicon


@pytest.fixture(scope="module")
def lexicon() -> Lexicon:
    return Lexicon.load()


def test_rare_verbs_reach_their_hypernym(lexicon):
    assert lexicon.relatives("snip", "v")[0] == "cut"
    assert lexicon.relatives("scribble", "v")[0] == "write"


def test_a_satellite_adjective_reaches_its_head(lexicon):
    assert "hungry" in lexicon.relatives("ravenous", "a")[:3]
    assert lexicon.label_of("knackered", "a", {"tired", "wet"}) == "tired"


def test_made_up_words_are_not_known(lexicon):
    assert lexicon.knows("hammer") and lexicon.knows("Snip")
    assert not lexicon.knows("flurble") and not lexicon.knows("wibbet")


def test_label_of_respects_within(lexicon):
    relatives = lexicon.relatives("snip", "v")
    assert lexicon.label_of("snip", "v", {relatives[3]}, within=3) is None
    assert lexicon.label_of("snip", "v", {relatives[3]}, within=4) == relatives[3]


def test_bad_part_of_speech_is_refused(lexicon):
    with pytest.raises(ValueError, match="part of speech"):
        lexicon.relatives("snip", "x")


def test_loads_a_small_table(tmp_path):
    path = tmp_path / "lex.tsv.gz"
    with gzip.open(path, "wt", encoding="utf-8") as f:
        f.write("biro\tn\tballpoint,pen\n")
    small = Lexicon.load(path)
    assert small.relatives("biro", "n") == ("ballpoint", "pen")
    assert small.relatives("pen", "n") == ()
    assert LEXICON_PATH.is_file()
