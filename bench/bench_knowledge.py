"""Knowledge speed: load time in a fresh process, resolve latency, encoder load and grounding.

Usage:
    PYTHONPATH=. .venv/bin/python bench/bench_knowledge.py [--repeat 3] [--json]

Targets: HouseholdKnowledge.load() < 1.5 s in a fresh process (without importing torch or
sentence-transformers); resolve() of a known label < 0.1 ms; of an unknown term < 15 ms after the
model is loaded; model load < 1.5 s. Wall times on a shared 2-core machine are noisy: the
figures are medians of ``--repeat`` runs.
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import time

FRESH_LOAD = """
import sys, time
t = time.perf_counter()
from knowledge.household_knowledge import HouseholdKnowledge
k = HouseholdKnowledge.load()
load = time.perf_counter() - t
t = time.perf_counter()
k.resolve("pringles crisps jar")
first_unknown = time.perf_counter() - t
print(load, first_unknown, int("torch" in sys.modules), int("sentence_transformers" in sys.modules))
"""

KNOWN = ["refrigerator", "couch", "coke", "stapler", "lounge", "bedside table", "nightstand", "glasses",
         "knives", "the kitchen", "my mug", "thirsty", "something to drink", "a glass of water"]
UNKNOWN = ["dubbelfris", "spatula", "paper towel", "napkin", "blanket", "ruler", "kitchen roll", "beer",
           "doritos", "fanta", "toilet paper", "screw", "vase", "sparkling water", "laptop charger"]
EXAMPLES = ["refrigerator", "couch", "coke", "pringles", "stapler", "dubbelfris", "lounge", "bedside table",
            "nightstand", "glasses", "knives"]


def _median_ms(samples: list[float]) -> float:
    return round(statistics.median(samples) * 1000.0, 4)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)

    fresh = []
    for _ in range(args.repeat):
        out = subprocess.run([sys.executable, "-c", FRESH_LOAD], capture_output=True, text=True, check=True)
        load_s, unknown_s, torch_loaded, st_loaded = out.stdout.split()
        fresh.append((float(load_s), float(unknown_s), torch_loaded == "1", st_loaded == "1"))

    from knowledge.embeddings import MiniLMEncoder
    from knowledge.household_knowledge import HouseholdKnowledge

    knowledge = HouseholdKnowledge.load()
    model_loads = []
    for _ in range(args.repeat):
        started = time.perf_counter()
        MiniLMEncoder.load()
        model_loads.append(time.perf_counter() - started)

    known = []
    for _ in range(200):
        for term in KNOWN:
            started = time.perf_counter()
            knowledge.resolve(term)
            known.append(time.perf_counter() - started)
    uncached = []
    for _ in range(50):
        for term in KNOWN:
            knowledge._resolve_cache.clear()  # noqa: SLF001 - measure the lookup, not the cache
            started = time.perf_counter()
            knowledge.resolve(term)
            uncached.append(time.perf_counter() - started)
    knowledge.resolve("warm the encoder up")
    unknown = []
    for index, term in enumerate(UNKNOWN * args.repeat):
        started = time.perf_counter()
        knowledge.resolve(f"{term} {index}")  # a fresh string each time: no cache hits
        unknown.append(time.perf_counter() - started)
    report = {
        "fresh_load_s": round(statistics.median(f[0] for f in fresh), 3),
        "fresh_first_unknown_resolve_s": round(statistics.median(f[1] for f in fresh), 3),
        "torch_imported_by_load": any(f[2] for f in fresh),
        "sentence_transformers_imported_by_load": any(f[3] for f in fresh),
        "model_load_s": round(statistics.median(model_loads), 3),
        "resolve_known_median_ms": _median_ms(known),
        "resolve_known_p99_ms": round(sorted(known)[int(len(known) * 0.99)] * 1000.0, 4),
        "resolve_known_uncached_median_ms": _median_ms(uncached),
        "resolve_known_uncached_p99_ms": round(sorted(uncached)[int(len(uncached) * 0.99)] * 1000.0, 4),
        "resolve_unknown_median_ms": _median_ms(unknown),
        "resolve_unknown_max_ms": round(max(unknown) * 1000.0, 2),
        "ontology": {
            kind: len(knowledge.ontology.of_kind(kind)) for kind in ("room", "furniture", "object", "category", "need")
        },
        "labels": len(knowledge.labels()),
        "examples": {
            term: [g.kind, g.ontology_class, round(g.score, 3), [list(n) for n in g.nearest[:3]]]
            for term, g in ((t, knowledge.resolve(t)) for t in EXAMPLES)
        },
    }
    if args.json:
        print(json.dumps(report))
    else:
        for key, value in report.items():
            print(f"{key}: {value}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
