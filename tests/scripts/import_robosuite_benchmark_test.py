#!/usr/bin/env python3
"""scripts/import-robosuite-benchmark on a small params.pkl made here in robosuite-benchmark's format: an old-style
(non-zip) torch.save of an rlkit-like snapshot whose classes live in modules named rlkit.*, which the reader must
stub (they are removed before it runs). The exported TorchScript's actions are checked against tanh(mean) computed
by hand, and bad inputs against their one-line errors.

Exit status 77 (CTest: skipped) when torch for Python is missing."""
import math
import os
import subprocess
import sys
import tempfile
import types
import unittest
import warnings

try:
    import torch
    import torch.nn.functional as F
except ImportError:
    print("skipped: needs torch for Python (Debian: python3-torch)")
    sys.exit(77)

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "import-robosuite-benchmark")
OBS, HIDDEN, ACT = 5, 4, 3


def install_fake_rlkit():
    """rlkit's class names and module paths, with the attributes its Mlp policies keep (fc0.., last_fc, ...)."""
    policies = types.ModuleType("rlkit.torch.sac.policies")
    networks = types.ModuleType("rlkit.torch.networks")

    class TanhGaussianPolicy(torch.nn.Module):
        def __init__(self):
            super().__init__()
            self.hidden_activation = F.relu
            self.layer_norm = False
            self.fcs = []
            for i, (n_in, n_out) in enumerate([(OBS, HIDDEN), (HIDDEN, HIDDEN)]):
                fc = torch.nn.Linear(n_in, n_out)
                self.__setattr__(f"fc{i}", fc)
                self.fcs.append(fc)
            self.last_fc = torch.nn.Linear(HIDDEN, ACT)
            self.last_fc_log_std = torch.nn.Linear(HIDDEN, ACT)

    class MakeDeterministic(torch.nn.Module):
        def __init__(self, stochastic_policy):
            super().__init__()
            self.stochastic_policy = stochastic_policy

    class FlattenMlp(torch.nn.Module):
        def __init__(self):
            super().__init__()
            self.fc0 = torch.nn.Linear(OBS + ACT, HIDDEN)
            self.last_fc = torch.nn.Linear(HIDDEN, 1)

    for cls, module in [(TanhGaussianPolicy, policies), (MakeDeterministic, policies), (FlattenMlp, networks)]:
        cls.__module__ = module.__name__
        cls.__qualname__ = cls.__name__
        setattr(module, cls.__name__, cls)
    names = ["rlkit", "rlkit.torch", "rlkit.torch.sac"]
    sys.modules.update({name: types.ModuleType(name) for name in names})
    sys.modules[policies.__name__] = policies
    sys.modules[networks.__name__] = networks
    return policies, networks


def remove_fake_rlkit():
    for name in [n for n in sys.modules if n == "rlkit" or n.startswith("rlkit.")]:
        del sys.modules[name]


def set_known_weights(policy):
    """Small exact values, distinct per entry, with both signs (so ReLU cuts some units)."""
    for layer_index, layer in enumerate([policy.fc0, policy.fc1, policy.last_fc, policy.last_fc_log_std]):
        with torch.no_grad():
            for i in range(layer.out_features):
                layer.bias[i] = 0.125 * ((i + layer_index) % 3 - 1)
                for j in range(layer.in_features):
                    layer.weight[i, j] = 0.25 * (((3 * i + 5 * j + layer_index) % 7) - 3)


def as_lists(layer):
    return layer.weight.tolist(), layer.bias.tolist()


def hand_action(layers, observation):
    """tanh(W3 relu(W2 relu(W1 o + b1) + b2) + b3) in plain Python."""
    h = list(observation)
    for index, (weight, bias) in enumerate(layers):
        h = [sum(w * x for w, x in zip(row, h)) + b for row, b in zip(weight, bias)]
        h = [max(0.0, v) for v in h] if index < len(layers) - 1 else [math.tanh(v) for v in h]
    return h


def run_script(*args):
    return subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True)


class ImportRobosuiteBenchmark(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.TemporaryDirectory()
        cls.params = os.path.join(cls.dir.name, "params.pkl")
        policies, networks = install_fake_rlkit()
        torch.manual_seed(0)
        policy = policies.TanhGaussianPolicy()
        set_known_weights(policy)
        snapshot = {
            "trainer/policy": policy,
            "trainer/qf1": networks.FlattenMlp(),
            "trainer/target_qf1": networks.FlattenMlp(),
            "exploration/policy": policy,
            "evaluation/policy": policies.MakeDeterministic(policy),
        }
        with warnings.catch_warnings():  # torch cannot find the source of classes made here: expected
            warnings.simplefilter("ignore")
            torch.save(snapshot, cls.params, _use_new_zipfile_serialization=False)
        cls.layers = [as_lists(policy.fc0), as_lists(policy.fc1), as_lists(policy.last_fc)]
        remove_fake_rlkit()  # the reader must do without these classes, as without rlkit

    @classmethod
    def tearDownClass(cls):
        cls.dir.cleanup()

    def test_file_is_the_old_non_zip_format(self):
        with open(self.params, "rb") as file:
            head = file.read(4)
        self.assertEqual(head[:2], b"\x80\x02")  # a pickle (protocol 2) first, the magic number
        self.assertNotEqual(head[:2], b"PK")

    def test_exported_policy_is_tanh_of_the_mean_head(self):
        out = os.path.join(self.dir.name, "policy.pt")
        result = run_script(self.params, out)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn(f"{OBS} -> {HIDDEN} -> {HIDDEN} -> {ACT}", result.stdout)
        module = torch.jit.load(out)
        observations = [[0.5, -1.0, 0.25, 2.0, -0.75], [0.0] * OBS, [-2.0, 1.5, 1.0, -0.5, 0.125]]
        batch = module(torch.tensor(observations, dtype=torch.float32))
        self.assertEqual(tuple(batch.shape), (3, ACT))
        for row, observation in zip(batch.tolist(), observations):
            for got, want in zip(row, hand_action(self.layers, observation)):
                self.assertAlmostEqual(got, want, places=6)
        single = module(torch.tensor(observations[0], dtype=torch.float32))  # [O] -> [A], as etank may call it
        self.assertEqual(tuple(single.shape), (ACT,))
        self.assertTrue(any(abs(v) > 0.1 for v in single.tolist()))  # not a vacuous all-zero network

    def test_evaluation_policy_unwraps_to_the_same_network(self):
        a, b = (os.path.join(self.dir.name, name) for name in ("a.pt", "b.pt"))
        self.assertEqual(run_script(self.params, a).returncode, 0)
        self.assertEqual(run_script(self.params, b, "--key", "evaluation/policy").returncode, 0)
        observation = torch.tensor([0.5, -1.0, 0.25, 2.0, -0.75])
        self.assertTrue(torch.equal(torch.jit.load(a)(observation), torch.jit.load(b)(observation)))

    def test_bad_inputs_fail_with_one_line(self):
        missing = run_script(os.path.join(self.dir.name, "none.pkl"), os.path.join(self.dir.name, "x.pt"))
        not_torch = os.path.join(self.dir.name, "lfs-pointer.pkl")
        with open(not_torch, "w") as file:
            file.write("version https://git-lfs.github.com/spec/v1\noid sha256:0\nsize 980519\n")
        pointer = run_script(not_torch, os.path.join(self.dir.name, "y.pt"))
        no_key = run_script(self.params, os.path.join(self.dir.name, "z.pt"), "--key", "trainer/nothing")
        for result, words in [(missing, "no such file"), (pointer, "not a readable torch.save file"),
                              (no_key, "no 'trainer/nothing'")]:
            self.assertEqual(result.returncode, 1)
            self.assertIn(words, result.stderr)
            self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)


if __name__ == "__main__":
    unittest.main()
