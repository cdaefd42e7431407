#!/usr/bin/env python3
"""Training figures of runs (each a directory with etank train's progress.csv): one markdown row per run.

Columns: the return per 2500-step training episode over the last tenth of training (Fig. 6a's end), the
peak and the sum of the energy spent per training episode [J] (Fig. 6b), and how many training episodes
of the second half ended by depletion (Extended Termination ends an episode when the tank empties, so an
epoch of 2500 steps may hold several episodes). Standard library only.
usage: training_figures.py RUN_DIR [RUN_DIR ...]
"""
import csv
import sys


def figures(directory):
    with open(f"{directory}/progress.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise SystemExit(f"{directory}/progress.csv has no epochs")
    epochs = len(rows)
    last_tenth = rows[-max(1, epochs // 10):]
    second_half = rows[epochs // 2:]
    return {
        "epochs": epochs,
        "return_last_tenth": sum(float(r["epoch_return"]) for r in last_tenth) / len(last_tenth),
        "peak_energy": max(float(r["max_episode_energy"]) for r in rows),
        "total_energy": sum(float(r["epoch_energy_spent"]) for r in rows),
        "late_depletions": sum(int(r["depletions"]) for r in second_half),
        "late_episodes": sum(int(r["episodes"]) for r in second_half),
        "first_late_epoch": int(second_half[0]["epoch"]),
        "wall_s": float(rows[-1]["wall_s"]),
    }


def main(directories):
    print("| run | epochs | return, last tenth | peak ê per episode [J] | ê over training [J] | "
          "depletions in the second half |")
    print("|---|---|---|---|---|---|")
    for directory in directories:
        f = figures(directory)
        print(f"| {'/'.join(directory.rstrip('/').split('/')[-2:])} | {f['epochs']} | {f['return_last_tenth']:.1f} | "
              f"{f['peak_energy']:.2f} | {f['total_energy']:.1f} | {f['late_depletions']} of "
              f"{f['late_episodes']} episodes (epochs {f['first_late_epoch']}–{f['epochs']}) |")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        raise SystemExit(__doc__)
    main(sys.argv[1:])
