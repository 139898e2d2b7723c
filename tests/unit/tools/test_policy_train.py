#!/usr/bin/python3
"""Tests of tools/policy/train.py on a tiny synthetic data set (ctest: policy.train and
policy.train_ddp, label unit).

The data set comes from tools/policy/synthetic_data.py: synthetic test data in docs/policy.md's
"Training data" format, not from the simulator. Run with Debian's interpreter, python3-torch and
python3-pil: /usr/bin/python3 -m unittest -v test_policy_train (from this folder).
"""

import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

import numpy as np
import torch

TOOLS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "tools", "policy")
sys.path.insert(0, TOOLS)
import synthetic_data  # noqa: E402
import train  # noqa: E402

REFERENCE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "data", "policy")
TINY = ["--image-width", "16", "--image-height", "12", "--patch", "4", "--width", "32", "--depth", "1",
        "--heads", "2", "--batch-size", "8", "--threads", "1", "--log-every", "1000", "--warmup", "20"]


class PolicyTrainTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        torch.set_num_threads(1)
        cls.tmp = tempfile.mkdtemp(prefix="policy_train_test")
        cls.data = os.path.join(cls.tmp, "data")
        synthetic_data.write_dataset(cls.data, samples=48, shards=4, seed=3)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def out(self, name):
        return os.path.join(self.tmp, name)

    def run_train(self, name, *extra):
        return train.train(["--data", self.data, "--out", self.out(name)] + TINY + list(extra))

    def test_scheduler_matches_the_runtime_fixture(self):
        with open(os.path.join(REFERENCE, "scheduler_reference.json")) as f:
            cases = json.load(f)["cases"]
        for case in cases:
            cfg = case["config"]
            ours = train.make_alphas_cumprod(cfg["beta_schedule"], cfg["train_timesteps"], cfg["beta_start"],
                                             cfg["beta_end"])
            np.testing.assert_allclose(ours, case["alphas_cumprod"], rtol=1e-12)

    def test_stream_is_deterministic_split_and_resumable(self):
        meta = train.read_dataset(self.data)

        def keys(stream, n):
            refs = stream.sample_refs(stream.start_batch * stream.batch_size)
            return [next(refs) for _ in range(n)]

        one = train.ShardStream(self.data, meta, 4, seed=5)
        self.assertEqual(keys(one, 60), keys(train.ShardStream(self.data, meta, 4, seed=5), 60))
        self.assertNotEqual(keys(one, 60), keys(train.ShardStream(self.data, meta, 4, seed=6), 60))
        # Resuming at batch 7 continues the same stream (epoch 0 holds 48 samples: this crosses it).
        self.assertEqual(keys(train.ShardStream(self.data, meta, 4, seed=5, start_batch=7), 40), keys(one, 68)[28:])
        # Two ranks split every epoch's shards: disjoint, and together the whole epoch.
        r0 = keys(train.ShardStream(self.data, meta, 4, seed=5, rank=0, world=2), 24)
        r1 = keys(train.ShardStream(self.data, meta, 4, seed=5, rank=1, world=2), 24)
        self.assertEqual(sorted(r0 + r1), sorted(keys(one, 48)))
        # Batches are the same with two DataLoader workers as with none.
        def batches(workers):
            loader = torch.utils.data.DataLoader(train.ShardStream(self.data, meta, 4, seed=5), batch_size=None,
                                                 num_workers=workers)
            it = iter(loader)
            return [next(it)["actions"] for _ in range(5)]
        for a, b in zip(batches(0), batches(2)):
            self.assertTrue(torch.equal(a, b))

    def test_smoke_training_lowers_the_loss_and_exports_the_contract(self):
        self.assertEqual(self.run_train("smoke", "--steps", "300", "--workers", "0"), 0)
        with open(self.out("smoke/loss.csv")) as f:
            losses = [float(line.split(",")[1]) for line in f.read().splitlines()[1:]]
        self.assertEqual(len(losses), 300)
        first, last = np.mean(losses[:30]), np.mean(losses[-30:])
        self.assertLess(last, 0.6 * first, f"loss {first:.3f} → {last:.3f}")
        for name in ("model.pt", "loss.png", "model_card.md", "policy.yaml", "checkpoint.pt"):
            self.assertTrue(os.path.exists(self.out("smoke/" + name)), name)
        with open(self.out("smoke/loss.png"), "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
        with open(self.out("smoke/policy.yaml")) as f:
            yaml_text = f.read()
        for key in ("image_width: 16", "image_height: 12", "action_scale: [0.05, 0.05, 0.1]",
                    "beta_schedule: squared_cosine", "train_timesteps: 100", "prediction: epsilon"):
            self.assertIn(key, yaml_text)
        with open(self.out("smoke/model_card.md")) as f:
            card = f.read()
        self.assertIn("## Evaluation", card)
        self.assertIn("parameters:", card)

        # The contract: seven float32 inputs, B = 1, → [1, N, 3] float32.
        extra = {"robostral_policy.json": ""}
        model = torch.jit.load(self.out("smoke/model.pt"), _extra_files=extra)
        metadata = json.loads(extra["robostral_policy.json"])
        self.assertEqual(metadata["action_scale"], [0.05, 0.05, 0.1])
        self.assertEqual(metadata["format"], "robostral-policy-model/2")  # what the daemon's loader checks
        # Contract 2: robot = size and maximum velocities, odometry = motion since the context and velocity.
        inputs = (torch.randn(1, 30, 3), torch.tensor([42.0]), torch.tensor([[1.0, 0.5, 0.6, 1.5, 0.2, 0.1]]),
                  torch.tensor([[0.9, 0.3, 0.45, 0.45, 1.0]]), torch.tensor([[0.1, 0.0, 0.02, 0.3, 0.0, 0.1]]),
                  torch.randn(1, 3, 12, 16), torch.randn(1, 3, 12, 16))
        with torch.no_grad():
            out = model(*inputs)
        self.assertEqual(tuple(out.shape), (1, 30, 3))
        self.assertEqual(out.dtype, torch.float32)
        self.assertTrue(torch.isfinite(out).all())
        self.assertGreater(out.abs().max().item(), 0.0)  # trained: no longer adaLN-Zero's all-zero output

    def test_resume_gives_the_weights_of_an_uninterrupted_run(self):
        common = ["--steps", "40", "--checkpoint-every", "1000", "--workers", "1"]
        self.assertEqual(self.run_train("straight", *common), 0)
        self.assertEqual(self.run_train("resumed", *common, "--stop-at", "17"), 0)
        self.assertFalse(os.path.exists(self.out("resumed/model.pt")))
        self.assertEqual(torch.load(self.out("resumed/checkpoint.pt"))["step"], 17)
        self.assertEqual(self.run_train("resumed", *common, "--resume"), 0)
        a = torch.load(self.out("straight/checkpoint.pt"))
        b = torch.load(self.out("resumed/checkpoint.pt"))
        self.assertEqual(b["step"], 40)
        for part in ("model", "ema"):
            for k in a[part]:
                self.assertTrue(torch.equal(a[part][k], b[part][k]), f"{part}.{k}")
        self.assertEqual([r[1] for r in a["history"]], [r[1] for r in b["history"]])

    def test_sigterm_checkpoints_and_resume_finishes(self):
        out = self.out("signalled")
        cmd = [sys.executable, os.path.join(TOOLS, "train.py"), "--data", self.data, "--out", out] + TINY + \
            ["--steps", "100000", "--checkpoint-every", "100000", "--log-every", "5", "--workers", "1"]
        proc = subprocess.Popen(cmd, stderr=subprocess.PIPE, text=True)
        for line in proc.stderr:
            if line.startswith("step "):
                break
        proc.terminate()
        rest = proc.stderr.read()
        proc.stderr.close()
        self.assertEqual(proc.wait(timeout=60), 128 + 15, rest)
        step = torch.load(os.path.join(out, "checkpoint.pt"))["step"]
        self.assertGreaterEqual(step, 5)
        self.assertIn(f"stopped at step {step}", rest)
        self.assertEqual(train.train(["--data", self.data, "--out", out] + TINY +
                                     ["--steps", str(step + 3), "--workers", "0", "--resume"]), 0)
        self.assertEqual(torch.load(os.path.join(out, "checkpoint.pt"))["step"], step + 3)


class PolicyTrainDdpTest(unittest.TestCase):
    """Two CPU processes under torchrun (gloo) end with identical weights."""


    def test_two_processes_end_with_identical_weights(self):
        with tempfile.TemporaryDirectory(prefix="policy_train_ddp") as tmp:
            data = os.path.join(tmp, "data")
            synthetic_data.write_dataset(data, samples=32, shards=4, seed=4)
            # tools/policy/torchrun.py: torchrun with Debian 12's launcher bug fixed (see there).
            cmd = [sys.executable, os.path.join(TOOLS, "torchrun.py"), "--standalone", "--nproc_per_node=2",
                   os.path.join(TOOLS, "train.py"), "--data", data, "--out", os.path.join(tmp, "out"),
                   "--steps", "20", "--workers", "0", "--print-digest"] + TINY
            env = dict(os.environ, OMP_NUM_THREADS="1")
            result = subprocess.run(cmd, capture_output=True, text=True, timeout=300, env=env)
            self.assertEqual(result.returncode, 0, result.stderr[-3000:])
            digests = dict(re.findall(r"rank (\d) step 20 digest ([0-9a-f]+)", result.stdout))
            self.assertEqual(sorted(digests), ["0", "1"], result.stdout)
            self.assertEqual(digests["0"], digests["1"])
            self.assertTrue(os.path.exists(os.path.join(tmp, "out", "model.pt")))
            with open(os.path.join(tmp, "out", "model_card.md")) as f:
                card = f.read()
            self.assertIn("world size): 2", card)


if __name__ == "__main__":
    unittest.main()
