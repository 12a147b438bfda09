"""Mapping quality and cost: explore houses, score the semantic map against ground truth.

Usage:
    PYTHONPATH=. .venv/bin/python bench/bench_mapping.py [--detector cnn|oracle]
        [--worlds seed_apartment large_house gen:201:6 ...] [--json OUT.json] [--keep DIR]

Per world: object recall/precision (right label within 0.3 m), furniture recall/precision,
room-label accuracy, IoU per room with its true rectangle, exploration sim and wall time, and
render + detection + integration time per frame (``sim.map_scoring``). ``gen:SEED:ROOMS`` is a
house from ``sim.world_generator.generate_world``. Targets (issue 4): every room with three or
more typical objects labelled right; object recall >= 0.85, precision >= 0.90; room IoU >= 0.7.
"""

from __future__ import annotations

import argparse
import json
import tempfile
from pathlib import Path
from typing import Any

import yaml

import sim  # noqa: F401  (sets MUJOCO_GL before mujoco loads)
from executive.mapping import build_map
from sim.map_scoring import score_map, true_object_positions
from sim.world_file import load_world
from sim.world_generator import generate_world

DEFAULT_WORLDS = ("seed_apartment", "large_house", "gen:201:5", "gen:202:8", "gen:203:10")


def world_of(ref: str, folder: Path) -> Any:
    if ref.startswith("gen:"):
        _, seed, rooms = ref.split(":")
        path = folder / f"generated_{seed}_{rooms}.yaml"
        path.write_text(yaml.safe_dump(generate_world(int(seed), rooms=int(rooms)), sort_keys=False))
        return load_world(path)
    return load_world(ref)


def bench_world(ref: str, detector: str, folder: Path) -> dict[str, Any]:
    world = world_of(ref, folder)
    out = folder / world.name
    build = build_map(world, detector=detector, json_path=out / "map.json", png_path=out / "map.png")
    doc = json.loads((out / "map.json").read_text())
    sim_session = build.session.sim
    score = score_map(world, doc, object_positions=true_object_positions(sim_session.model, sim_session.data, world))
    typical = [r for r in score.rooms if r.typical_objects >= 3]
    row = {
        "world": ref, "detector": detector, "status": build.status,
        "n_rooms": len(world.rooms), "n_furniture": len(world.furniture), "n_objects": len(world.objects),
        "explore_sim_s": round(build.sim_time_s, 1), "explore_wall_s": round(build.wall_time_s, 1),
        "frames": build.frames, "ms_per_frame": round(1000 * build.perception_wall_s / max(build.frames, 1), 1),
        "typical_rooms_labelled": f"{sum(r.label_right for r in typical)}/{len(typical)}",
        **score.as_json(), "map": str(out / "map.json"),
    }
    return row


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--detector", default="cnn", choices=["cnn", "oracle"])
    parser.add_argument("--worlds", nargs="+", default=list(DEFAULT_WORLDS))
    parser.add_argument("--json", default=None, help="write every row here")
    parser.add_argument("--keep", default=None, help="folder for the maps and PNGs (default: a temporary one)")
    args = parser.parse_args()
    folder = Path(args.keep or tempfile.mkdtemp(prefix="bench_mapping_"))
    folder.mkdir(parents=True, exist_ok=True)
    rows = []
    header = (f"{'world':16s} {'rooms':>5s} {'obj R':>6s} {'obj P':>6s} {'furn R':>6s} {'furn P':>6s} "
              f"{'room acc':>8s} {'typical':>7s} {'IoU min':>7s} {'sim s':>6s} {'wall s':>6s} {'ms/frame':>8s}")
    print(header)
    for ref in args.worlds:
        row = bench_world(ref, args.detector, folder)
        rows.append(row)
        print(f"{ref:16s} {row['n_rooms']:5d} {row['object_recall']:6.3f} {row['object_precision']:6.3f} "
              f"{row['furniture_recall']:6.3f} {row['furniture_precision']:6.3f} {row['room_label_accuracy']:8.3f} "
              f"{row['typical_rooms_labelled']:>7s} {row['min_room_iou']:7.3f} {row['explore_sim_s']:6.1f} "
              f"{row['explore_wall_s']:6.1f} {row['ms_per_frame']:8.1f}", flush=True)
        wrong = [f"{r['room']}->{r['label']}" for r in row["rooms"] if r["label"] != r["type"]]
        if wrong:
            print(f"{'':16s} mislabelled: {', '.join(wrong)}")
    print(f"maps and PNGs in {folder}")
    if args.json:
        Path(args.json).write_text(json.dumps(rows, indent=1) + "\n")


if __name__ == "__main__":
    main()
