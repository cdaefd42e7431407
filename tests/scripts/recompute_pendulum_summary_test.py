#!/usr/bin/env python3
"""scripts/publish-study and scripts/recompute-pendulum-summary on the published quick study
(docs/results/pendulum-quick): its summary.json follows from its raw files; a study rebuilt from those files
publishes again to the same figures; a changed raw number is found and named; bad input is one line and
writes nothing. Standard library only."""
import json
import lzma
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
PUBLISHED = os.path.join(ROOT, "docs", "results", "pendulum-quick")
PUBLISH = os.path.join(ROOT, "scripts", "publish-study")
RECOMPUTE = os.path.join(ROOT, "scripts", "recompute-pendulum-summary")


def run(*args):
    return subprocess.run([sys.executable, *args], capture_output=True, text=True)


def as_study_dir(published, study):
    """A study directory as `etank reproduce pendulum` leaves it, rebuilt from the published files."""
    shutil.copytree(published, study)
    for dirpath, _, files in os.walk(study):
        for name in files:
            if name == "steps.csv.xz":
                packed = os.path.join(dirpath, name)
                with open(packed[: -len(".xz")], "wb") as f:
                    f.write(lzma.decompress(open(packed, "rb").read()))
                os.remove(packed)


class RecomputeTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def test_published_summary_follows_from_its_raw_files(self):
        result = run(RECOMPUTE, PUBLISHED)
        self.assertEqual(result.returncode, 0, result.stderr)
        ratios = json.load(open(os.path.join(PUBLISHED, "summary.json")))["ratios"]
        self.assertIn(f"final_return_e0_over_inf = {ratios['final_return_e0_over_inf']:.6g}", result.stdout)

    def test_a_changed_raw_number_is_named(self):
        copy = os.path.join(self.tmp, "copy")
        shutil.copytree(PUBLISHED, copy)
        study = json.load(open(os.path.join(copy, "study.json")))
        progress = os.path.join(copy, "train", "phi_e0", f"seed_{study['seeds'][1]}", "progress.csv")
        lines = open(progress).read().splitlines()
        header = lines[0].split(",")
        row = lines[3].split(",")
        column = header.index("epoch_energy_spent")
        row[column] = repr(float(row[column]) + 1.0)
        lines[3] = ",".join(row)
        open(progress, "w").write("\n".join(lines) + "\n")
        result = run(RECOMPUTE, copy)
        self.assertEqual(result.returncode, 1)
        self.assertIn("summary.agents.phi_e0.training_energy_j_per_seed[1]", result.stderr)
        self.assertIn("summary.ratios.training_energy_inf_over_e0", result.stderr)

    def test_a_study_rebuilt_from_the_files_publishes_to_the_same_figures(self):
        study, dest = os.path.join(self.tmp, "study"), os.path.join(self.tmp, "out", "published")
        as_study_dir(PUBLISHED, study)
        result = run(PUBLISH, study, dest)
        self.assertEqual(result.returncode, 0, result.stderr)
        for run_dir in ("eval/phi_inf/seed_0", "eval/phi_e0/seed_7"):
            self.assertEqual(open(os.path.join(dest, run_dir, "steps.csv.xz"), "rb").read(),
                             open(os.path.join(PUBLISHED, run_dir, "steps.csv.xz"), "rb").read())
        self.assertTrue(os.path.isfile(os.path.join(dest, "train", "phi_e0", "seed_11", "policy.pt")))
        self.assertFalse(os.path.exists(os.path.join(dest, "train", "phi_e0", "seed_11", "checkpoints")))
        self.assertEqual(run(RECOMPUTE, dest).returncode, 0)

    def test_an_unfinished_study_is_one_line_and_writes_nothing(self):
        study, dest = os.path.join(self.tmp, "study"), os.path.join(self.tmp, "out", "published")
        as_study_dir(PUBLISHED, study)
        os.remove(os.path.join(study, "eval", "phi_e0", "seed_11", "steps.csv"))
        result = run(PUBLISH, study, dest)
        self.assertEqual(result.returncode, 1)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
        self.assertIn("eval/phi_e0/seed_11/steps.csv is missing", result.stderr)
        self.assertEqual(os.listdir(os.path.join(self.tmp, "out")), [])

    def test_a_missing_file_is_one_line(self):
        copy = os.path.join(self.tmp, "copy")
        shutil.copytree(PUBLISHED, copy)
        os.remove(os.path.join(copy, "task_energy", "phi_inf", "seed_7", "task_energy.json"))
        result = run(RECOMPUTE, copy)
        self.assertEqual(result.returncode, 1)
        self.assertIn("task_energy/phi_inf/seed_7/task_energy.json is missing", result.stderr)


if __name__ == "__main__":
    unittest.main()
