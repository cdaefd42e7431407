#!/usr/bin/env python3
"""etank's Door SAC runs beside robosuite-benchmark's five published Door-Panda-JOINT-VELOCITY runs.

Usage: compare.py BENCHMARK_CSV RUN_DIR [RUN_DIR ...]
  BENCHMARK_CSV  the benchmark's per-epoch curves (seed, epoch, eval_return_mean, eval_success_any_step,
                 time_epoch_s, ...), e.g. benchmark_progress.csv beside this script
  RUN_DIR        an `etank train --config configs/door.yaml` run (its progress.csv)
Writes, into the current directory: curves.csv (one row per epoch and curve: source, seed, epoch,
eval_return, eval_success, epoch_wall_s) and summary.md (returns at selected epochs, success, wall time).
Standard library only.
"""
import csv
import math
import os
import statistics
import sys

EPOCHS = [1, 10, 50, 100, 200, 300, 500, 750, 1000, 1500, 2000]


def benchmark_curves(path):
    curves = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            # rlkit's epoch k evaluates the policy after k train loops: etank's row k (1-based) does the same.
            curves.setdefault(f"robosuite-benchmark seed {row['seed']}", []).append(
                (int(row["epoch"]), float(row["eval_return_mean"]), float(row["eval_success_any_step"]),
                 float(row["time_epoch_s"])))
    return curves


def etank_curve(run_dir):
    rows = []
    previous_wall = 0.0
    with open(os.path.join(run_dir, "progress.csv"), newline="") as f:
        for row in csv.DictReader(f):
            wall = float(row["wall_s"])
            success = float(row["eval_success"]) if "eval_success" in row else math.nan
            rows.append((int(row["epoch"]), float(row["eval_return"]), success, wall - previous_wall))
            previous_wall = wall
    return rows


def at_epoch(curve, epoch):
    for e, value, success, _ in curve:
        if e == epoch:
            return value, success
    return None


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    curves = benchmark_curves(argv[1])
    for run_dir in argv[2:]:
        curves[f"etank {os.path.basename(os.path.normpath(run_dir))}"] = etank_curve(run_dir)
    with open("curves.csv", "w", newline="") as f:
        out = csv.writer(f)
        out.writerow(["source", "epoch", "eval_return", "eval_success", "epoch_wall_s"])
        for name, curve in curves.items():
            for epoch, value, success, wall in curve:
                out.writerow([name, epoch, value, success, wall])
    lines = ["| curve | " + " | ".join(str(e) for e in EPOCHS) + " | last epoch | max | epochs with a success | "
             "median epoch wall [s] |",
             "|---" * (len(EPOCHS) + 5) + "|"]
    for name, curve in curves.items():
        cells = []
        for epoch in EPOCHS:
            found = at_epoch(curve, epoch)
            cells.append(f"{found[0]:.1f}" if found else "–")
        values = [v for _, v, _, _ in curve]
        successes = [s for _, _, s, _ in curve if not math.isnan(s)]
        share = f"{sum(1 for s in successes if s > 0)}/{len(successes)}" if successes else "–"
        wall = statistics.median(w for _, _, _, w in curve)
        lines.append(f"| {name} | " + " | ".join(cells) +
                     f" | {curve[-1][0]} | {max(values):.1f} | {share} | {wall:.1f} |")
    with open("summary.md", "w") as f:
        f.write("Evaluation return (mean of 5 deterministic 500-step episodes, 0–500) at selected epochs\n\n")
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main(sys.argv)
