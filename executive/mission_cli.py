"""`errand mission FILE.yaml [FILE.yaml ...] [--report R.json] [--dump-dir D]`.

Runs each mission file's steps in one persistent session (faults injected), prints a pytest-like
table, and exits 0 when every expectation held, 1 when one failed, 2 when a file is bad (every
file is checked before anything runs). Stdlib imports only at the top: the CLI builds every
parser at start.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from executive.mission_script import MissionReport, StepReport


def configure(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("files", nargs="+", metavar="FILE.yaml", help="mission files (missions/*.yaml)")
    parser.add_argument("--report", default=None, metavar="R.json",
                        help="write every step's result object, checks and fault events here (JSON)")
    parser.add_argument("--dump-dir", default=None, metavar="D",
                        help="per step: tree.svg, snapshots.txt, events.jsonl, result.json and faults.jsonl in "
                        "D/step_N/ (D/<file name>/step_N/ with several files)")
    parser.add_argument("--detector", default=None, choices=["cnn", "oracle"],
                        help="overrides the files' detector (default: the file's, else $ERRAND_DETECTOR, else cnn)")
    parser.add_argument("--quiet", action="store_true", help="no progress line on stderr")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from executive.atomic import write_text_atomic
    from executive.errors import UserInputError
    from executive.mission_script import (
        load_mission,
        mission_header,
        render_summary,
        report_json,
        run_mission_file,
        step_line,
    )
    from executive.progress import ProgressLine

    missions = [load_mission(path) for path in args.files]  # all checked before any runs
    folders = _dump_folders(args.dump_dir, [m.file for m in missions])
    started = time.perf_counter()
    reports = []
    for mission, dump_dir in zip(missions, folders):
        progress = None if args.quiet else ProgressLine()
        header_shown = False

        def on_step(report: MissionReport, step: StepReport, progress: Any = progress) -> None:
            nonlocal header_shown
            if progress is not None:
                progress.close()
            if not header_shown:
                print(mission_header(report.mission, report.detector))
                header_shown = True
            print(step_line(step), flush=True)

        try:
            reports.append(run_mission_file(mission, dump_dir=dump_dir, detector=args.detector, progress=progress,
                                            on_step=on_step))
        finally:
            if progress is not None:
                progress.close()
        if reports[-1].interrupted:
            break
    wall = time.perf_counter() - started
    print(render_summary(reports, wall_time_s=wall))
    if args.report:  # also after Ctrl-C: what ran is reported
        try:
            write_text_atomic(args.report, json.dumps(report_json(reports, wall_time_s=wall), indent=2) + "\n")
        except OSError as error:
            raise UserInputError(f"cannot write the report {args.report}: {error}") from None
        print(f"report: {args.report}", file=sys.stderr)
    if reports and reports[-1].interrupted:
        print("errand: interrupted", file=sys.stderr)
        return 130
    return 0 if all(r.passed for r in reports) else 1


def _dump_folders(dump_dir: str | None, files: list[str]) -> list[Path | None]:
    """D itself for one file; D/<file name> for several (x, x_2, ... when two share a name)."""
    if dump_dir is None:
        return [None] * len(files)
    if len(files) == 1:
        return [Path(dump_dir)]
    used: dict[str, int] = {}
    folders: list[Path | None] = []
    for file in files:
        stem = Path(file).stem
        used[stem] = used.get(stem, 0) + 1
        folders.append(Path(dump_dir) / (stem if used[stem] == 1 else f"{stem}_{used[stem]}"))
    return folders
