"""``errand train-detector``: render crops, train the object and furniture CNNs, report.

    errand train-detector             # full run: perception/weights/{objects,furniture}.pt
    errand train-detector --quick         # a smoke run into ./detector-quick
    errand train-detector --out DIR --seed 3

Training crops come from ``sim.crop_dataset`` with ``--seed``; the held-out crops from other
scenes, viewpoints and lighting (a seed derived from it). Same seed, same weights: one numpy
generator per stage, ``torch.manual_seed``, two threads, deterministic torch algorithms. The
report (``report.json`` beside the weights) holds top-1 and top-5 accuracy per kind, accuracy
per class and by distance, the confusion matrix and the wall time of every stage.
"""

from __future__ import annotations

import argparse
import importlib.resources
import json
import logging
import math
import os
import sys
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch
import torch.nn.functional as F

from perception.cnn_classifier import (
    KINDS,
    WEIGHT_FILES,
    ClassifierHead,
    head_probabilities,
    head_to_bytes,
)
from perception.cnn_model import DEFAULT_WIDTHS, CropNet, normalise

log = logging.getLogger(__name__)

REPORT_FILE = "report.json"
REPORT_SCHEMA = "errand/detector-report/v1"
HELD_OUT_SEED_OFFSET = 7919
THREADS = 2


@dataclass(frozen=True, slots=True)
class RunConfig:
    """Sizes of one run; ``full`` ships, ``quick`` only checks the pipeline."""

    train_per_class: dict[str, int]
    test_per_class: dict[str, int]
    epochs: dict[str, int]
    input_px: dict[str, int]
    widths: dict[str, tuple[int, ...]]
    batch: int = 128
    learning_rate: float = 4e-3
    weight_decay: float = 5e-4
    label_smoothing: float = 0.05


FULL = RunConfig(
    train_per_class={"object": 200, "furniture": 300},
    test_per_class={"object": 40, "furniture": 40},
    epochs={"object": 14, "furniture": 20},
    input_px={"object": 32, "furniture": 48},
    widths={"object": DEFAULT_WIDTHS, "furniture": (16, 32, 64, 128)},
)
QUICK = RunConfig(
    train_per_class={"object": 12, "furniture": 12},
    test_per_class={"object": 4, "furniture": 4},
    epochs={"object": 2, "furniture": 2},
    input_px=FULL.input_px,
    widths=FULL.widths,
)


@dataclass(frozen=True, slots=True)
class Crops:
    images: np.ndarray  # (N, S, S, 3) uint8
    labels: np.ndarray  # (N,) int64
    distance_m: np.ndarray  # (N,) float32
    class_names: tuple[str, ...]


def _augment(x: torch.Tensor, generator: torch.Generator) -> torch.Tensor:
    """Mirror, brightness/contrast and a small shift on a normalised batch."""
    n = x.shape[0]
    flip = torch.rand(n, generator=generator) < 0.5
    x = torch.where(flip[:, None, None, None], x.flip(3), x)
    gain = 0.8 + 0.4 * torch.rand(n, 1, 1, 1, generator=generator)
    offset = 0.3 * (torch.rand(n, 1, 1, 1, generator=generator) - 0.5)
    x = x * gain + offset
    dx, dy = (int(v) for v in torch.randint(-2, 3, (2,), generator=generator))
    return torch.roll(x, shifts=(dy, dx), dims=(2, 3))


def train_head(
    kind: str, crops: Crops, config: RunConfig, *, seed: int
) -> tuple[ClassifierHead, list[float]]:
    """A trained head for ``kind`` and the mean training loss of every epoch."""
    torch.manual_seed(seed)
    generator = torch.Generator().manual_seed(seed)
    net = CropNet(num_classes=len(crops.class_names), widths=config.widths[kind])
    images = torch.from_numpy(crops.images)
    labels = torch.from_numpy(crops.labels)
    steps_per_epoch = math.ceil(len(labels) / config.batch)
    epochs = config.epochs[kind]
    optimiser = torch.optim.AdamW(
        net.parameters(), lr=config.learning_rate, weight_decay=config.weight_decay
    )
    total_steps = epochs * steps_per_epoch
    warmup = max(1, total_steps // 5)

    def warm_then_cosine(step: int) -> float:
        if step < warmup:
            return (step + 1) / warmup
        return 0.5 * (1.0 + math.cos(math.pi * (step - warmup) / max(1, total_steps - warmup)))

    schedule = torch.optim.lr_scheduler.LambdaLR(optimiser, warm_then_cosine)
    losses = []
    net.train()
    for epoch in range(epochs):
        order = torch.randperm(len(labels), generator=generator)
        total = 0.0
        for step in range(steps_per_epoch):
            index = order[step * config.batch : (step + 1) * config.batch]
            x = _augment(normalise(images[index]), generator)
            loss = F.cross_entropy(net(x), labels[index], label_smoothing=config.label_smoothing)
            optimiser.zero_grad(set_to_none=True)
            loss.backward()
            optimiser.step()
            schedule.step()
            total += loss.item() * len(index)
        losses.append(total / len(labels))
        log.info("%s epoch %d/%d loss %.3f", kind, epoch + 1, epochs, losses[-1])
    net.eval()
    return ClassifierHead(kind, net, crops.class_names, config.input_px[kind]), losses


def evaluate(head: ClassifierHead, crops: Crops) -> dict[str, Any]:
    """Top-1/top-5, per-class accuracy, accuracy by distance, the confusion matrix."""
    probabilities = head_probabilities(head, crops.images)
    predicted = probabilities.argmax(axis=1)
    names = crops.class_names
    count = len(names)
    confusion = np.zeros((count, count), dtype=np.int64)
    np.add.at(confusion, (crops.labels, predicted), 1)
    top5 = np.argsort(-probabilities, axis=1)[:, :5]
    in_top5 = (top5 == crops.labels[:, None]).any(axis=1)
    correct = predicted == crops.labels
    per_class = {
        names[c]: round(float(confusion[c, c] / max(1, confusion[c].sum())), 4)
        for c in range(count)
    }
    errors = [
        {"true": names[t], "predicted": names[p], "count": int(confusion[t, p]),
         "rate": round(float(confusion[t, p] / max(1, confusion[t].sum())), 4)}
        for t in range(count) for p in range(count) if t != p and confusion[t, p] > 0
    ]
    errors.sort(key=lambda e: (-e["count"], e["true"], e["predicted"]))
    bands = [0.0, 1.0, 2.0, 3.0, 4.0, 6.0]
    by_distance = {}
    for lo, hi in zip(bands, bands[1:]):
        inside = (crops.distance_m >= lo) & (crops.distance_m < hi)
        if inside.any():
            by_distance[f"{lo:g}-{hi:g} m"] = {
                "crops": int(inside.sum()), "top1": round(float(correct[inside].mean()), 4)
            }
    return {
        "crops": int(len(crops.labels)),
        "top1": round(float(correct.mean()), 4),
        "top5": round(float(in_top5.mean()), 4),
        "per_class": per_class,
        "by_distance": by_distance,
        "worst_confusions": errors[:20],
        "class_names": list(names),
        "confusion": confusion.tolist(),
    }


def _render(seed: int, per_class: dict[str, int], input_px: dict[str, int]) -> dict[str, Crops]:
    # The simulator is needed only to make data; importing it here keeps the classifier light.
    from sim.crop_dataset import render_crop_sets

    sets = render_crop_sets(
        seed=seed,
        objects_per_class=per_class["object"],
        furniture_per_class=per_class["furniture"],
        object_size_px=input_px["object"],
        furniture_size_px=input_px["furniture"],
    )
    return {
        kind: Crops(s.images, s.labels, s.distance_m, s.class_names) for kind, s in sets.items()
    }


def _default_out(quick: bool) -> Path:
    if quick:
        return Path("detector-quick")
    return Path(str(importlib.resources.files("perception.weights")))


def run(out: Path, *, seed: int, config: RunConfig) -> dict[str, Any]:
    """Render, train, evaluate and write weights + report into ``out``; returns the report."""
    torch.set_num_threads(THREADS)
    torch.use_deterministic_algorithms(True)
    started = time.perf_counter()
    wall: dict[str, float] = {}
    tick = time.perf_counter()
    train = _render(seed, config.train_per_class, config.input_px)
    wall["render_train_s"] = time.perf_counter() - tick
    tick = time.perf_counter()
    held_out = _render(seed + HELD_OUT_SEED_OFFSET, config.test_per_class, config.input_px)
    wall["render_held_out_s"] = time.perf_counter() - tick
    out.mkdir(parents=True, exist_ok=True)
    kinds: dict[str, Any] = {}
    for n, kind in enumerate(KINDS):
        tick = time.perf_counter()
        head, losses = train_head(kind, train[kind], config, seed=seed * 100 + n)
        wall[f"train_{kind}_s"] = time.perf_counter() - tick
        blob = head_to_bytes(head)
        path = out / WEIGHT_FILES[kind]
        _write_atomic(path, blob)
        result = evaluate(head, held_out[kind])
        result.update({
            "train_crops": int(len(train[kind].labels)),
            "input_px": head.input_px,
            "parameters": int(sum(p.numel() for p in head.net.parameters())),
            "weights_bytes": len(blob),
            "epochs": config.epochs[kind],
            "final_train_loss": round(losses[-1], 4),
        })
        kinds[kind] = result
    wall["total_s"] = time.perf_counter() - started
    report = {
        "schema": REPORT_SCHEMA,
        "seed": seed,
        "held_out_seed": seed + HELD_OUT_SEED_OFFSET,
        "quick": config is QUICK,
        "torch": torch.__version__,
        "threads": THREADS,
        "wall_time": {k: round(v, 1) for k, v in wall.items()},
        "kinds": kinds,
    }
    _write_atomic(out / REPORT_FILE, (json.dumps(report, indent=1) + "\n").encode())
    return report


def _write_atomic(path: Path, blob: bytes) -> None:
    temporary = path.with_name(path.name + ".tmp")
    temporary.write_bytes(blob)
    os.replace(temporary, path)


def format_report(report: dict[str, Any]) -> str:
    """A person's summary: top-1 per kind, per-class accuracy and the sparse confusion matrix."""
    lines = [f"held-out renders (seed {report['held_out_seed']}), wall {report['wall_time']}"]
    for kind, result in report["kinds"].items():
        lines.append(
            f"{kind}: top-1 {100 * result['top1']:.1f} %, top-5 {100 * result['top5']:.1f} % "
            f"on {result['crops']} crops ({result['train_crops']} trained, "
            f"{result['weights_bytes'] / 1024:.0f} KiB of weights)"
        )
        bands = ", ".join(f"{k} {100 * v['top1']:.0f} %" for k, v in result["by_distance"].items())
        lines.append(f"  by distance: {bands}")
        names = result["class_names"]
        confusion = np.asarray(result["confusion"])
        lines.append("  confusion (true: accuracy; predicted instead x count):")
        for t, name in enumerate(names):
            wrong = [
                (confusion[t, p], names[p])
                for p in range(len(names))
                if p != t and confusion[t, p]
            ]
            wrong.sort(key=lambda cp: (-cp[0], cp[1]))
            detail = ", ".join(f"{p} x{c}" for c, p in wrong)
            accuracy = f"    {name}: {100 * result['per_class'][name]:.0f} %"
            lines.append(accuracy + (f"; {detail}" if detail else ""))
    return "\n".join(lines)


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="errand train-detector",
        description="Render training crops in the simulator, train the object and furniture "
        "CNNs and report held-out accuracy.",
    )
    parser.add_argument("--out", type=Path, default=None,
                        help="where to write the weights and report.json (default: the package's "
                        "perception/weights; with --quick: ./detector-quick)")
    parser.add_argument(
        "--seed", type=int, default=0, help="seed of the training renders (default 0)"
    )
    parser.add_argument("--quick", action="store_true",
                        help="a small smoke run (seconds); its weights are not for use")
    args = parser.parse_args(list(argv) if argv is not None else None)
    if args.seed < 0:
        parser.error("--seed must be a non-negative integer")
    out = args.out if args.out is not None else _default_out(args.quick)
    config = QUICK if args.quick else FULL
    report = run(out, seed=args.seed, config=config)
    print(format_report(report))
    print(f"wrote {', '.join(WEIGHT_FILES.values())} and {REPORT_FILE} to {out}")
    return 0


if __name__ == "__main__":
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    sys.exit(main())
