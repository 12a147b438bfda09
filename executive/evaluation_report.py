"""The figures of an evaluation: per-strategy and per-level tables, and the PNG plots.

Per strategy (the search measures of DESIGN.md): missions, success share, targets found,
first-attempt success (the first surface inspected held the target), mean surfaces inspected,
mean sim time to first sight, the mean ratio of that time to the ``oracle`` strategy's on the same
query (world, command, seed), mean path and mean wall seconds. The search columns count the
missions that searched. Per level (the parsed request's level): success share overall and per
strategy, mean sim and wall seconds, and how many commands parsed to another level than the
suite's ``levels`` grouping said.

    table = summary_text(run, strategies)
    written = write_plots(run.rows, strategies, Path("out"))
"""

from __future__ import annotations

import io
import math
import statistics
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from executive.atomic import write_bytes_atomic

Row = dict[str, Any]


def _mean(values: Sequence[float]) -> float:
    return statistics.mean(values) if values else float("nan")


def _query(row: Row) -> tuple[Any, ...]:
    return (row["world"], row["command"], row["seed"], row["condition"], row["detector"])


def strategy_summary(rows: Sequence[Row], strategies: Sequence[str]) -> list[dict[str, Any]]:
    oracle_time = {_query(r): r["time_to_sight_s"] for r in rows if r["strategy"] == "oracle"}
    out = []
    for strategy in strategies:
        mine = [r for r in rows if r["strategy"] == strategy]
        searched = [r for r in mine if r["searched"]]
        ok = [r for r in searched if r["time_to_sight_s"] is not None]
        ratios = [r["time_to_sight_s"] / oracle_time[_query(r)] for r in ok if oracle_time.get(_query(r))]
        ran = [r for r in mine if r["sim_time_s"] is not None]
        out.append({
            "strategy": strategy, "missions": len(mine),
            "success": sum(r["status"] == "success" for r in mine) / max(1, len(mine)),
            "errors": sum(r["status"] == "error" for r in mine),
            "searched": len(searched), "found": len(ok),
            "first_attempt": sum(r["attempt"] == 1 for r in searched) / max(1, len(searched)),
            "inspected": _mean([r["inspected"] for r in searched]),
            "time_s": _mean([r["time_to_sight_s"] for r in ok]),
            "ratio_to_oracle": _mean(ratios),
            "path_m": _mean([r["path_length_m"] for r in ran]),
            "sim_s": _mean([r["sim_time_s"] for r in ran]),
            "wall_s": _mean([r["wall_s"] for r in ran]),
        })
    return out


def level_summary(rows: Sequence[Row], strategies: Sequence[str]) -> list[dict[str, Any]]:
    out = []
    for level in sorted({r["level"] for r in rows if r["level"] is not None}):
        mine = [r for r in rows if r["level"] == level]
        ran = [r for r in mine if r["sim_time_s"] is not None]
        per_strategy = {}
        for strategy in strategies:
            theirs = [r for r in mine if r["strategy"] == strategy]
            per_strategy[strategy] = (sum(r["status"] == "success" for r in theirs) / len(theirs)) if theirs else None
        out.append({
            "level": level, "missions": len(mine),
            "success": sum(r["status"] == "success" for r in mine) / len(mine),
            "by_strategy": per_strategy,
            "sim_s": _mean([r["sim_time_s"] for r in ran]), "wall_s": _mean([r["wall_s"] for r in ran]),
            "level_mismatch": sum(r["expected_level"] is not None and r["expected_level"] != level for r in mine),
        })
    return out


def world_summary(rows: Sequence[Row]) -> list[dict[str, Any]]:
    out = []
    for world in dict.fromkeys(r["world"] for r in rows):
        mine = [r for r in rows if r["world"] == world]
        out.append({"world": world, "missions": len(mine),
                    "success": sum(r["status"] == "success" for r in mine) / len(mine)})
    return out


def _num(value: float | None, width: int, digits: int) -> str:
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return f"{'-':>{width}s}"
    return f"{value:{width}.{digits}f}"


def summary_text(run: Any, strategies: Sequence[str], *, title: str = "") -> str:
    """The tables as text (``run`` is an ``evaluation.EvalRun``)."""
    rows = run.rows
    lines = []
    worlds = list(dict.fromkeys(r["world"] for r in rows))
    detectors = ", ".join(dict.fromkeys(r["detector"] for r in rows))
    load = (f"; load average {run.load_before[0]:.2f} before, {run.load_after[0]:.2f} after"
            if run.load_before and run.load_after else "")
    ray_start = f", Ray's start {run.extra['ray_start_s']:.0f} s of it" if run.extra.get("ray_start_s") else ""
    lines.append(f"{title or (rows[0]['suite'] if rows else 'suite')}: {len(rows)} missions on "
                 f"{', '.join(worlds)}, detector {detectors}, in {run.wall_s:.0f} s wall ({run.mode}{ray_start}){load}")
    summary = strategy_summary(rows, strategies)
    lines.append("")
    lines.append(f"{'strategy':9s} {'missions':>8s} {'success':>7s} {'found':>7s} {'first':>6s} {'inspected':>9s} "
                 f"{'sight_s':>8s} {'/oracle':>8s} {'path_m':>7s} {'sim_s':>7s} {'wall_s':>7s}")
    for s in summary:
        searching = s["searched"] > 0
        found = f"{s['found']:>3d}/{s['searched']:<3d}" if searching else f"{'-':>7s}"
        lines.append(
            f"{s['strategy']:9s} {s['missions']:8d} {s['success']:7.2f} {found} "
            f"{_num(s['first_attempt'] if searching else None, 6, 2)} {_num(s['inspected'], 9, 1)} "
            f"{_num(s['time_s'], 8, 1)} {_num(s['ratio_to_oracle'], 8, 2)} {_num(s['path_m'], 7, 1)} "
            f"{_num(s['sim_s'], 7, 1)} {_num(s['wall_s'], 7, 2)}")
    levels = level_summary(rows, strategies)
    if levels:
        lines.append("")
        shown = [s for s in strategies if any(level["by_strategy"][s] is not None for level in levels)]
        head = " ".join(f"{s:>8s}" for s in shown) if len(shown) > 1 else ""
        mismatch = any(r["expected_level"] is not None for r in rows)
        lines.append(f"{'level':6s} {'missions':>8s} {'success':>7s} {'sim_s':>7s} {'wall_s':>7s}"
                     + (f" {head}" if head else "") + (f" {'other level':>11s}" if mismatch else ""))
        for level in levels:
            cells = " ".join(_num(level["by_strategy"][s], 8, 2) for s in shown) if head else ""
            lines.append(f"L{level['level']:<5d} {level['missions']:8d} {level['success']:7.2f} "
                         f"{_num(level['sim_s'], 7, 1)} {_num(level['wall_s'], 7, 2)}"
                         + (f" {cells}" if cells else "") + (f" {level['level_mismatch']:11d}" if mismatch else ""))
    if len(worlds) > 1:
        lines.append("")
        lines.append(f"{'world':24s} {'missions':>8s} {'success':>7s}")
        for w in world_summary(rows):
            lines.append(f"{w['world'][-24:]:24s} {w['missions']:8d} {w['success']:7.2f}")
    broken = [r for r in rows if r["status"] == "error"]
    if broken:
        lines.append("")
        lines.append(f"{len(broken)} job(s) broke:")
        for r in broken[:10]:
            lines.append(f"  #{r['index']} {r['command']!r} ({r['strategy']}, seed {r['seed']}): {r['reason']}")
    return "\n".join(lines) + "\n"


def row_line(row: Row, done: int, total: int) -> str:
    """One finished job, for a log (a non-terminal stderr)."""
    what = row["target"] or row["command"]
    sight = f"{row['time_to_sight_s']:7.1f}" if row["time_to_sight_s"] is not None else "      -"
    wall = f"{row['wall_s']:6.2f}" if row["wall_s"] is not None else "     -"
    return (f"[{done:>{len(str(total))}d}/{total}] {what[:28]:28s} {row['strategy']:9s} {row['status']:8s} "
            f"attempt {row['attempt'] or '-':>2} inspected {row['inspected']:2d} sight {sight} s wall {wall} s")


# ------------------------------------------------------------------------------ plots


def write_plots(rows: Sequence[Row], strategies: Sequence[str], folder: Path) -> list[Path]:
    """success_by_attempt.png and time_to_sight.png (when missions searched), mission_time.png,
    success_by_level.png; only those with data."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    written: list[Path] = []

    def save(fig: Any, name: str) -> None:
        fig.tight_layout()
        buffer = io.BytesIO()
        fig.savefig(buffer, format="png", dpi=120)
        plt.close(fig)
        write_bytes_atomic(folder / name, buffer.getvalue())
        written.append(folder / name)

    searched = [r for r in rows if r["searched"]]
    if searched:
        fig, ax = plt.subplots(figsize=(6, 4))
        most = max((r["inspected"] for r in searched), default=1) or 1
        for strategy in strategies:
            mine = [r for r in searched if r["strategy"] == strategy]
            if not mine:
                continue
            share = [sum(1 for r in mine if r["attempt"] is not None and r["attempt"] <= k) / len(mine)
                     for k in range(1, most + 1)]
            ax.plot(range(1, most + 1), share, marker="o", label=strategy)
        ax.set_xlabel("surfaces inspected")
        ax.xaxis.get_major_locator().set_params(integer=True)
        ax.set_ylabel("share of targets found")
        ax.set_title("Success by attempt")
        ax.grid(alpha=0.3)
        ax.legend()
        save(fig, "success_by_attempt.png")
        _boxplot(plt, [(s, [r["time_to_sight_s"] for r in searched
                            if r["strategy"] == s and r["time_to_sight_s"] is not None]) for s in strategies],
                 "sim time to first sight (s)", "Time to first sight", save, "time_to_sight.png")
    _boxplot(plt, [(s, [r["sim_time_s"] for r in rows if r["strategy"] == s and r["sim_time_s"] is not None])
                   for s in strategies], "mission sim time (s)", "Mission time", save, "mission_time.png")
    levels = level_summary(rows, strategies)
    if levels:
        fig, ax = plt.subplots(figsize=(6, 4))
        shown = [s for s in strategies if any(level["by_strategy"][s] is not None for level in levels)]
        width = 0.8 / max(1, len(shown))
        for k, strategy in enumerate(shown):
            xs = [i + (k - (len(shown) - 1) / 2) * width for i in range(len(levels))]
            ys = [level["by_strategy"][strategy] or 0.0 for level in levels]
            ax.bar(xs, ys, width=width, label=strategy)
        ax.set_xticks(range(len(levels)), [f"L{level['level']}" for level in levels])
        ax.set_ylim(0, 1.05)
        ax.set_ylabel("success share")
        ax.set_title("Success per level")
        ax.grid(alpha=0.3, axis="y")
        if len(shown) > 1:  # below the axes: at 1.0 the bars reach the top
            ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.1), ncols=min(len(shown), 6), fontsize="small")
        save(fig, "success_by_level.png")
    return written


def _boxplot(plt: Any, series: list[tuple[str, list[float]]], ylabel: str, title: str, save: Any, name: str) -> None:
    series = [(label, values) for label, values in series if values]
    if not series:
        return
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.boxplot([values for _, values in series], tick_labels=[label for label, _ in series])
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(alpha=0.3, axis="y")
    save(fig, name)
