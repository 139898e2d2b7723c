#!/usr/bin/python3
"""The toy RL loop with real processes (ctest rl.toy_loop, label integration).

tools/rl/toy_server.py runs as a process on a free loopback port; `robostral-sim rollouts` samples it:
every answer is accepted by the planner's own native parser and validator (no rejected call), its
logprobs are the server's, and the trainer recomputes the same log π from the request and frame file
the rollout folder stored (the on-policy check the loop relies on). Then tools/rl/train_loop.py runs
two updates end to end and writes its curve, figures and weights.
Run: ROBOSTRAL_SIM=build/sim/robostral-sim /usr/bin/python3 -m unittest -v test_toy_rl_loop
"""

import csv
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import torch

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..")
sys.path.insert(0, os.path.join(ROOT, "tools", "rl"))
import toy_policy  # noqa: E402
import train_loop  # noqa: E402

SIM = os.environ.get("ROBOSTRAL_SIM", os.path.join(ROOT, "build", "sim", "robostral-sim"))


def trained_weights(path, seed=3):
    """A non-uniform policy, so that the logprobs compared below differ from answer to answer."""
    policy = toy_policy.ToyPolicy(seed)
    with torch.no_grad():
        policy.out.weight.copy_(torch.randn(policy.out.weight.shape, generator=torch.Generator().manual_seed(seed)))
        policy.out.bias.copy_(torch.tensor([-3.0] + [0.0] * (len(toy_policy.CANDIDATES) - 1)))  # rarely STOP
    toy_policy.save_weights(policy, path, update=1)
    return policy


class ToyServerRolloutsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="toy_rl_loop_test")
        cls.weights = os.path.join(cls.tmp, "weights.pt")
        cls.policy = trained_weights(cls.weights)
        cls.server, cls.url = train_loop.start_server(cls.weights, seed=0)
        cls.out = os.path.join(cls.tmp, "rollouts")
        with open(os.path.join(cls.tmp, "sim.log"), "w") as log:
            train_loop.rollouts(SIM, cls.url, "2", cls.out, 3, 1.0, 5, 6, log)

    @classmethod
    def tearDownClass(cls):
        cls.server.terminate()
        cls.server.wait()
        shutil.rmtree(cls.tmp)

    def calls(self):
        return train_loop.read_jsonl(os.path.join(self.out, "calls-*.jsonl"))

    def test_every_answer_is_a_candidate_the_planner_accepts(self):
        calls = self.calls()
        self.assertGreater(len(calls), 6)
        for call in calls:
            self.assertIn(call["answer"], toy_policy.CANDIDATES)
            self.assertEqual(call["outcome"], "waypoint", call)  # a STOP is a waypoint too
            self.assertFalse(call["reason"], call)

    def test_the_trainer_recomputes_the_servers_logprobs_from_the_stored_request(self):
        batch = train_loop.load_batch(self.out)
        self.assertEqual(len(batch), len(self.calls()))
        self.assertEqual(batch.skipped, {"no_logprobs": 0, "unknown_answer": 0})
        with torch.no_grad():
            recomputed = train_loop.sampled_logprobs(self.policy, batch, 1.0)
        self.assertTrue(torch.allclose(recomputed, batch.old_logprobs, atol=1e-5),
                        (recomputed - batch.old_logprobs).abs().max())
        self.assertGreater(len(set(batch.actions.tolist())), 1)

    def test_the_rollouts_carry_rewards_and_advantages(self):
        rollouts = train_loop.read_jsonl(os.path.join(self.out, "rollouts-*.jsonl"))
        self.assertEqual(len(rollouts), 6)
        for rollout in rollouts:
            self.assertAlmostEqual(rollout["reward"], -max(2.0, rollout["distance_to_goal_m"]))
        figures = train_loop.rollout_figures(self.out)
        self.assertEqual(figures["rollouts"], 6)


class TrainLoopTest(unittest.TestCase):
    def test_two_updates_write_the_curve_the_figures_and_the_weights(self):
        tmp = tempfile.mkdtemp(prefix="toy_train_loop_test")
        self.addCleanup(shutil.rmtree, tmp)
        subprocess.run([sys.executable, os.path.join(ROOT, "tools", "rl", "train_loop.py"), "--out", tmp, "--sim", SIM,
                        "--updates", "2", "--episodes", "2", "--holdout-episodes", "1", "--group", "2",
                        "--max-calls", "3"], check=True, stdout=subprocess.DEVNULL)
        with open(os.path.join(tmp, "curve.csv")) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual([int(r["update"]) for r in rows], [0, 1])
        for row in rows:
            self.assertEqual(int(row["rollouts"]), 4)
            self.assertLess(float(row["max_abs_log_ratio"]), 1e-5)  # the server ran the trainer's weights
        with open(os.path.join(tmp, "curve.png"), "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
        with open(os.path.join(tmp, "summary.json")) as f:
            summary = json.load(f)
        for when in ("start", "end"):
            self.assertEqual(summary[when]["holdout_greedy"]["rollouts"], 1)
            self.assertEqual(summary[when]["train_greedy"]["rollouts"], 2)
        self.assertEqual(toy_policy.load_weights(toy_policy.ToyPolicy(), os.path.join(tmp, "weights.pt")), 2)


if __name__ == "__main__":
    unittest.main()
