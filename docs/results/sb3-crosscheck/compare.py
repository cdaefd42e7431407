#!/usr/bin/env python3
"""Builds curves.csv and summary.md of the SB3 cross-check from the runs' own files (standard library only).

    python3 compare.py SB3_DIR ETANK_HASWELL_STUDY ETANK_AVX512_STUDY SEED [SEED ...]

SB3_DIR/seed_S/progress.csv is examples/python/sb3_pendulum.py's output; the etank studies are
`etank reproduce pendulum --profile quick` directories (train/phi_inf/seed_S/progress.csv).
"""
import csv
import statistics
import sys
from pathlib import Path


def sb3_returns(directory, seed):
    with open(Path(directory) / f"seed_{seed}" / "progress.csv") as file:
        return [float(row["return"]) for row in csv.DictReader(file)]


def etank_returns(study, seed):
    with open(Path(study) / "train" / "phi_inf" / f"seed_{seed}" / "progress.csv") as file:
        return [float(row["epoch_return"]) for row in csv.DictReader(file)]


def first_episode_above(returns, level):
    return next((index + 1 for index, value in enumerate(returns) if value >= level), None)


def main():
    sb3_dir, haswell, avx512, *seeds = sys.argv[1:]
    curves = {}
    for seed in seeds:
        curves[("SB3", seed)] = sb3_returns(sb3_dir, seed)
        curves[("etank Haswell", seed)] = etank_returns(haswell, seed)
        curves[("etank AVX-512", seed)] = etank_returns(avx512, seed)
    episodes = max(len(values) for values in curves.values())
    with open("curves.csv", "w", newline="") as file:
        writer = csv.writer(file)
        writer.writerow(["episode"] + [f"{learner} seed {seed}" for learner, seed in curves])
        for episode in range(episodes):
            writer.writerow([episode + 1] + [f"{values[episode]:.1f}" if episode < len(values) else ""
                                             for values in curves.values()])
    lines = ["| learner | seed | episodes | first episode ≥ 2000 | mean of the last 5 | min of the last 5 |",
             "|---|---|---|---|---|---|"]
    for (learner, seed), values in curves.items():
        last = values[-5:]
        lines.append(f"| {learner} | {seed} | {len(values)} | {first_episode_above(values, 2000)} | "
                     f"{statistics.mean(last):.0f} | {min(last):.0f} |")
    Path("summary.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
