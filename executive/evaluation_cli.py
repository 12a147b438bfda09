"""`errand eval`: its arguments (stdlib imports only: the CLI builds every parser at start).

    errand eval SUITE.yaml [--workers N] [--ray ADDRESS] [--out DIR] [--strategies S ...]
                           [--limit N] [--dry-run] [--quiet]

The suite's schema is in ``executive.evaluation``. The summary table goes to stdout; progress
(a bar on a terminal, a line per finished job otherwise) to stderr. ``--out DIR`` gets
``results.jsonl`` (rewritten atomically after every job, so an interrupted run keeps its rows),
``summary.txt``, ``run.json`` (mode, wall time, load average) and the PNG plots. Exit 0 when the
suite ran, however its missions ended; 2 for a bad suite, option or missing Ray.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from executive.errors import UserInputError


def _positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected at least 1, got {value}")
    return value


def configure(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("suite", help="a suite file (YAML): worlds, commands, strategies, seeds")
    parser.add_argument("--workers", type=_positive_int, default=None, metavar="N",
                        help="run jobs in N worker processes (default 1: in this process); with --ray local, "
                        "the local instance's CPUs (default: all cores)")
    parser.add_argument("--ray", metavar="ADDRESS", default=None,
                        help='run jobs as Ray tasks: "local" starts a local instance, anything else is a '
                        'cluster address ("auto", "ray://HOST:10001"); needs errand[ray]')
    parser.add_argument("--out", default=None, metavar="DIR", help="folder for results.jsonl, summary.txt, run.json and the plots")
    parser.add_argument("--strategies", nargs="+", default=None, metavar="S",
                        help="run these strategies instead of the suite's (e.g. a quicker subset)")
    parser.add_argument("--limit", type=_positive_int, default=None, metavar="N", help="run only the first N jobs")
    parser.add_argument("--dry-run", action="store_true", help="check the suite, list its jobs and exit")
    parser.add_argument("--quiet", action="store_true", help="no progress on stderr")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from executive.atomic import write_text_atomic
    from executive.evaluation import run_jobs
    from executive.evaluation_report import row_line, summary_text, write_plots
    from executive.evaluation_suite import STRATEGIES, check_commands, expand_jobs, load_suite

    suite = load_suite(args.suite)
    if args.ray is not None:
        from executive.evaluation import require_ray

        require_ray()  # before minutes of parsing and map building
    strategies = list(args.strategies or suite.strategies)
    for name in strategies:
        if name not in STRATEGIES:
            raise UserInputError(f"--strategies: unknown strategy {name!r}; expected one of: {', '.join(STRATEGIES)}")
    jobs = expand_jobs(suite, strategies=strategies)
    if args.limit is not None:
        jobs = jobs[: args.limit]
    levels = check_commands(suite, jobs)
    if args.dry_run:
        for job in jobs:
            print(f"{job.index:4d} {job.world} L{levels[(job.world, job.command)]} {job.command!r} "
                  f"{job.strategy} seed {job.seed}" + (f" ({job.condition})" if job.condition else ""))
        print(f"{len(jobs)} jobs", file=sys.stderr)
        return 0
    out = Path(args.out) if args.out else None
    if out is not None:
        try:
            out.mkdir(parents=True, exist_ok=True)
        except OSError as error:
            raise UserInputError(f"--out {out}: cannot create the folder ({error})") from None
    workers = args.workers
    if workers is not None and args.ray is None:
        workers = min(workers, len(jobs))  # no idle processes to start
    bundles = _bundles(jobs, quiet=args.quiet)
    rows: list[dict[str, Any]] = []

    def keep(row: dict[str, Any]) -> None:
        rows.append(row)
        if out is not None:
            write_text_atomic(out / "results.jsonl", _jsonl(sorted(rows, key=lambda r: r["index"])))

    with _Progress(len(jobs), suite.name, quiet=args.quiet, line=row_line) as progress:
        def on_row(row: dict[str, Any]) -> None:
            keep(row)
            progress.advance(row)

        result = run_jobs(jobs, bundles, workers=workers, ray_address=args.ray, on_row=on_row)
    table = summary_text(result, strategies, title=suite.name)
    sys.stdout.write(table)
    sys.stdout.flush()
    if out is not None:
        write_text_atomic(out / "results.jsonl", _jsonl(result.rows))
        write_text_atomic(out / "summary.txt", table)
        info = {"suite": suite.name, "file": suite.file, "strategies": strategies, **result.info()}
        write_text_atomic(out / "run.json", json.dumps(info, indent=2) + "\n")
        for path in write_plots(result.rows, strategies, out):
            print(path, file=sys.stderr)
    return 0


def _jsonl(rows: list[dict[str, Any]]) -> str:
    return "".join(json.dumps(row) + "\n" for row in rows)


def _bundles(jobs: list[Any], *, quiet: bool) -> Any:
    """The maps, built here (with the usual progress line) when a world has none cached yet."""
    from executive.evaluation import prepare_bundles
    from executive.progress import ProgressLine

    line = None if quiet else ProgressLine()
    try:
        return prepare_bundles(jobs, progress=line)
    finally:
        if line is not None:
            line.close()


class _Progress:
    """A rich progress bar when stderr is a terminal, else one line per finished job."""

    def __init__(self, total: int, name: str, *, quiet: bool, line: Any) -> None:
        self.total = total
        self.done = 0
        self.quiet = quiet
        self.line = line
        self.bar: Any = None
        self.task: Any = None
        if not quiet and sys.stderr.isatty():
            from rich.console import Console
            from rich.progress import (BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn,
                                       TimeRemainingColumn)

            self.bar = Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(),
                                TimeElapsedColumn(), TextColumn("eta"), TimeRemainingColumn(),
                                console=Console(stderr=True))
            self.task = self.bar.add_task(name, total=total)

    def __enter__(self) -> _Progress:
        if self.bar is not None:
            self.bar.start()
        return self

    def __exit__(self, *exc: object) -> None:
        if self.bar is not None:
            self.bar.stop()

    def advance(self, row: dict[str, Any]) -> None:
        self.done += 1
        if self.quiet:
            return
        text = self.line(row, self.done, self.total)
        if self.bar is not None:
            self.bar.console.print(text, markup=False, highlight=False)
            self.bar.advance(self.task)
        else:
            print(text, file=sys.stderr, flush=True)
