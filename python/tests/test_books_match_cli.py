"""The binding runs the CLI's code: `etank evaluate --log-steps` and the same episodes stepped from Python give
the same energy books to the last bit (CSV floats are written shortest-round-trip, so float(text) is exact)."""
import csv
import math
import os
import subprocess

import numpy as np

import etank

COLUMNS = {  # steps.csv column → info key (None: the reward)
    "reward": None, "delta_e": "delta_e_j", "tank": "tank_level_j", "energy_spent": "energy_spent_j",
    "mech_energy": "mech_energy_j", "port_work": "port_work_j", "passivity_residual": "passivity_residual_j",
}


def same_bits(a, b):
    return (math.isnan(a) and math.isnan(b)) or a == b


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def test_pendulum_books_match_the_cli_bit_for_bit(tmp_path):
    binary = os.environ["ETANK_BINARY"]  # set by CTest: the etank CLI of this build
    out = tmp_path / "eval"
    subprocess.run([binary, "evaluate", "--env", "pendulum", "--tank", "inference", "--tank-init", "0.4",
                    "--policy", "constant:0.7", "--episodes", "2", "--seed", "5", "--log-steps", "--out", str(out)],
                   check=True, stdout=subprocess.DEVNULL)
    episodes = read_csv(out / "episodes.csv")
    steps = read_csv(out / "steps.csv")
    assert len(episodes) == 2 and steps

    env = etank.make("pendulum", tank_mode="inference", initial_energy_j=0.4)
    compared = 0
    saw_depletion = False
    for episode in episodes:
        index = episode["episode"]
        rows = [r for r in steps if r["episode"] == index]
        env.reset(seed=int(episode["seed"]))
        for row in rows:
            _, reward, terminated, truncated, info = env.step(np.array([0.7]))
            for column, key in COLUMNS.items():
                mine = reward if key is None else info[key]
                assert same_bits(mine, float(row[column])), (index, row["step"], column, mine, row[column])
            for name, values in (("q", info["q"]), ("qdot", info["qdot"]), ("tau", info["tau"])):
                for joint, value in enumerate(values):
                    assert same_bits(value, float(row[f"{name}_{joint}"])), (index, row["step"], name)
            saw_depletion |= info["tank_depleted"]
            compared += 1
        assert truncated or terminated  # the Python episode ends where the CLI's did
        assert same_bits(info["energy_spent_j"], float(episode["energy_spent"]))
    assert compared == len(steps)
    assert saw_depletion, "the episodes must exercise the gate (a 0.4 J tank under a constant torque)"
