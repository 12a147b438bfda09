"""The household ontology as plain Python data, read once from the shipped OWL file.

``knowledge/household.owl`` (RDF/XML, built from ``ontology_source.yaml`` by
``python -m knowledge.build_ontology``) is parsed with owlready2 into a private ``World``;
everything is copied out into frozen dataclasses and the world is dropped, so no owlready2
object leaves this module.

    onto = load_ontology()
    onto.classes["glass"].typically_in        # ('kitchen', 'dining_room')
    onto.rooms                                # ('kitchen', 'office', ...)

The text normalisation used both by the build step and by grounding lives here too.
"""

from __future__ import annotations

import importlib.resources
import logging
import re
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

_log = logging.getLogger(__name__)

ONTOLOGY_IRI = "https://errand.example.org/ontology/household.owl"
ONTOLOGY_FILE = "household.owl"
VECTORS_FILE = "label_vectors.npz"
PROTOTYPES_FILE = "need_prototypes.npz"
SOURCE_FILE = "ontology_source.yaml"

# The four disjoint top-level classes and the API kind of their descendants.
TOP_CLASSES = {"Location": "room", "Furniture": "furniture", "Object": "object", "Need": "need"}
KINDS = ("room", "furniture", "object", "category", "need")
# When one spoken label names several classes, this kind wins (a label said as-is, not a
# generated plural, always beats a generated one).
KIND_PRIORITY = {"room": 0, "furniture": 1, "object": 2, "category": 3, "need": 4}

# ---------------------------------------------------------------------------------------------
# Text normalisation
# ---------------------------------------------------------------------------------------------



DETERMINERS = frozenset(
    "a an the some any my your his her its our their this that these those another "
    "me us one two few several".split()
)

IRREGULAR_PLURALS: dict[str, str] = {
    "knife": "knives",
    "shelf": "shelves",
    "bookshelf": "bookshelves",
    "leaf": "leaves",
    "loaf": "loaves",
    "half": "halves",
    "wife": "wives",
    "life": "lives",
    "mouse": "mice",
    "tooth": "teeth",
    "foot": "feet",
    "child": "children",
    "man": "men",
    "woman": "women",
    "person": "people",
    "die": "dice",
    "glass": "glasses",
}
IRREGULAR_SINGULARS: dict[str, str] = {plural: singular for singular, plural in IRREGULAR_PLURALS.items()}

# Words that are the same in both numbers or have no plural in household speech.
UNCOUNTABLE = frozenset(
    "water milk juice soda soup cereal paper tape soap lego cornflakes muesli granola bedding "
    "cutlery silverware flatware crockery tableware drinkware cookware kitchenware stationery "
    "electronics toiletry lighting decor music furniture equipment food fruit coffee tea "
    "dice scissors pliers headphones earphones earbuds chips crisps crackers biscuits cookies "
    "blocks papers documents shelves snacks toys tools news linen fabric groceries "
    "pop cola coke lemonade detergent disinfectant pringles telly".split()
)

_NON_WORD = re.compile(r"[^a-z0-9' \-]+")
_SPACES = re.compile(r"\s+")


def clean(text: str) -> str:
    """Lower-case, ASCII apostrophes, punctuation to spaces, single spaces."""
    text = text.lower().replace("\u2019", "'").replace("\u2018", "'")
    text = _NON_WORD.sub(" ", text).replace("-", " ")
    return _SPACES.sub(" ", text).strip(" '")


def strip_determiners(text: str) -> str:
    words = text.split()
    while len(words) > 1 and words[0] in DETERMINERS:
        words = words[1:]
    return " ".join(words)


def strip_possessor(text: str) -> str:
    """'mom's mug' -> 'mug'; a phrase without a possessor is returned unchanged."""
    words = text.split()
    for index in range(len(words) - 1, -1, -1):
        if words[index].endswith("'s") or (words[index].endswith("s'") and len(words[index]) > 2):
            if index < len(words) - 1:
                return " ".join(words[index + 1 :])
    return text


def singularise_word(word: str) -> str:
    if word in IRREGULAR_SINGULARS:
        return IRREGULAR_SINGULARS[word]
    if word in UNCOUNTABLE or len(word) <= 3:
        return word
    if word.endswith("ies") and len(word) > 4:
        return word[:-3] + "y"
    if word.endswith(("ches", "shes", "sses", "xes", "zes")):
        return word[:-2]
    if word.endswith("oes") and len(word) > 4:
        return word[:-2]
    if word.endswith("s") and not word.endswith(("ss", "us", "is", "ys'")):
        return word[:-1]
    return word


def _on_head_noun(phrase: str, change: Callable[[str], str]) -> str:
    """``change`` applied to the head noun of a phrase: the word before 'of', else the last."""
    words = phrase.split()
    if not words:
        return phrase
    head = words.index("of") - 1 if "of" in words[1:] else len(words) - 1
    if head < 0:
        return phrase
    words[head] = change(words[head])
    return " ".join(words)


def singularise(phrase: str) -> str:
    """Singular of a noun phrase ('cups of tea' -> 'cup of tea')."""
    return _on_head_noun(phrase, singularise_word)


def pluralise_word(word: str) -> str:
    if word in IRREGULAR_PLURALS:
        return IRREGULAR_PLURALS[word]
    if word in UNCOUNTABLE:
        return word
    if word.endswith("y") and len(word) > 1 and word[-2] not in "aeiou":
        return word[:-1] + "ies"
    if word.endswith(("s", "x", "z", "ch", "sh")):
        return word + "es"
    return word + "s"


def pluralise(phrase: str) -> str:
    """Plural of a noun phrase ('cup of tea' -> 'cups of tea', 'soda can' -> 'soda cans')."""
    return _on_head_noun(phrase, pluralise_word)


def normalise_variants(term: str) -> list[str]:
    """Candidate spellings of a term to look up, most literal first (no duplicates)."""
    cleaned = clean(term)
    variants = [cleaned]
    bare = strip_determiners(cleaned)
    variants.append(bare)
    unowned = strip_determiners(strip_possessor(bare))
    variants.append(unowned)
    variants.append(unowned.replace("'", ""))
    variants.append(singularise(unowned.replace("'", "")))
    return list(dict.fromkeys(v for v in variants if v))


def camel_case(name: str) -> str:
    """'living_room' -> 'LivingRoom' (an IRI fragment); CamelCase names are kept."""
    if "_" not in name and name[:1].isupper():
        return name
    return "".join(part[:1].upper() + part[1:] for part in name.split("_"))


# ---------------------------------------------------------------------------------------------
# The data model
# ---------------------------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class OntologyClass:
    """One class: its API name, kind, OWL IRI, labels and class-level relations (direct only)."""

    name: str  # API name: "soda_can", "living_room", "Drink", "thirst"
    kind: str  # "room" | "furniture" | "object" | "category" | "need"
    iri: str
    labels: tuple[str, ...]  # spoken labels as written, lower-case, first = preferred
    plural_labels: tuple[str, ...]  # generated plurals
    parents: tuple[str, ...] = ()  # direct categories (objects, categories)
    typically_in: tuple[str, ...] = ()
    sometimes_in: tuple[str, ...] = ()
    typically_on: tuple[str, ...] = ()
    sometimes_on: tuple[str, ...] = ()
    fulfills: tuple[str, ...] = ()
    partly_fulfills: tuple[str, ...] = ()


@dataclass(frozen=True, slots=True)
class Ontology:
    """Everything errand needs from the OWL file, as plain data."""

    classes: dict[str, OntologyClass]
    rooms: tuple[str, ...]
    furniture: tuple[str, ...]
    objects: tuple[str, ...]
    categories: tuple[str, ...]
    needs: tuple[str, ...]
    ancestors: dict[str, tuple[str, ...]]  # object/category -> all categories above, nearest first
    label_index: dict[str, tuple[tuple[str, str], ...]]  # label -> ((kind, class), ...) best first

    def of_kind(self, kind: str) -> tuple[str, ...]:
        return {
            "room": self.rooms,
            "furniture": self.furniture,
            "object": self.objects,
            "category": self.categories,
            "need": self.needs,
        }[kind]

    def members(self, category: str) -> tuple[str, ...]:
        """Object classes under ``category`` (at any depth)."""
        return tuple(o for o in self.objects if category in self.ancestors.get(o, ()))


def build_label_index(classes: dict[str, OntologyClass]) -> dict[str, tuple[tuple[str, str], ...]]:
    """label -> claimants, best first: written labels before generated plurals, then by kind."""
    claims: dict[str, list[tuple[int, int, int, str, str]]] = {}
    for order, cls in enumerate(classes.values()):
        for generated, labels in ((0, cls.labels), (1, cls.plural_labels)):
            for label in labels:
                key = clean(label)
                claims.setdefault(key, []).append((generated, KIND_PRIORITY[cls.kind], order, cls.kind, cls.name))
    index: dict[str, tuple[tuple[str, str], ...]] = {}
    for label, found in claims.items():
        found.sort()
        index[label] = tuple(dict.fromkeys((kind, name) for _, _, _, kind, name in found))
    return index


# ---------------------------------------------------------------------------------------------
# Reading the OWL file
# ---------------------------------------------------------------------------------------------

_RELATIONS = {
    "typicallyIn": "typically_in",
    "sometimesIn": "sometimes_in",
    "typicallyOn": "typically_on",
    "sometimesOn": "sometimes_on",
    "fulfills": "fulfills",
    "partlyFulfills": "partly_fulfills",
}


def ontology_path() -> Path:
    """The shipped OWL file (package data)."""
    return Path(str(importlib.resources.files("knowledge").joinpath(ONTOLOGY_FILE)))


def read_owl(path: Path) -> Ontology:
    """Parse ``path`` into a private owlready2 world and copy everything out."""
    import owlready2

    started = time.perf_counter()
    world = owlready2.World()
    with open(path, "rb") as handle:
        onto = world.get_ontology(ONTOLOGY_IRI).load(fileobj=handle)
    ns = onto.get_namespace(ONTOLOGY_IRI + "#")
    api_name = ns.apiName
    plural_label = ns.pluralLabel
    api_kind = ns.apiKind
    sort_key = ns.sortKey
    if api_name is None or plural_label is None or api_kind is None or sort_key is None:
        raise ValueError(f"{path}: not an errand household ontology (no apiName/apiKind/pluralLabel/sortKey properties)")
    tops = {}
    for top in TOP_CLASSES:
        found = ns[top]
        if found is None:
            raise ValueError(f"{path}: top-level class {top!r} is missing")
        tops[top] = found
    object_top = tops["Object"]

    by_entity: dict[object, str] = {}
    for entity in onto.classes():
        names = api_name[entity]
        if names:
            by_entity[entity] = str(names[0])

    classes: dict[str, OntologyClass] = {}
    for entity, name in sorted(by_entity.items(), key=lambda item: _order_key(item[0], sort_key)):
        ancestors = entity.ancestors(include_self=False)
        kind = next((TOP_CLASSES[t] for t, c in tops.items() if c in ancestors), None)
        if kind is None:
            raise ValueError(f"{path}: class {entity.name} is under none of {sorted(TOP_CLASSES)}")
        named_parents = [p for p in entity.is_a if isinstance(p, owlready2.ThingClass)]
        declared = api_kind[entity]
        if declared and str(declared[0]) == "category" and kind == "object":
            kind = "category"
        elif declared and str(declared[0]) != kind:
            raise ValueError(f"{path}: class {entity.name} says kind {declared[0]!r} but sits under {kind!r}")
        relations: dict[str, list[str]] = {field: [] for field in _RELATIONS.values()}
        for restriction in entity.is_a:
            if not isinstance(restriction, owlready2.Restriction) or restriction.type != owlready2.SOME:
                continue
            field = _RELATIONS.get(getattr(restriction.property, "name", ""))
            target = by_entity.get(restriction.value)
            if field is not None and target is not None:
                relations[field].append(target)
        classes[name] = OntologyClass(
            name=name,
            kind=kind,
            iri=entity.iri,
            labels=tuple(str(label) for label in entity.label),
            plural_labels=tuple(str(label) for label in plural_label[entity]),
            parents=tuple(by_entity[p] for p in named_parents if p in by_entity and p is not object_top),
            **{field: tuple(values) for field, values in relations.items()},
        )
    world.close()

    ancestors = {name: _category_ancestors(name, classes) for name, c in classes.items() if c.kind in ("object", "category")}
    ontology = Ontology(
        classes=classes,
        rooms=tuple(n for n, c in classes.items() if c.kind == "room"),
        furniture=tuple(n for n, c in classes.items() if c.kind == "furniture"),
        objects=tuple(n for n, c in classes.items() if c.kind == "object"),
        categories=tuple(n for n, c in classes.items() if c.kind == "category"),
        needs=tuple(n for n, c in classes.items() if c.kind == "need"),
        ancestors=ancestors,
        label_index=build_label_index(classes),
    )
    _log.debug("read %s: %d classes in %.3f s", path, len(classes), time.perf_counter() - started)
    return ontology


def _order_key(entity: object, sort_key: object) -> tuple[int, str]:
    # The build step writes a sortKey so that classes come back in the table's order.
    values = sort_key[entity]  # type: ignore[index]
    rank = int(values[0]) if values else 1 << 30
    return rank, str(getattr(entity, "name", ""))


def _category_ancestors(name: str, classes: dict[str, OntologyClass]) -> tuple[str, ...]:
    seen: list[str] = []
    frontier = list(classes[name].parents)
    while frontier:
        parent = frontier.pop(0)
        if parent in seen or parent not in classes:
            continue
        seen.append(parent)
        frontier.extend(classes[parent].parents)
    return tuple(seen)


_CACHE: dict[Path, Ontology] = {}


def load_ontology(path: Path | None = None) -> Ontology:
    """The shipped ontology (or ``path``), read once per process."""
    resolved = path if path is not None else ontology_path()
    cached = _CACHE.get(resolved)
    if cached is None:
        cached = _CACHE[resolved] = read_owl(resolved)
    return cached
