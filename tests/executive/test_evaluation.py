"""errand eval: suite validation, job expansion, the figures, and one tiny suite run serially, in
two worker processes and on a local Ray instance, giving the same rows."""

from __future__ import annotations

import importlib.util
import json
import sys
from pathlib import Path
from typing import Any

import pytest

from executive.cli import main
from executive.evaluation import EvalRun
from executive.evaluation_report import strategy_summary, summary_text
from executive.evaluation_suite import SuiteError, expand_jobs, load_suite, parse_suite, without_target

REPO = Path(__file__).resolve().parents[2]
TIMING_FIELDS = ("wall_s", "setup_s", "worker")


def write_suite(folder: Path, text: str, name: str = "suite.yaml") -> Path:
    path = folder / name
    path.write_text(text)
    return path


def eval_cli(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    code = main(["eval", *argv])
    captured = capsys.readouterr()
    return code, captured.out, captured.err


# ------------------------------------------------------------------------------ validation


BAD_SUITES = [
    ("worlds: [seed_apartment]\ncommands: [go to the kitchen]\nstratgies: [errand]\n",
     "stratgies", "did you mean 'strategies'"),
    ("worlds: [seed_apartment]\ncommands: [go to the kitchen]\nseeds: '0'\n", "seeds", "expected a list"),
    ("worlds: [seed_apartment]\ncommands: [go to the kitchen]\nseeds: [0, true]\n", "seeds[1]", "integer"),
    ("worlds: [seed_apartmnt]\ncommands: [go to the kitchen]\n", "worlds[0]", "did you mean 'seed_apartment'"),
    ("worlds: [seed_apartment]\ncommands: [go to the kitchen]\nstrategies: [errand, nearst]\n",
     "strategies[1]", "did you mean 'nearest'"),
    ("worlds: [seed_apartment]\ncommands: [go to the kitchen]\ndetector: yolo\n", "detector", "oracle"),
    ("worlds: [seed_apartment]\ncommands: [go to the kitchen]\nmax_sim_time_s: -5\n", "max_sim_time_s", "positive"),
    ("worlds: [seed_apartment]\ncommands: [{search_targets: {tables: [table_z]}}]\n",
     "commands[0].search_targets.tables[0]", "no furniture 'table_z'"),
    ("worlds: [seed_apartment]\ncommands: [{search_targets: {per_table: 0}}]\n",
     "commands[0].search_targets.per_table", ">= 1"),
    ("worlds: [seed_apartment]\ncommands: [{search_targets: {condition: hidden}}]\n",
     "commands[0].search_targets.condition", "unseen"),
    ("worlds: [seed_apartment]\ncommands: [42]\n", "commands[0]", "command string"),
    ("worlds: [seed_apartment]\nlevels: {5: [go to the kitchen]}\n", "levels.5", "command level"),
    ("worlds: [seed_apartment]\n", "commands", "no commands"),
    ("commands: [go to the kitchen]\n", "", "missing 'worlds'"),
    ("worlds: [seed_apartment\ncommands: [x]\n", "", "not valid YAML at line"),
    ("- just a list\n", "", "expected a mapping"),
]


@pytest.mark.parametrize(("text", "field", "expected"), BAD_SUITES, ids=[b[1] or b[2] for b in BAD_SUITES])
def test_a_bad_suite_is_one_message_naming_file_and_field(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], text: str, field: str, expected: str
) -> None:
    path = write_suite(tmp_path, text)
    code, out, err = eval_cli(capsys, str(path))
    assert code == 2
    assert out == ""
    assert err.startswith(f"errand: {path}: {field + ': ' if field else ''}"), err
    assert expected in err
    assert "Traceback" not in err and len(err.strip().splitlines()) == 1


def test_a_missing_suite_file_and_a_bad_option_are_bad_input(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, _, err = eval_cli(capsys, str(tmp_path / "nope.yaml"))
    assert code == 2 and "cannot read the suite file" in err
    path = write_suite(tmp_path, "worlds: [seed_apartment]\ncommands: [go to the kitchen]\n")
    code, _, err = eval_cli(capsys, str(path), "--strategies", "greedy")
    assert code == 2 and "unknown strategy 'greedy'" in err


def test_a_command_errand_cannot_run_is_bad_input_before_anything_runs(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = write_suite(tmp_path, "worlds: [seed_apartment]\ndetector: oracle\n"
                                 "commands: [go to the kitchen, sing a song]\n")
    code, out, err = eval_cli(capsys, str(path))
    assert code == 2 and out == ""
    assert err.startswith(f"errand: {path}: commands[1]: 'sing a song'"), err


def test_world_files_are_found_beside_the_suite(tmp_path: Path) -> None:
    from sim.world_file import embedded_world_text

    (tmp_path / "worlds").mkdir()
    (tmp_path / "worlds" / "flat.yaml").write_text(embedded_world_text("seed_apartment"))
    suite = load_suite(write_suite(tmp_path, "worlds: [worlds/flat.yaml]\ncommands: [go to the kitchen]\n"))
    assert suite.worlds == (str(tmp_path / "worlds" / "flat.yaml"),)


# ------------------------------------------------------------------------------ expansion


def test_jobs_are_worlds_by_commands_by_seeds_by_strategies() -> None:
    suite = parse_suite({
        "name": "mix", "worlds": ["seed_apartment"], "detector": "oracle",
        "commands": ["go to the kitchen",
                     {"search_targets": {"tables": ["table_a", "table_c"], "per_table": 2, "seed_per_target": True}}],
        "levels": {4: ["I am thirsty"]},
        "strategies": ["errand", "random"], "seeds": [0, 10], "max_sim_time_s": 60,
    }, file="mix.yaml")
    jobs = expand_jobs(suite)
    assert len(jobs) == (1 + 4 + 1) * 2 * 2
    assert [j.index for j in jobs] == list(range(len(jobs)))
    assert [(j.command, j.seed, j.strategy) for j in jobs[:4]] == [
        ("go to the kitchen", 0, "errand"), ("go to the kitchen", 0, "random"),
        ("go to the kitchen", 10, "errand"), ("go to the kitchen", 10, "random")]
    searches = [j for j in jobs if j.target is not None]
    assert [j.target for j in searches[::4]] == ["hammer", "screwdriver", "pen", "pencil"]
    # seed_per_target: the suite's seed plus the target's index
    assert [j.seed for j in searches if j.strategy == "random"] == [0, 10, 1, 11, 2, 12, 3, 13]
    assert {j.condition for j in searches} == {"unseen"}
    assert {j.field for j in searches} == {"commands[1]"}
    assert [j.command for j in jobs if j.expected_level == 4] == ["I am thirsty"] * 4
    assert {(j.detector, j.max_sim_time_s, j.suite) for j in jobs} == {("oracle", 60.0, "mix")}
    assert len(expand_jobs(suite, strategies=["oracle"])) == 6 * 2


def test_the_search_suite_is_the_benchmarks_protocol() -> None:
    jobs = expand_jobs(load_suite(REPO / "bench" / "suites" / "search.yaml"))
    assert len(jobs) == 20 * 6
    targets = list(dict.fromkeys(j.target for j in jobs))
    assert targets[:4] == ["hammer", "screwdriver", "wrench", "pliers"] and len(targets) == 20
    assert {j.seed for j in jobs if j.target == targets[7]} == {7}
    assert {(j.condition, j.detector) for j in jobs} == {("unseen", "oracle")}


def test_the_unseen_condition_removes_every_sighting_of_the_target() -> None:
    doc = {"objects": [{"label": "stapler"}, {"label": "pen"}],
           "furniture": [{"id": "furn_1", "memory": {"weights": {"stapler": 2.0, "pen": 1.0},
                                                     "history": [{"label": "stapler"}, {"label": "pen"}]}},
                         {"id": "furn_2"}]}
    edited = without_target(doc, "stapler")
    assert edited["objects"] == [{"label": "pen"}]
    assert edited["furniture"][0]["memory"] == {"weights": {"pen": 1.0}, "history": [{"label": "pen"}]}
    assert doc["objects"][0] == {"label": "stapler"}  # the original is left alone


# ------------------------------------------------------------------------------ figures


def search_row(command: str, strategy: str, attempt: int | None, sight: float | None, **extra: Any) -> dict[str, Any]:
    row = {"world": "w", "command": command, "seed": 0, "condition": "unseen", "detector": "oracle",
           "strategy": strategy, "searched": True, "attempt": attempt, "inspected": attempt or 3,
           "time_to_sight_s": sight, "status": "success" if sight else "failure", "sim_time_s": 50.0,
           "path_length_m": 4.0, "wall_s": 1.0, "level": 3, "expected_level": None, "target": None,
           "reason": "", "index": 0, "suite": "s"}
    row.update(extra)
    return row


def test_the_strategy_figures_are_the_benchmarks() -> None:
    rows = [search_row("find a", "oracle", 1, 10.0), search_row("find b", "oracle", 1, 20.0),
            search_row("find a", "nearest", 1, 10.0), search_row("find b", "nearest", 3, 80.0),
            search_row("find c", "nearest", None, None)]
    oracle, nearest = strategy_summary(rows, ["oracle", "nearest"])
    assert (oracle["first_attempt"], oracle["ratio_to_oracle"]) == (1.0, 1.0)
    assert nearest["first_attempt"] == pytest.approx(1 / 3)
    assert (nearest["found"], nearest["searched"], nearest["missions"]) == (2, 3, 3)
    assert nearest["time_s"] == pytest.approx(45.0)
    assert nearest["ratio_to_oracle"] == pytest.approx((1.0 + 4.0) / 2)
    assert nearest["inspected"] == pytest.approx((1 + 3 + 3) / 3)
    text = summary_text(EvalRun(rows=rows, mode="serial", wall_s=3.0), ["oracle", "nearest"])
    assert "nearest" in text and "L3" in text


# ------------------------------------------------------------------------------ running

TINY = """\
name: tiny
worlds: [seed_apartment]
commands: [go to the kitchen, go to the bedroom]
strategies: [errand]
detector: oracle
max_sim_time_s: 120
"""


def rows_without_timings(folder: Path) -> list[dict[str, Any]]:
    rows = [json.loads(line) for line in (folder / "results.jsonl").read_text().splitlines()]
    return [{k: v for k, v in row.items() if k not in TIMING_FIELDS} for row in rows]


@pytest.fixture(scope="module")
def tiny_suite(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return write_suite(tmp_path_factory.mktemp("suite"), TINY)


@pytest.fixture(scope="module")
def serial_rows(tiny_suite: Path, tmp_path_factory: pytest.TempPathFactory) -> list[dict[str, Any]]:
    out = tmp_path_factory.mktemp("serial")
    assert main(["eval", str(tiny_suite), "--out", str(out), "--quiet"]) == 0
    assert sorted(p.name for p in out.iterdir()) == ["mission_time.png", "results.jsonl", "run.json",
                                                     "success_by_level.png", "summary.txt"]
    return rows_without_timings(out)


@pytest.mark.slow
def test_a_tiny_suite_runs_serially(serial_rows: list[dict[str, Any]]) -> None:
    assert [(r["command"], r["status"], r["level"]) for r in serial_rows] == [
        ("go to the kitchen", "success", 1), ("go to the bedroom", "success", 1)]
    assert all(r["sim_time_s"] > 0 and r["path_length_m"] > 0 for r in serial_rows)


@pytest.mark.slow
def test_two_worker_processes_give_the_same_rows(
    tiny_suite: Path, serial_rows: list[dict[str, Any]], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    code, out, err = eval_cli(capsys, str(tiny_suite), "--workers", "2", "--out", str(tmp_path))
    assert code == 0
    assert "2 processes" in out and "[2/2]" in err  # a line per finished job on a non-terminal stderr
    assert rows_without_timings(tmp_path) == serial_rows
    workers = {json.loads(line)["worker"] for line in (tmp_path / "results.jsonl").read_text().splitlines()}
    assert len(workers) == 2


@pytest.mark.slow
@pytest.mark.skipif(importlib.util.find_spec("ray") is None, reason="ray is not installed (pip install 'errand[ray]')")
def test_a_local_ray_instance_gives_the_same_rows(
    tiny_suite: Path, serial_rows: list[dict[str, Any]], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    code, out, _ = eval_cli(capsys, str(tiny_suite), "--ray", "local", "--workers", "2", "--out", str(tmp_path),
                            "--quiet")
    assert code == 0
    assert "ray local, 2 CPUs" in out
    assert rows_without_timings(tmp_path) == serial_rows
    assert json.loads((tmp_path / "run.json").read_text())["ray_start_s"] > 0


def test_without_ray_the_message_says_what_to_install(
    tiny_suite: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.setitem(sys.modules, "ray", None)  # import ray -> ImportError
    code, _, err = eval_cli(capsys, str(tiny_suite), "--ray", "local", "--quiet", "--limit", "1")
    assert code == 2
    assert "errand[ray]" in err and "Traceback" not in err


def test_suite_error_is_bad_input() -> None:
    assert SuiteError("f.yaml", "seeds", "x").exit_code == 2
