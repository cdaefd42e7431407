#!/usr/bin/env python3
"""Inference figures of the ablation runs (run.sh): one row per evaluation directory.

Reads each directory's steps.csv (etank evaluate --log-steps) and prints a markdown table:
task energy e* (max energy spent over the episodes), mean and 95th percentile of the energy spent per
episode [J], the final position error d (mean of the last 50 steps, as etank report), the total variation of
the torque per episode [N·m], split into the swing-up (first 100 steps, 2 s) and the hold (the rest), and
the total variation of d per episode with its excess over a monotone approach (TV(d) − (d_0 − d_N)).
Standard library only, so that it runs with any python3.
"""
import csv
import math
import sys
from collections import defaultdict

SWING_UP_STEPS = 100
FINAL_WINDOW_STEPS = 50


def percentile(values, p):
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(p * len(ordered)))]


def figures(directory):
    episodes = defaultdict(list)
    with open(f"{directory}/steps.csv", newline="") as f:
        for row in csv.DictReader(f):
            episodes[int(row["episode"])].append(
                (int(row["step"]), float(row["q_0"]), float(row["tau_0"]), float(row["energy_spent"])))
    spent, tv_swing, tv_hold, tv_d, excess_d, final_d = [], [], [], [], [], []
    for rows in episodes.values():
        rows.sort()
        d = [1.0 - math.sin(q) for _, q, _, _ in rows]
        tau = [t for _, _, t, _ in rows]
        spent.append(rows[-1][3])
        jumps = [abs(tau[k] - tau[k - 1]) for k in range(1, len(tau))]
        tv_swing.append(sum(jumps[:SWING_UP_STEPS - 1]))
        tv_hold.append(sum(jumps[SWING_UP_STEPS - 1:]))
        variation = sum(abs(d[k] - d[k - 1]) for k in range(1, len(d)))
        tv_d.append(variation)
        excess_d.append(variation - (d[0] - d[-1]))
        final_d.append(sum(d[-FINAL_WINDOW_STEPS:]) / FINAL_WINDOW_STEPS)
    n = len(episodes)
    mean = lambda v: sum(v) / len(v)
    return {"episodes": n, "e_star": max(spent), "mean_spent": mean(spent), "p95_spent": percentile(spent, 0.95),
            "final_d": mean(final_d), "tv_tau": mean(tv_swing) + mean(tv_hold), "tv_tau_swing": mean(tv_swing),
            "tv_tau_hold": mean(tv_hold), "tv_d": mean(tv_d), "excess_d": mean(excess_d)}


def main(directories):
    print("| run | episodes | e* [J] | mean ê [J] | p95 ê [J] | final d | TV(τ) [N·m] | swing-up / hold | TV(d) | "
          "TV(d) − monotone |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for directory in directories:
        f = figures(directory)
        print(f"| {directory.rstrip('/').split('/')[-1]} | {f['episodes']} | {f['e_star']:.2f} | {f['mean_spent']:.2f} | "
              f"{f['p95_spent']:.2f} | {f['final_d']:.4f} | {f['tv_tau']:.1f} | {f['tv_tau_swing']:.1f} / "
              f"{f['tv_tau_hold']:.1f} | {f['tv_d']:.3f} | {f['excess_d']:.3f} |")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit("usage: analyse.py EVAL_DIR [EVAL_DIR ...]")
    main(sys.argv[1:])
