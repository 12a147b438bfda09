"""CNN crop classifier: time per crop (batches of 16) and top-1 on a fresh held-out render.

Usage:
    PYTHONPATH=. .venv/bin/python bench/bench_classifier.py [--seed 31337] [--per-class 20]
        [--weights DIR] [--json]

The held-out crops come from ``sim.crop_dataset`` with a seed that neither training nor the
report used (other scenes, viewpoints and lighting). Timing covers letterboxing, the network and
its mirrored pass, on two torch threads.
"""

from __future__ import annotations

import argparse
import json
import statistics
import time

import cv2
import numpy as np
import torch

from perception.cnn_classifier import KINDS, CnnClassifier
from sim.crop_dataset import render_crop_sets

BATCH = 16
REPEATS = 30


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=31337)
    parser.add_argument("--per-class", type=int, default=20)
    parser.add_argument("--weights", default=None, help="a train-detector --out folder")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    torch.set_num_threads(2)
    classifier = CnnClassifier.from_dir(args.weights) if args.weights else CnnClassifier.load()
    tick = time.perf_counter()
    sets = render_crop_sets(
        seed=args.seed, objects_per_class=args.per_class, furniture_per_class=args.per_class
    )
    render_s = time.perf_counter() - tick
    result: dict[str, object] = {"seed": args.seed, "render_s": round(render_s, 1)}
    rng = np.random.default_rng(args.seed)
    for kind in KINDS:
        crops = sets[kind]
        tick = time.perf_counter()
        top = classifier.classify(list(crops.images), kind)
        total_s = time.perf_counter() - tick
        predicted = np.array([crops.class_names.index(t[0][0]) for t in top])
        correct = predicted == crops.labels
        in_top5 = [crops.class_names[label] in [name for name, _ in t]
                   for t, label in zip(top, crops.labels)]
        # Odd-sized crops, as proposals come: the letterboxed ones stretched to random sizes.
        sizes = rng.integers(8, 160, size=(BATCH, 2))
        batch = [cv2.resize(crops.images[i], (int(w), int(h)))
                 for i, (h, w) in zip(range(BATCH), sizes)]
        classifier.classify(batch, kind)
        times = []
        for _ in range(REPEATS):
            tick = time.perf_counter()
            classifier.classify(batch, kind)
            times.append((time.perf_counter() - tick) / BATCH)
        classes = len(crops.class_names)
        per_class = np.bincount(crops.labels[correct], minlength=classes) / np.maximum(
            1, np.bincount(crops.labels, minlength=classes)
        )
        worst = sorted(zip(per_class.tolist(), crops.class_names))[:5]
        result[kind] = {
            "crops": len(crops),
            "top1": round(float(correct.mean()), 4),
            "top5": round(float(np.mean(in_top5)), 4),
            "ms_per_crop_batch16_median": round(1e3 * statistics.median(times), 3),
            "ms_per_crop_all": round(1e3 * total_s / len(crops), 3),
            "worst_classes": [{"type": n, "top1": round(a, 3)} for a, n in worst],
        }
    if args.json:
        print(json.dumps(result))
        return
    print(f"fresh held-out renders, seed {args.seed} ({render_s:.0f} s to render)")
    for kind in KINDS:
        r = result[kind]
        assert isinstance(r, dict)
        worst = ", ".join(f"{w['type']} {100 * w['top1']:.0f} %" for w in r["worst_classes"])
        print(f"{kind:9s}: top-1 {100 * r['top1']:.1f} %, top-5 {100 * r['top5']:.1f} % of "
              f"{r['crops']} crops; {r['ms_per_crop_batch16_median']:.2f} ms/crop in batches of "
              f"{BATCH}; worst: {worst}")


if __name__ == "__main__":
    main()
