"""Language benchmark: per-level accuracy, rejection accuracy, parse latency and load time.

    python bench/bench_language.py                      # the real knowledge (knowledge/)
    python bench/bench_language.py --fake               # tests/knowledge/fake_knowledge.py
    python bench/bench_language.py --split dev --show-failures
    python bench/bench_language.py --runs 3             # latency also as the best of 3 cold runs

A command counts as right when level, steps, object, location and need all match the corpus
(bench/language_corpus.yaml); a bad command when it is rejected with the expected code. Failures
are listed for the splits asked for with --show-failures (the holdout splits are not for tuning;
holdout2 was written before the need-situation reading was tuned; holdout3 to holdout10 were
written blind by other authors and measured before their failures were studied, see the corpus
comments). --split takes one split, a comma-separated list ("dev,holdout") or "all".

Latency is of each command's first parse after load (nothing about it cached). A busy virtual
machine adds pauses of tens of milliseconds to a few commands of any run; --runs N repeats the
timing in N - 1 fresh processes, one after the other, and also reports each command's best of
the N cold parses, which keeps what the command costs and drops most of what the machine did.
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from executive.errors import CommandError  # noqa: E402
from executive.requests import ParsedRequest  # noqa: E402


def expand_steps(macro: str, knowledge) -> list[tuple[str, str]]:
    """The corpus' step macros (see the corpus header) as (action, target) pairs."""
    steps: list[tuple[str, str]] = []
    for item in (s.strip() for s in macro.split(",")):
        verb, _, rest = item.partition(" ")
        if verb == "nav":
            steps.append(("navigate", rest))
            continue
        if verb == "need":
            objects = knowledge.objects_for_need(rest)
            rest, verb = (objects[0][0] if objects else "?"), "bring"
        target, _, destination = (part.strip() for part in rest.partition(">"))
        chain = {"find": 2, "take": 3, "bring": 4}.get(verb)
        if chain is None:
            steps.append((verb, rest))
            continue
        for action in ("search", "approach", "grasp_ready", "return")[:chain]:
            steps.append((action, (destination or "user") if action == "return" else target))
    return steps


def check(entry: dict, result: ParsedRequest | CommandError, knowledge) -> str | None:
    """None when right, else what was wrong."""
    if "reject" in entry:
        if isinstance(result, CommandError):
            return None if result.code == entry["reject"] else f"rejected {result.code}, expected {entry['reject']}"
        return f"accepted (level {result.level}), expected rejection {entry['reject']}"
    if isinstance(result, CommandError):
        return f"rejected {result.code}: {result.message}"
    problems = []
    expected_steps = expand_steps(entry["steps"], knowledge)
    got_steps = [(s.action, s.target) for s in result.steps]
    if result.level != entry["level"]:
        problems.append(f"level {result.level} != {entry['level']}")
    if got_steps != expected_steps:
        problems.append(f"steps {got_steps} != {expected_steps}")
    for key in ("location", "object", "need"):
        if getattr(result, key) != entry.get(key):
            problems.append(f"{key} {getattr(result, key)!r} != {entry.get(key)!r}")
    return "; ".join(problems) or None


def timed_parses(parser, entries: list[dict], knowledge) -> tuple[list[str | None], list[float]]:
    """Each command parsed once, after a warm-up parse: what was wrong with each (``check``) and
    its milliseconds. Checked as it goes, so that ten thousand parse results do not pile up in
    memory for a full garbage collection to walk in the middle of a later parse (20-45 ms: the
    bench's garbage, not the parser's)."""
    parser.parse("warm up the pipeline: go to the kitchen")
    latencies: list[float] = []
    problems: list[str | None] = []
    for entry in entries:
        t0 = time.perf_counter()
        try:
            result: ParsedRequest | CommandError = parser.parse(entry["text"])
        except CommandError as error:
            result = error
        latencies.append((time.perf_counter() - t0) * 1000.0)
        problems.append(check(entry, result, knowledge))
    return problems, latencies


def extra_run(args: argparse.Namespace) -> list[float]:
    """The latencies of one more cold run, in a fresh process of this script."""
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "latencies.json"
        command = [sys.executable, __file__, "--corpus", str(args.corpus), "--split", args.split, "--latencies-to", str(out)]
        subprocess.run(command + (["--fake"] if args.fake else []), check=True)
        return json.loads(out.read_text())


def report_latency(title: str, latencies: list[float], entries: list[dict]) -> None:
    lat = sorted(latencies)
    p95 = lat[min(len(lat) - 1, int(0.95 * len(lat)))]
    print(f"{title}: median {statistics.median(lat):.1f} ms, p95 {p95:.1f} ms, max {lat[-1]:.1f} ms "
          f"({len(lat)} commands; {sum(t < 20.0 for t in lat) / len(lat):.1%} under 20 ms)")
    slowest = sorted(zip(latencies, (e["text"] for e in entries)), reverse=True)[:5]
    print("slowest: " + "; ".join(f"{t:.0f} ms {text!r}" for t, text in slowest))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--corpus", type=Path, default=ROOT / "bench" / "language_corpus.yaml")
    ap.add_argument("--fake", action="store_true", help="use the fake knowledge of the tests")
    ap.add_argument("--split", default="all", help="dev, holdout, holdout2, a comma-separated list, or all")
    ap.add_argument("--show-failures", default="dev",
                    help="none, all, or the split(s) whose failures to list (comma-separated)")
    ap.add_argument("--runs", type=int, default=1, help="cold timing runs, each extra one in a fresh process")
    ap.add_argument("--latencies-to", type=Path, help=argparse.SUPPRESS)  # an extra run: time, write, exit
    args = ap.parse_args(argv)
    if args.runs < 1:
        ap.error("--runs must be at least 1")

    started = time.perf_counter()
    if args.fake:
        from tests.knowledge.fake_knowledge import FakeKnowledge

        knowledge = FakeKnowledge()
    else:
        from knowledge.household_knowledge import HouseholdKnowledge

        knowledge = HouseholdKnowledge.load()
    knowledge_s = time.perf_counter() - started
    from knowledge.parser import CommandParser

    parser = CommandParser(knowledge)
    load_s = time.perf_counter() - started

    entries = yaml.safe_load(args.corpus.read_text())["commands"]
    known_splits = list(dict.fromkeys(e["split"] for e in entries))
    wanted = known_splits if args.split == "all" else [s.strip() for s in args.split.split(",")]
    unknown = [s for s in wanted if s not in known_splits]
    if unknown:
        ap.error(f"unknown split(s) {unknown}; the corpus has {known_splits}")
    entries = [e for e in entries if e["split"] in wanted]
    show = set(known_splits) if args.show_failures == "all" else {s.strip() for s in args.show_failures.split(",")}
    problems, latencies = timed_parses(parser, entries, knowledge)
    if args.latencies_to is not None:
        args.latencies_to.write_text(json.dumps(latencies))
        return 0
    runs = [latencies] + [extra_run(args) for _ in range(args.runs - 1)]

    table: dict[tuple[str, str], list[int]] = {}
    failures: list[tuple[str, dict, str]] = []
    for entry, problem in zip(entries, problems):
        group = "reject" if "reject" in entry else f"L{entry['level']}"
        for split in (entry["split"], "all"):
            cell = table.setdefault((group, split), [0, 0])
            cell[0] += problem is None
            cell[1] += 1
        if problem is not None:
            failures.append((entry["split"], entry, problem))

    splits = wanted + (["all"] if len(wanted) > 1 else [])
    print(f"{'group':8}" + "".join(f"{s:>18}" for s in splits))
    for group in ("L1", "L2", "L3", "L4", "reject"):
        row = f"{group:8}"
        for split in splits:
            ok, n = table.get((group, split), [0, 0])
            row += f"{ok:>6}/{n:<4}{(100.0 * ok / n if n else 0):6.1f}%" if n else f"{'-':>18}"
        print(row)
    print()
    report_latency("parse latency", latencies, entries)
    if len(runs) > 1:
        report_latency(f"best of {len(runs)} cold runs", [min(times) for times in zip(*runs)], entries)
    print(f"load: knowledge {knowledge_s:.2f} s, knowledge + parser {load_s:.2f} s")
    shown = [f for f in failures if f[0] in show]
    if shown:
        print(f"\nfailures ({args.show_failures}):")
        for split, entry, problem in shown:
            print(f"  [{split}] {entry['text']!r}: {problem}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
