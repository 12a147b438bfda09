"""Batch evaluation: a suite of worlds x commands x strategies x seeds, run serially, in worker
processes, or as Ray tasks; one JSON-safe row per mission.

    errand eval bench/suites/search.yaml --workers 2 --out /tmp/search
    errand eval bench/suites/smoke.yaml --ray local --workers 2

Suite file (YAML or JSON; ``executive.evaluation_suite`` reads and checks it)::

    schema: errand/eval-suite/v1     # optional
    name: search                     # optional; the file's stem by default
    description: ...                 # optional
    worlds: [seed_apartment]         # embedded world names, or world files relative to the suite file
    commands:                        # command strings, and/or generators:
      - go to the kitchen
      - search_targets:              # "find the X" for object types on tables (the 2018 protocol)
          tables: [table_a, table_b] # furniture ids; default: every furniture of type table, by id
          per_table: 4               # object types from each table, in the world file's order
          condition: unseen          # unseen: the target's own sightings are removed from the map
                                     # (and the surfaces' memory) first; seen: the map as cached
          seed_per_target: true      # the job's seed is seed + the target's index (default false)
    levels:                          # optional: commands grouped by the level they should parse to;
      1: [go to the bedroom]         # rows keep it as expected_level beside the parsed level
      4: [I am thirsty]
    strategies: [errand, nearest]    # default [errand]; errand semantic nearest tsp random oracle
    seeds: [0, 1]                    # default [0]; the session's and the mission's seed
    detector: oracle                 # oracle | cnn; default $ERRAND_DETECTOR, else cnn
    max_sim_time_s: 600              # a mission gives up after this much sim time (default 900)

Jobs are worlds x commands x seeds x strategies, in that nesting. Every mission starts from the
robot's start in a fresh session on the world's cached semantic map (built once, in the parent,
before any job runs, so workers never explore), exactly as ``errand run`` does.

A row (``results.jsonl``, one a line, in job order): ``index, suite, world, command, field,
target, condition, strategy, seed, detector, level, expected_level, searched, status``
("success" | "failure" | "error": the job itself broke), ``reason_code, reason, visited,
inspected`` (surfaces inspected), ``attempt`` (the inspection that found the target, 1-based, or
null), ``found_on, time_to_sight_s, sim_time_s, path_length_m, grasp_ready, ticks, setup_s``
(wall seconds to open the session), ``wall_s`` (wall seconds of the mission) and ``worker``
(host:pid). ``executive.evaluation_report`` makes the summary table and the plots.

Parallel runs use the ``spawn`` start method: MuJoCo's GL context and torch's threads do not
survive ``fork``. Each job carries its world's text and map files, so a Ray worker on another
machine needs errand installed, not the suite's files or the map cache.
"""

from __future__ import annotations

import logging
import os
import socket
import tempfile
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from executive.errors import ErrandError, MissingDependencyError, UserInputError
from executive.evaluation_suite import Job, without_target

log = logging.getLogger(__name__)

RowCallback = Callable[[dict[str, Any]], None]


class WorkerDiedError(ErrandError):
    """A worker process ended without returning its job (a crash in native code, or it was killed)."""

    exit_code = 1
    code = "worker_died"


@dataclass(frozen=True, slots=True)
class MapBundle:
    """A world's text and its cached semantic map's files, shipped with each job."""

    world_file: str  # the world's file name, for messages
    world_source: str  # where the world came from ("embedded:NAME" or a path)
    world_text: str
    map_files: dict[str, bytes]  # map.json, map.yaml, map.pgm

    def world(self) -> Any:
        from sim.world_file import parse_world_text

        return parse_world_text(self.world_text, file=self.world_file, source=self.world_source,
                                json_syntax=self.world_file.endswith(".json"))

    def write(self, folder: Path, *, without: str | None = None) -> Path:
        """The map files in ``folder``; ``without``: the map with that label's sightings removed."""
        import json

        for name, data in self.map_files.items():
            (folder / name).write_bytes(data)
        path = folder / "map.json"
        if without is not None:
            path.write_text(json.dumps(without_target(json.loads(path.read_text()), without)))
        return path


@dataclass(frozen=True, slots=True)
class EvalRun:
    """Every row of a suite, in job order, and how the run went."""

    rows: list[dict[str, Any]]
    mode: str  # "serial", "2 processes", "ray local, 2 CPUs", "ray auto"
    wall_s: float  # the missions, from the first job sent to the last row back
    load_before: tuple[float, float, float] | None = None  # os.getloadavg()
    load_after: tuple[float, float, float] | None = None
    extra: dict[str, Any] = field(default_factory=dict)

    def info(self) -> dict[str, Any]:
        return {"mode": self.mode, "jobs": len(self.rows), "wall_s": round(self.wall_s, 2),
                "load_before": self.load_before, "load_after": self.load_after, **self.extra}


def bundle_key(job: Job) -> str:
    return f"{job.world}|{job.detector}"


def prepare_bundles(jobs: Sequence[Job], *, progress: Any = None) -> dict[str, MapBundle]:
    """One bundle per (world, detector) of the jobs; builds a world's cached map here when it is
    missing, once, rather than in every worker."""
    from executive.mapping import cached_map, world_text
    from sim.world_file import load_world

    bundles: dict[str, MapBundle] = {}
    for job in jobs:
        key = bundle_key(job)
        if key in bundles:
            continue
        world = load_world(job.world)
        map_path = cached_map(world, detector=job.detector, progress=progress)
        files = {p.name: p.read_bytes() for p in sorted(map_path.parent.iterdir())
                 if p.is_file() and p.suffix in (".json", ".yaml", ".pgm")}
        source = str(world.source)
        name = f"{source.removeprefix('embedded:')}.yaml" if source.startswith("embedded:") else Path(source).name
        bundles[key] = MapBundle(world_file=name, world_source=source, world_text=world_text(world), map_files=files)
    return bundles


def run_job(job: Job, bundle: MapBundle) -> dict[str, Any]:
    """Run one job in a fresh session; a job that breaks is a row with status "error", not the end
    of the suite."""
    import sim  # noqa: F401  (sets MUJOCO_GL before mujoco loads)
    from executive.compose import open_session, parse_command, search_oracle
    from executive.execute import execute_request

    row: dict[str, Any] = {
        "index": job.index, "suite": job.suite, "world": job.world, "command": job.command, "field": job.field,
        "target": job.target, "condition": job.condition, "strategy": job.strategy, "seed": job.seed,
        "detector": job.detector, "level": None, "expected_level": job.expected_level, "searched": False,
        "status": "error", "reason_code": "", "reason": "", "visited": [], "inspected": 0, "attempt": None,
        "found_on": None, "time_to_sight_s": None, "sim_time_s": None, "path_length_m": None,
        "grasp_ready": None, "ticks": None, "setup_s": None, "wall_s": None,
        "worker": f"{socket.gethostname()}:{os.getpid()}",
    }
    started = time.perf_counter()
    try:
        with tempfile.TemporaryDirectory(prefix="errand-eval-") as scratch:
            world = bundle.world()
            map_path = bundle.write(Path(scratch), without=job.target if job.condition == "unseen" else None)
            session = open_session(world, map_ref=map_path, seed=job.seed, detector=job.detector)
            request = parse_command(job.command, world)
            row["level"] = request.level
            row["searched"] = any(step.action == "search" for step in request.steps)
            row["setup_s"] = round(time.perf_counter() - started, 2)
            mission_started = time.perf_counter()
            result = execute_request(request, session, strategy=job.strategy, seed=job.seed,
                                     max_sim_time_s=job.max_sim_time_s,
                                     oracle=search_oracle(session) if job.strategy == "oracle" else None)
            row["wall_s"] = round(time.perf_counter() - mission_started, 2)
    except Exception as error:  # noqa: BLE001  (the row says what broke)
        log.exception("job %d (%s, %s) broke", job.index, job.command, job.strategy)
        message = error.message if isinstance(error, ErrandError) else f"{type(error).__name__}: {error}"
        row.update(reason_code="error", reason=message)
        return row
    found = result.get("found")
    visited = list(result.get("visited") or [])
    row.update(
        status=result["status"], reason_code=result.get("reason_code", ""), reason=result.get("reason", ""),
        visited=visited, inspected=len(visited),
        attempt=visited.index(found["support"]) + 1 if found and found["support"] in visited else None,
        found_on=found["support"] if found else None,
        time_to_sight_s=found["sim_time_s"] if found else None,
        sim_time_s=result["sim_time_s"], path_length_m=result["path_length_m"],
        grasp_ready=result.get("grasp_ready"), ticks=result.get("ticks"),
    )
    return row


def run_jobs(
    jobs: Sequence[Job],
    bundles: dict[str, MapBundle],
    *,
    workers: int | None = None,
    ray_address: str | None = None,
    on_row: RowCallback | None = None,
) -> EvalRun:
    """Run every job: serially (``workers`` None or 1), in ``workers`` spawned processes, or as Ray
    tasks (``ray_address``: "local" starts a local instance with ``workers`` CPUs, default all
    cores; anything else is ``ray.init``'s address). ``on_row`` sees each row as it comes back."""
    rows: list[dict[str, Any]] = []

    def collect(row: dict[str, Any]) -> None:
        rows.append(row)
        if on_row is not None:
            on_row(row)

    load_before = _load_average()
    started = time.perf_counter()
    extra: dict[str, Any] = {}
    if ray_address is not None:
        mode, extra["ray_start_s"] = _ray_rows(jobs, bundles, ray_address, workers, collect)
    elif workers is not None and workers > 1:
        mode = f"{workers} processes"
        _pool_rows(jobs, bundles, workers, collect)
    else:
        mode = "serial"
        for job in jobs:
            collect(run_job(job, bundles[bundle_key(job)]))
    wall = time.perf_counter() - started
    rows.sort(key=lambda row: row["index"])
    return EvalRun(rows=rows, mode=mode, wall_s=wall, load_before=load_before, load_after=_load_average(),
                   extra=extra)


def _pool_rows(jobs: Sequence[Job], bundles: dict[str, MapBundle], workers: int, collect: RowCallback) -> None:
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor, as_completed
    from concurrent.futures.process import BrokenProcessPool

    with ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context("spawn")) as pool:
        futures = [pool.submit(run_job, job, bundles[bundle_key(job)]) for job in jobs]
        try:
            for future in as_completed(futures):
                collect(future.result())
        except BrokenProcessPool:
            raise WorkerDiedError("a worker process died without returning its job (a crash in native "
                                  "code, or it was killed); the rows so far are kept") from None
        finally:
            for future in futures:
                future.cancel()


def _ray_rows(jobs: Sequence[Job], bundles: dict[str, MapBundle], address: str, cpus: int | None,
              collect: RowCallback) -> tuple[str, float]:
    """The rows of Ray tasks; the mode and the seconds ``ray.init`` took (part of the wall time)."""
    ray = require_ray()
    if address == "local":
        cpus = cpus or os.cpu_count() or 1
        options: dict[str, Any] = {"num_cpus": cpus}
        mode = f"ray local, {cpus} CPUs"
    else:
        # a remote worker gets the same GL backend, cache and detector default as this process
        env = {k: os.environ[k] for k in ("MUJOCO_GL", "ERRAND_DETECTOR") if k in os.environ}
        options = {"address": address, **({"runtime_env": {"env_vars": env}} if env else {})}
        mode = f"ray {address}"
    started = time.perf_counter()
    try:
        ray.init(include_dashboard=False, log_to_driver=False, logging_level=logging.WARNING, **options)
    except (ConnectionError, ValueError, RuntimeError) as error:
        raise UserInputError(f"cannot start or reach Ray at {address!r}: {error}", code="ray") from None
    start_s = round(time.perf_counter() - started, 2)
    try:
        remote_job = ray.remote(num_cpus=1, max_retries=0)(run_job)
        shared = {key: ray.put(bundle) for key, bundle in bundles.items()}  # once, not once a job
        pending = [remote_job.remote(job, shared[bundle_key(job)]) for job in jobs]
        while pending:
            done, pending = ray.wait(pending, num_returns=1)
            for ref in done:
                try:
                    collect(ray.get(ref))
                except ray.exceptions.WorkerCrashedError:
                    raise WorkerDiedError("a Ray worker died without returning its job") from None
    finally:
        ray.shutdown()
    return mode, start_s


def require_ray() -> Any:
    """The ``ray`` module, or a ``MissingDependencyError`` that says what to install."""
    try:
        import ray
    except ImportError:
        raise MissingDependencyError("--ray needs Ray, which is not installed: pip install 'errand[ray]'") from None
    return ray


def _load_average() -> tuple[float, float, float] | None:
    try:
        one, five, fifteen = os.getloadavg()
    except OSError:
        return None
    return (round(one, 2), round(five, 2), round(fifteen, 2))
