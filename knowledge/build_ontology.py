"""Build step: ``ontology_source.yaml`` -> ``household.owl`` (RDF/XML) + ``label_vectors.npz``
+ ``need_prototypes.npz`` + ``encoder_ranges.npz``.

    python -m knowledge.build_ontology            # regenerate the four next to this file
    python -m knowledge.build_ontology --check    # fail if the shipped files are out of date

``encoder_ranges.npz`` calibrates the int8 encoder (``knowledge.encoder_ranges``): measured
first, in float32, over the labels and the sentences below; the vectors of both are then made
with the int8 encoder that parsing uses.

``need_prototypes.npz`` holds the embedded situation sentences of the needs (``situations`` in
the table; ``need`` = the need's name) and the table's ``statements`` (``need`` = ""), the
negative prototypes, so that the parser compares a statement with them without encoding
hundreds of sentences at load; and the need classifier fitted to them (``classifier_needs``,
``classifier_weights``, ``classifier_bias``: ``knowledge.need_classifier``).

Deterministic: the same table gives byte-identical files. The OWL file is what errand reads at
run time; the table is only its readable source.

OWL layout (prefix ``h:`` = ``ONTOLOGY_IRI#``):
- four pairwise-disjoint top classes ``h:Location``, ``h:Furniture``, ``h:Object``, ``h:Need``;
  room types under Location, furniture types under Furniture, categories and object types under
  Object (an object type may sit under several categories), needs under Need; the types of each
  kind are pairwise disjoint;
- object properties ``h:foundIn`` (sub-properties ``h:typicallyIn``, ``h:sometimesIn``; range
  Location), ``h:foundOn`` (``h:typicallyOn``, ``h:sometimesOn``; domain Object, range Furniture),
  ``h:servesNeed`` (``h:fulfills``, ``h:partlyFulfills``; domain Object, range Need), used as
  class-level existential restrictions (``h:Glass rdfs:subClassOf [h:typicallyIn some h:Kitchen]``);
- ``rdfs:label`` (declared as an annotation property) for every spoken label, ``h:pluralLabel``
  (a sub-property of rdfs:label) for generated plurals, ``h:apiName``/``h:apiKind`` for the names
  the Python API uses, ``h:sortKey`` to keep the table's order.
"""

from __future__ import annotations

import argparse
import io
import logging
import sys
import tempfile
import zipfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import yaml

from knowledge import encoder_ranges, need_classifier
from knowledge.encoder_ranges import RANGES_FILE
from knowledge.ontology import (
    ONTOLOGY_FILE,
    ONTOLOGY_IRI,
    PROTOTYPES_FILE,
    SOURCE_FILE,
    UNCOUNTABLE,
    VECTORS_FILE,
    camel_case,
    clean,
    pluralise,
)

if TYPE_CHECKING:
    from knowledge.embeddings import MiniLMEncoder

_log = logging.getLogger(__name__)

PACKAGE_DIR = Path(__file__).resolve().parent
_SECTIONS = {"rooms": "room", "furniture": "furniture", "categories": "category", "objects": "object", "needs": "need"}
_TOP_OF_KIND = {"room": "Location", "furniture": "Furniture", "category": "Object", "object": "Object", "need": "Need"}
_RELATION_KEYS = {
    "in": ("typicallyIn", "room"),
    "also_in": ("sometimesIn", "room"),
    "rests_on": ("typicallyOn", "furniture"),
    "also_rests_on": ("sometimesOn", "furniture"),
    "fulfills": ("fulfills", "need"),
    "partly": ("partlyFulfills", "need"),
}
_ENTRY_KEYS = {"labels", "cat", "parent", "irregular_plural", "situations", *_RELATION_KEYS}
_STATEMENTS = "statements"  # top-level list of sentences that state no need (negative prototypes)


class SourceError(ValueError):
    """The ontology table is malformed; the message names the entry and the field."""


@dataclass
class SourceClass:
    name: str
    kind: str
    labels: list[str]
    plurals: list[str]
    parents: list[str] = field(default_factory=list)
    relations: dict[str, list[str]] = field(default_factory=dict)  # OWL property -> targets
    situations: list[str] = field(default_factory=list)  # needs only: sentences describing the need

    @property
    def owl_name(self) -> str:
        return camel_case(self.name)


def read_source(path: Path) -> list[SourceClass]:
    """Parse and validate the table; classes in table order."""
    data = yaml.safe_load(path.read_text("utf-8"))
    if not isinstance(data, dict):
        raise SourceError(f"{path}: expected a mapping with sections {sorted(_SECTIONS)}")
    unknown_sections = set(data) - set(_SECTIONS) - {_STATEMENTS}
    if unknown_sections:
        raise SourceError(f"{path}: unknown sections {sorted(unknown_sections)}; expected {sorted(_SECTIONS)}")
    classes: list[SourceClass] = []
    for section, kind in _SECTIONS.items():
        for name, entry in (data.get(section) or {}).items():
            where = f"{path.name}: {section}.{name}"
            entry = entry or {}
            if not isinstance(entry, dict):
                raise SourceError(f"{where}: expected a mapping")
            extra = set(entry) - _ENTRY_KEYS
            if extra:
                raise SourceError(f"{where}: unknown keys {sorted(extra)}; expected some of {sorted(_ENTRY_KEYS)}")
            spoken = name.replace("_", " ") if kind != "category" else _spaced(name)
            labels = [clean(label) for label in entry.get("labels", [])]
            labels = list(dict.fromkeys([clean(spoken), *labels] if kind != "need" else [*labels, clean(spoken)]))
            plurals: list[str] = []
            if kind != "need":
                irregular = entry.get("irregular_plural")
                if irregular:
                    plurals.append(clean(irregular))
                for label in labels:
                    if label.split()[-1] in UNCOUNTABLE:
                        continue
                    plural = pluralise(label)
                    if plural != label:
                        plurals.append(plural)
                plurals = [p for p in dict.fromkeys(plurals) if p not in labels]
            parents = list(entry.get("cat", []))
            if entry.get("parent"):
                parents.append(entry["parent"])
            relations = {prop: list(entry.get(key, [])) for key, (prop, _) in _RELATION_KEYS.items()}
            situations = [_sentence(s, where) for s in entry.get("situations", [])]
            if situations and kind != "need":
                raise SourceError(f"{where}: only needs have 'situations'")
            classes.append(SourceClass(name, kind, labels, plurals, parents, relations, situations))
    _validate(classes, path)
    return classes


def read_statements(path: Path) -> list[str]:
    """The table's ``statements``: sentences that state no need."""
    data = yaml.safe_load(path.read_text("utf-8")) or {}
    statements = data.get(_STATEMENTS) or []
    if not isinstance(statements, list):
        raise SourceError(f"{path.name}: {_STATEMENTS}: expected a list of sentences")
    return [_sentence(s, f"{path.name}: {_STATEMENTS}") for s in statements]


def _sentence(text: object, where: str) -> str:
    if not isinstance(text, str) or not text.strip():
        raise SourceError(f"{where}: expected a non-empty sentence, got {text!r}")
    return " ".join(text.strip().lower().split())


def prototype_rows(classes: list[SourceClass], statements: list[str]) -> tuple[list[str], list[str]]:
    """(sentence, need name or "") rows of need_prototypes.npz, in table order."""
    rows = [(s, c.name) for c in classes if c.kind == "need" for s in c.situations]
    rows += [(s, "") for s in statements]
    rows = list(dict.fromkeys(rows))
    return [t for t, _ in rows], [n for _, n in rows]


def _spaced(camel: str) -> str:
    out = "".join(" " + ch.lower() if ch.isupper() else ch for ch in camel).strip()
    return out


def _validate(classes: list[SourceClass], path: Path) -> None:
    names: dict[str, SourceClass] = {}
    owl_names: dict[str, str] = {}
    for cls in classes:
        if cls.name in names:
            raise SourceError(f"{path.name}: class name {cls.name!r} is used twice ({names[cls.name].kind}, {cls.kind})")
        if cls.owl_name in owl_names or cls.owl_name in _TOP_OF_KIND.values():
            raise SourceError(f"{path.name}: {cls.name!r} and {owl_names.get(cls.owl_name)!r} share IRI {cls.owl_name}")
        names[cls.name] = cls
        owl_names[cls.owl_name] = cls.name
    for cls in classes:
        for parent in cls.parents:
            if parent not in names or names[parent].kind != "category":
                categories = sorted(n for n, c in names.items() if c.kind == "category")
                raise SourceError(f"{path.name}: {cls.name}: unknown category {parent!r}; known: {categories}")
        for key, (prop, target_kind) in _RELATION_KEYS.items():
            for target in cls.relations[prop]:
                if target not in names or names[target].kind != target_kind:
                    known = sorted(n for n, c in names.items() if c.kind == target_kind)
                    raise SourceError(f"{path.name}: {cls.name}.{key}: unknown {target_kind} {target!r}; known: {known}")
            if cls.relations[prop] and cls.kind not in ("object", "category") and not (
                cls.kind == "furniture" and target_kind == "room"
            ):
                raise SourceError(f"{path.name}: {cls.name}: {cls.kind} classes cannot have {key!r}")


def build_owl(classes: list[SourceClass]) -> bytes:
    """The ontology as RDF/XML bytes, built in a private owlready2 world."""
    import owlready2
    from owlready2 import AllDisjoint, AnnotationProperty, ObjectProperty, Thing, locstr

    world = owlready2.World()
    onto = world.get_ontology(ONTOLOGY_IRI)
    with onto:
        class apiName(AnnotationProperty):  # noqa: N801 - OWL names
            pass

        class apiKind(AnnotationProperty):  # noqa: N801
            pass

        class sortKey(AnnotationProperty):  # noqa: N801
            pass

        class pluralLabel(AnnotationProperty):  # noqa: N801
            pass

        pluralLabel.is_a.append(owlready2.label)

        tops: dict[str, Any] = {}
        for top, comment in (
            ("Location", "A room type of a home."),
            ("Furniture", "A furniture type: something objects rest on or are stored in."),
            ("Object", "A small movable household object type, or a category of them."),
            ("Need", "Something a person may need or want to do, which objects can fulfil."),
        ):
            tops[top] = owlready2.types.new_class(top, (Thing,))
            tops[top].comment = [locstr(comment, "en")]
            tops[top].label = [locstr(top.lower(), "en")]
        AllDisjoint(list(tops.values()))

        def prop(name: str, domain: list[Any], range_: Any, parent: Any = None) -> Any:
            new = owlready2.types.new_class(name, (parent or ObjectProperty,))
            new.domain = domain
            new.range = [range_]
            return new

        found_in = prop("foundIn", [tops["Object"] | tops["Furniture"]], tops["Location"])
        found_on = prop("foundOn", [tops["Object"]], tops["Furniture"])
        serves = prop("servesNeed", [tops["Object"]], tops["Need"])
        props = {
            "typicallyIn": prop("typicallyIn", [tops["Object"] | tops["Furniture"]], tops["Location"], found_in),
            "sometimesIn": prop("sometimesIn", [tops["Object"] | tops["Furniture"]], tops["Location"], found_in),
            "typicallyOn": prop("typicallyOn", [tops["Object"]], tops["Furniture"], found_on),
            "sometimesOn": prop("sometimesOn", [tops["Object"]], tops["Furniture"], found_on),
            "fulfills": prop("fulfills", [tops["Object"]], tops["Need"], serves),
            "partlyFulfills": prop("partlyFulfills", [tops["Object"]], tops["Need"], serves),
        }
        for owl_prop in (found_in, found_on, serves, *props.values()):
            owl_prop.label = [locstr(_spaced(owl_prop.name), "en")]

        entities: dict[str, Any] = {}
        # Categories first so that object types can sit under them.
        ordered = [c for c in classes if c.kind == "category"] + [c for c in classes if c.kind != "category"]
        for cls in ordered:
            bases = [entities[p] for p in cls.parents if p in entities] or [tops[_TOP_OF_KIND[cls.kind]]]
            entities[cls.name] = owlready2.types.new_class(cls.owl_name, tuple(bases))
        for rank, cls in enumerate(classes):
            entity = entities[cls.name]
            # One append per label: assigning a list goes through a set, whose order would
            # depend on the string hash seed and break byte-for-byte reproducibility.
            for label in cls.labels:
                entity.label.append(locstr(label, "en"))
            for label in cls.plurals:
                entity.pluralLabel.append(locstr(label, "en"))
            entity.apiName = [cls.name]
            entity.apiKind = [cls.kind]
            entity.sortKey = [rank]
            for prop_name, targets in cls.relations.items():
                for target in targets:
                    entity.is_a.append(props[prop_name].some(entities[target]))
        for kind in ("room", "furniture", "object", "need"):
            members = [entities[c.name] for c in classes if c.kind == kind]
            if len(members) > 1:
                AllDisjoint(members)
        onto.metadata.comment = [
            locstr("errand household ontology: room and furniture types, object types and their "
                   "categories, needs, and where objects are typically found. Generated by "
                   "knowledge/build_ontology.py from knowledge/ontology_source.yaml.", "en")
        ]
        # Declare rdfs:label as an annotation property so that OWL tools do not guess.
        onto._add_obj_triple_spo(owlready2.label.storid, owlready2.rdf_type, owlready2.owl_annotation_property)

    buffer = io.BytesIO()
    onto.save(file=buffer, format="rdfxml")
    world.close()
    return buffer.getvalue()


def label_texts(classes: list[SourceClass]) -> list[str]:
    """Every label (written and plural), in table order, without duplicates."""
    return list(dict.fromkeys(label for cls in classes for label in (*cls.labels, *cls.plurals)))


def compute_vectors(encoder: MiniLMEncoder, texts: list[str], batch_size: int = 64) -> np.ndarray:
    rows = [encoder.encode(texts[i : i + batch_size]) for i in range(0, len(texts), batch_size)]
    return np.concatenate(rows, axis=0).astype(np.float32)


def vectors_npz(texts: list[str], vectors: np.ndarray, extra: dict[str, np.ndarray] | None = None) -> bytes:
    """The texts and their vectors (and ``extra`` arrays) as a byte-stable .npz."""
    return npz_bytes({"labels": np.array(texts, dtype=np.str_), "vectors": vectors, **(extra or {})})


def npz_bytes(named_arrays: dict[str, np.ndarray]) -> bytes:
    """An .npz readable by numpy.load, with fixed timestamps so that it is byte-stable."""
    buffer = io.BytesIO()
    arrays = list(named_arrays.items())
    with zipfile.ZipFile(buffer, "w", compression=zipfile.ZIP_DEFLATED) as archive:
        for name, array in arrays:
            member = io.BytesIO()
            np.lib.format.write_array(member, np.ascontiguousarray(array), allow_pickle=False)
            info = zipfile.ZipInfo(f"{name}.npy", date_time=(1980, 1, 1, 0, 0, 0))
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = 0o644 << 16
            archive.writestr(info, member.getvalue())
    return buffer.getvalue()


# Arrays compared with a tolerance by --check: the vectors (1e-3: a last-bit difference of the
# float32 arithmetic can round one token's int8 level the other way), the classifier fitted to
# them, whose weights (of magnitude up to about 10) move with its inputs, and the ranges (given
# relative to their magnitude, up to about 30).
_TOLERANCES = {"vectors": 1e-3, "classifier_weights": 1e-2, "classifier_bias": 1e-2}
_RANGE_TOLERANCE = 1e-4


def build(source: Path, out_dir: Path) -> tuple[Path, Path, Path, Path]:
    from knowledge.embeddings import MiniLMEncoder

    classes = read_source(source)
    owl_bytes = build_owl(classes)
    texts = label_texts(classes)
    sentences, owners = prototype_rows(classes, read_statements(source))
    ranges = MiniLMEncoder.load(backend="numpy").dense_input_ranges(texts + sentences)
    encoder = MiniLMEncoder.load(backend="int8", input_ranges=ranges)
    labels_bytes = vectors_npz(texts, compute_vectors(encoder, texts))
    sentence_vectors = compute_vectors(encoder, sentences)
    classifier_needs, weights, bias = need_classifier.train(sentence_vectors, owners)
    prototypes_bytes = vectors_npz(sentences, sentence_vectors,
                                   {"needs": np.array(owners, dtype=np.str_),
                                    "classifier_needs": np.array(classifier_needs, dtype=np.str_),
                                    "classifier_weights": weights, "classifier_bias": bias})
    owl_path, npz_path = out_dir / ONTOLOGY_FILE, out_dir / VECTORS_FILE
    prototypes_path, ranges_path = out_dir / PROTOTYPES_FILE, out_dir / RANGES_FILE
    for path, payload in ((owl_path, owl_bytes), (npz_path, labels_bytes), (prototypes_path, prototypes_bytes),
                          (ranges_path, npz_bytes(ranges))):
        with tempfile.NamedTemporaryFile(dir=out_dir, delete=False, suffix=".tmp") as handle:
            handle.write(payload)
        Path(handle.name).chmod(0o644)
        Path(handle.name).replace(path)
    return owl_path, npz_path, prototypes_path, ranges_path


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m knowledge.build_ontology", description=__doc__.splitlines()[0])
    parser.add_argument("--source", type=Path, default=PACKAGE_DIR / SOURCE_FILE)
    parser.add_argument("--out-dir", type=Path, default=PACKAGE_DIR)
    parser.add_argument("--check", action="store_true", help="only check the shipped files are up to date")
    args = parser.parse_args(argv)
    try:
        if args.check:
            with tempfile.TemporaryDirectory() as tmp:
                owl_path, npz_path, prototypes_path, ranges_path = build(args.source, Path(tmp))
                stale = []
                if owl_path.read_bytes() != (args.out_dir / ONTOLOGY_FILE).read_bytes():
                    stale.append(ONTOLOGY_FILE)
                # BLAS may round the last bit differently with another thread count: compare
                # the vectors (and the classifier fitted to them) with a tolerance, the texts exactly.
                for fresh_path, name in ((npz_path, VECTORS_FILE), (prototypes_path, PROTOTYPES_FILE)):
                    shipped_path = args.out_dir / name
                    if not shipped_path.is_file():
                        stale.append(name)
                        continue
                    with np.load(fresh_path) as fresh, np.load(shipped_path) as shipped:
                        if set(fresh.files) != set(shipped.files) or any(
                            list(fresh[k]) != list(shipped[k]) for k in fresh.files if k not in _TOLERANCES
                        ) or not all(np.allclose(fresh[k], shipped[k], atol=atol)
                                     for k, atol in _TOLERANCES.items() if k in fresh.files):
                            stale.append(name)
                shipped_ranges = encoder_ranges.load(args.out_dir / RANGES_FILE)
                fresh_ranges = encoder_ranges.load(ranges_path)
                if shipped_ranges is None or fresh_ranges is None or set(shipped_ranges) != set(fresh_ranges) or not all(
                    np.allclose(fresh_ranges[k], shipped_ranges[k], rtol=_RANGE_TOLERANCE) for k in fresh_ranges
                ):
                    stale.append(RANGES_FILE)
            if stale:
                print(f"out of date: {', '.join(stale)}; run python -m knowledge.build_ontology", file=sys.stderr)
                return 1
            print(f"{ONTOLOGY_FILE}, {VECTORS_FILE}, {PROTOTYPES_FILE} and {RANGES_FILE} are up to date")
            return 0
        classes = read_source(args.source)
        owl_path, npz_path, prototypes_path, ranges_path = build(args.source, args.out_dir)
    except SourceError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    kinds = {kind: sum(1 for c in classes if c.kind == kind) for kind in _SECTIONS.values()}
    prototypes = len(prototype_rows(classes, read_statements(args.source))[0])
    print(f"wrote {owl_path} ({kinds}), {npz_path} ({len(label_texts(classes))} labels), "
          f"{prototypes_path} ({prototypes} prototype sentences) and {ranges_path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
