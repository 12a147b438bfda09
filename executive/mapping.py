"""Building a semantic map by exploration, and the cache of maps keyed by world content.

Part of the composition root (with ``compose``): it wires concrete backends.

    stats = build_map(world, detector="cnn", json_path=Path("map.json"), png_path=Path("map.png"))
    path = cached_map(world, detector="cnn")     # builds once per world content + detector

The cache folder is ``$ERRAND_CACHE`` or ``~/.cache/errand/maps``. An entry is a folder
``<world name>-<sha256 of the world file's text, 16 hex>-<detector>-v<MAP_CACHE_VERSION>``
holding ``map.json`` + ``map.yaml``/``map.pgm`` (+ ``map.png``); it is built in a temporary
folder beside it and renamed into place, so a reader never sees half an entry. Bump
``MAP_CACHE_VERSION`` when the exploration or the map's contents change meaning.
"""

from __future__ import annotations

import hashlib
import logging
import os
import shutil
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import py_trees

log = logging.getLogger(__name__)

MAP_CACHE_VERSION = 8  # 2: objects need a supporting surface; 3: confirmed, merged objects only;
# 4: furniture boxes around the middle of what was seen, not its centroid; 5: memory totals, near
# misses only; 6: implausible proposals and the robot itself dropped, parts merged, chairs kept apart;
# 7: an "unknown" room whose best guess is a one-per-house type another room holds is relabelled;
# 8: navigation marks where it got stuck; mapping skips repeated and depthless frames


@dataclass(frozen=True, slots=True)
class MapBuild:
    """What an exploration produced and what it cost."""

    written: tuple[Path, ...]
    status: str  # "success" | "failure" (timed out, no viewpoint)
    sim_time_s: float
    wall_time_s: float
    frames: int
    perception_wall_s: float  # render + detection + integration, summed over the frames
    path_length_m: float
    rooms: int
    furniture: int
    objects: int
    semantic_map: Any = None  # the SemanticMap, for benchmarks
    session: Any = None  # the compose.Session it ran in, for benchmarks (ground truth)

    def summary(self) -> str:
        per_frame = 1000.0 * self.perception_wall_s / max(self.frames, 1)
        return (f"{self.status}: {self.rooms} rooms, {self.furniture} furniture, {self.objects} objects; "
                f"sim {self.sim_time_s:.1f} s, wall {self.wall_time_s:.1f} s, {self.frames} frames "
                f"({per_frame:.1f} ms each), driven {self.path_length_m:.1f} m")


def world_text(world: Any) -> str:
    from sim.world_file import embedded_world_text

    source = str(world.source)
    if source.startswith("embedded:"):
        return embedded_world_text(source.removeprefix("embedded:"))
    return Path(source).read_text("utf-8")


def cache_dir() -> Path:
    return Path(os.environ.get("ERRAND_CACHE") or Path.home() / ".cache" / "errand" / "maps")


def cache_key(world: Any, detector: str) -> str:
    digest = hashlib.sha256(world_text(world).encode("utf-8")).hexdigest()[:16]
    safe_name = "".join(c if c.isalnum() or c in "-_" else "_" for c in world.name)
    return f"{safe_name}-{digest}-{detector}-v{MAP_CACHE_VERSION}"


def build_map(
    world: Any,
    *,
    detector: str,
    json_path: Path,
    png_path: Path | None = None,
    seed: int = 0,
    max_sim_time_s: float = 1800.0,
    progress: Any = None,
) -> MapBuild:
    """Explore ``world`` in a fresh simulation and write the map files; see ``MapBuild``."""
    from executive import blackboard_keys as keys
    from executive.compose import open_session
    from executive.map_output import write_map_outputs
    from executive.execute import TICK_PERIOD_S
    from executive.runner import TickRunner
    from trees.explore import explore_subtree
    from trees.mission import with_mapping

    session = open_session(world, detector=detector, seed=seed, places="none")
    services = session.services
    py_trees.blackboard.Blackboard.clear()
    root = with_mapping(explore_subtree())
    for node in root.iterate():
        node.setup(services=services)
    mapper = root.children[1]
    odometer_start = services.base.odometer_m

    def on_tick(tick: int, sim_time_s: float) -> None:
        if progress is not None:
            progress(tick, sim_time_s, f"exploring: {mapper.feedback_message}")

    outcome = TickRunner(root=root, sim=session.sim, period_s=TICK_PERIOD_S, max_sim_time_s=max_sim_time_s,
                         on_tick=on_tick).run()
    services.base.stop()
    storage = py_trees.blackboard.Blackboard.storage
    path_xy = list(storage.get(keys.PERCEPTION_PATH, []))
    smap = services.semantic_map
    smap.merge_furniture()
    smap.merge_objects()
    written = write_map_outputs(session.grid, json_path=Path(json_path), png_path=png_path, semantic_map=smap,
                                knowledge=services.knowledge, path_xy=path_xy,
                                title=f"{world.name}: explored in {outcome.sim_time_s:.0f} s sim ({detector})")
    status = "success" if outcome.status == py_trees.common.Status.SUCCESS else "failure"
    build = MapBuild(
        written=tuple(written), status=status, sim_time_s=outcome.sim_time_s, wall_time_s=outcome.wall_time_s,
        frames=mapper.frames, perception_wall_s=mapper.detect_wall_s,
        path_length_m=services.base.odometer_m - odometer_start,
        rooms=len(smap.rooms), furniture=len(smap.furniture), objects=len(smap.confirmed_objects),
        semantic_map=smap, session=session,
    )
    log.info("map of %s: %s", world.name, build.summary())
    py_trees.blackboard.Blackboard.clear()
    return build


def cached_map(world: Any, *, detector: str, seed: int = 0, progress: Any = None) -> Path:
    """The cached map JSON of this world and detector, building it by exploration if absent."""
    root = cache_dir()
    entry = root / cache_key(world, detector)
    target = entry / "map.json"
    if target.is_file():
        return target
    root.mkdir(parents=True, exist_ok=True)
    scratch = Path(tempfile.mkdtemp(prefix=f".{entry.name}.", dir=root))
    try:
        started = time.perf_counter()
        build = build_map(world, detector=detector, seed=seed, json_path=scratch / "map.json",
                          png_path=scratch / "map.png", progress=progress)
        log.info("built the map of %s in %.1f s wall (%s)", world.name, time.perf_counter() - started, build.status)
        try:
            os.rename(scratch, entry)
        except OSError:  # another process finished the same entry first: use theirs
            if not target.is_file():
                raise
    finally:
        if scratch.exists():
            shutil.rmtree(scratch, ignore_errors=True)
    return target
