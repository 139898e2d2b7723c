#!/usr/bin/python3
"""Unit tests of the toy RL loop's policy, server and update (ctest rl.toy_policy, label unit).

tools/rl/toy_server.py's completion (called in-process: no socket) answers a request laid out as the
planner lays it out with one of the candidates, its logprobs entry equal to the network's log π of it
at the request's temperature, sampled with the request's seed; the server reloads changed weights;
and one CISPO update of tools/rl/train_loop.py on a hand-made rollout folder moves probability toward
the positive-advantage answer and away from the negative one. The planner's own parser accepting the
answers is checked by tests/integration/tools/test_toy_rl_loop.py, through robostral-sim rollouts.
Run: /usr/bin/python3 -m unittest -v test_toy_rl (from this folder).
"""

import base64
import io
import json
import math
import os
import shutil
import sys
import tempfile
import unittest

import torch
from PIL import Image

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "tools", "rl"))
import toy_policy  # noqa: E402
import toy_server  # noqa: E402
import train_loop  # noqa: E402


def jpeg(seed, width=64, height=48):
    """A small JPEG whose pixels depend on seed (a gradient and a bright block)."""
    image = Image.new("RGB", (width, height))
    image.putdata([((x * 4 + seed * 40) % 256, (y * 5) % 256, (seed * 70) % 256)
                   for y in range(height) for x in range(width)])
    image.paste((250, 250, 250), (seed * 7 % (width - 8), height // 2, seed * 7 % (width - 8) + 8, height))
    out = io.BytesIO()
    image.save(out, format="JPEG", quality=90)
    return out.getvalue()


def planner_request(frames, instruction="Go by the red sofa. Stop near the green door.", temperature=1.0,
                    seed=None, logprobs=True, image_url=None):
    """A body in planner/request_builder.cpp's layout; image_url(k, bytes) gives each image's URL."""
    image_url = image_url or (lambda _k, data: "data:image/jpeg;base64," + base64.b64encode(data).decode())
    content = [{"type": "text", "text": "Instruction: " + instruction}]
    for k, data in enumerate(frames):
        content.append({"type": "image_url", "image_url": {"url": image_url(k, data)}, "uuid": "cam0/%d" % k})
    content.append({"type": "text", "text": "The last image is the current view. Where should the robot go next?"})
    body = {"model": "robostral-nav-8b", "max_tokens": 128, "temperature": temperature, "stream": False,
            "messages": [{"role": "system", "content": "You guide a mobile robot."},
                         {"role": "user", "content": content}]}
    if logprobs:
        body["logprobs"] = True
    if seed is not None:
        body["seed"] = seed
    return body


def trained_policy(seed=3):
    """A policy with non-zero output weights, so its distribution depends on the features."""
    policy = toy_policy.ToyPolicy(seed)
    with torch.no_grad():
        policy.out.weight.copy_(torch.randn(policy.out.weight.shape, generator=torch.Generator().manual_seed(seed)))
    return policy


class ToyPolicyTest(unittest.TestCase):
    def test_candidates_are_native_answers_within_the_planner_limits(self):
        actions = set()
        for text in toy_policy.CANDIDATES:
            answer = json.loads(text)
            actions.add(answer["action"])
            if answer["action"] == "point":
                self.assertTrue(0 <= answer["u"] <= 1 and 0 <= answer["v"] <= 1)
            for key, limit in (("dx", 5.0), ("dy", 5.0), ("dtheta", 3.2)):
                self.assertLessEqual(abs(answer.get(key, 0.0)), limit)
        self.assertEqual(actions, {"stop", "move", "point"})
        self.assertEqual(len(set(toy_policy.CANDIDATES)), len(toy_policy.CANDIDATES))

    def test_a_fresh_policy_is_uniform_whatever_its_seed(self):
        features = torch.tensor([toy_policy.request_features(planner_request([jpeg(1)]),
                                                             toy_policy.data_url_bytes)])
        for seed in (0, 5):
            log_probs = toy_policy.log_policy(toy_policy.ToyPolicy(seed)(features), 1.0)
            self.assertTrue(torch.allclose(log_probs, torch.full_like(log_probs, -math.log(9))))

    def test_features_read_the_newest_frame_the_instruction_and_the_history_length(self):
        read = toy_policy.data_url_bytes
        base = toy_policy.request_features(planner_request([jpeg(1), jpeg(2)]), read)
        self.assertEqual(len(base), toy_policy.FEATURES)
        older_changed = toy_policy.request_features(planner_request([jpeg(5), jpeg(2)]), read)
        self.assertEqual(base, older_changed)  # only the newest frame is looked at
        newest_changed = toy_policy.request_features(planner_request([jpeg(1), jpeg(3)]), read)
        self.assertNotEqual(base, newest_changed)
        other_words = toy_policy.request_features(planner_request([jpeg(1), jpeg(2)], instruction="Find the fridge."),
                                                  read)
        self.assertNotEqual(base, other_words)
        longer = toy_policy.request_features(planner_request([jpeg(1), jpeg(1), jpeg(2)]), read)
        self.assertNotEqual(base, longer)

    def test_requests_it_cannot_read_are_refused(self):
        for body in ({}, {"messages": []}, planner_request([]),
                     planner_request([b"x"], image_url=lambda _k, _d: "data:image/jpeg;base64,@@@"),
                     planner_request([b"not a jpeg"])):
            with self.assertRaises(toy_policy.RequestError):
                toy_policy.request_features(body, toy_policy.data_url_bytes)


class ToyServerTest(unittest.TestCase):
    def setUp(self):
        self.holder = toy_server.PolicyHolder("", seed=0)
        self.holder.policy = trained_policy()
        self.frames = [jpeg(1), jpeg(4)]

    def network_log_probs(self, body, temperature):
        features = torch.tensor([toy_policy.request_features(body, toy_policy.data_url_bytes)])
        with torch.no_grad():
            return toy_policy.log_policy(self.holder.policy(features), temperature)[0]

    def test_the_answer_is_a_candidate_and_its_logprob_the_networks(self):
        for temperature in (1.0, 0.5, 1.7):
            body = planner_request(self.frames, temperature=temperature, seed=11)
            reply = toy_server.complete(self.holder, body)
            choice = reply["choices"][0]
            text = choice["message"]["content"]
            self.assertIn(text, toy_policy.CANDIDATES)
            self.assertEqual(choice["finish_reason"], "stop")
            tokens = choice["logprobs"]["content"]
            self.assertEqual("".join(t["token"] for t in tokens), text)
            expected = float(self.network_log_probs(body, temperature)[toy_policy.CANDIDATE_INDEX[text]])
            self.assertAlmostEqual(sum(t["logprob"] for t in tokens), expected, places=6)
            self.assertEqual(bytes(tokens[0]["bytes"]).decode(), text)

    def test_the_seed_repeats_the_answer_and_seeds_sample_the_distribution(self):
        body = planner_request(self.frames, seed=5)
        self.assertEqual(toy_server.complete(self.holder, body)["choices"][0]["message"]["content"],
                         toy_server.complete(self.holder, body)["choices"][0]["message"]["content"])
        counts = [0] * len(toy_policy.CANDIDATES)
        samples = 3000
        for seed in range(samples):
            text = toy_server.complete(self.holder, planner_request(self.frames, seed=seed))["choices"][0]
            counts[toy_policy.CANDIDATE_INDEX[text["message"]["content"]]] += 1
        probs = torch.exp(self.network_log_probs(planner_request(self.frames), 1.0)).tolist()
        for k, p in enumerate(probs):  # within 4 binomial standard deviations
            self.assertLess(abs(counts[k] / samples - p), 4 * math.sqrt(p * (1 - p) / samples) + 1e-3, k)

    def test_temperature_zero_is_greedy(self):
        best = int(torch.argmax(self.network_log_probs(planner_request(self.frames), 1.0)))
        for seed in range(5):
            reply = toy_server.complete(self.holder, planner_request(self.frames, temperature=0.0, seed=seed))
            self.assertEqual(reply["choices"][0]["message"]["content"], toy_policy.CANDIDATES[best])

    def test_logprobs_only_when_asked(self):
        reply = toy_server.complete(self.holder, planner_request(self.frames, logprobs=False, seed=1))
        self.assertIsNone(reply["choices"][0]["logprobs"])
        asked = planner_request(self.frames, seed=1)
        asked["top_logprobs"] = 3
        top = toy_server.complete(self.holder, asked)["choices"][0]["logprobs"]["content"][0]["top_logprobs"]
        self.assertEqual(len(top), 3)
        self.assertGreaterEqual(top[0]["logprob"], top[1]["logprob"])

    def test_bad_fields_are_refused(self):
        for key, value in (("temperature", 3.0), ("temperature", "hot"), ("seed", 1.5)):
            body = planner_request(self.frames)
            body[key] = value
            with self.assertRaises(toy_policy.RequestError):
                toy_server.complete(self.holder, body)

    def test_changed_weights_are_reloaded(self):
        tmp = tempfile.mkdtemp(prefix="toy_server_test")
        self.addCleanup(shutil.rmtree, tmp)
        path = os.path.join(tmp, "weights.pt")
        holder = toy_server.PolicyHolder(path, seed=0)
        body = planner_request(self.frames, seed=2)
        uniform = toy_server.complete(holder, body)["choices"][0]["logprobs"]["content"][0]["logprob"]
        self.assertAlmostEqual(uniform, -math.log(len(toy_policy.CANDIDATES)), places=6)
        self.assertIsNone(holder.update)
        toy_policy.save_weights(trained_policy(), path, update=7)
        reply = toy_server.complete(holder, body)
        self.assertEqual(holder.update, 7)
        self.assertEqual(reply["system_fingerprint"], "update-7")
        text = reply["choices"][0]["message"]["content"]
        self.assertAlmostEqual(reply["choices"][0]["logprobs"]["content"][0]["logprob"],
                               float(self.network_log_probs(body, 1.0)[toy_policy.CANDIDATE_INDEX[text]]), places=6)


class CispoUpdateTest(unittest.TestCase):
    """A rollout folder by hand: one frame file, two calls on the same request, one answer with a
    positive advantage and one with a negative one (plus one without logprobs and one that is not a
    candidate, which are skipped)."""

    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="toy_update_test")
        self.addCleanup(shutil.rmtree, self.tmp)
        os.makedirs(os.path.join(self.tmp, "frames"))
        with open(os.path.join(self.tmp, "frames", "0000.jpg"), "wb") as f:
            f.write(jpeg(2))
        self.request = planner_request([jpeg(2)], logprobs=False, image_url=lambda _k, _d: "frames/0000.jpg")
        self.policy = trained_policy(4)
        features = torch.tensor([toy_policy.request_features(self.request, toy_policy.rollout_image_reader(self.tmp))])
        with torch.no_grad():
            self.before = toy_policy.log_policy(self.policy(features), 1.0)[0]
        self.features = features
        self.good, self.bad = 2, 7
        lines = [self.call(self.good, 1.0), self.call(self.bad, -1.0),
                 dict(self.call(self.good, 1.0), logprobs=None), dict(self.call(self.good, 1.0), answer="STOP")]
        with open(os.path.join(self.tmp, "calls-00000.jsonl"), "w") as f:
            f.writelines(json.dumps(line) + "\n" for line in lines)

    def call(self, k, advantage):
        text = toy_policy.CANDIDATES[k]
        return {"episode": 0, "rollout": 0 if advantage > 0 else 1, "call": 0, "request": self.request,
                "answer": text, "logprobs": [{"token": text, "logprob": float(self.before[k])}],
                "outcome": "waypoint", "reward": -2.0 if advantage > 0 else -5.0, "advantage": advantage}

    def test_one_update_moves_probability_toward_the_positive_advantage(self):
        batch = train_loop.load_batch(self.tmp)
        self.assertEqual(len(batch), 2)
        self.assertEqual(batch.skipped, {"no_logprobs": 1, "unknown_answer": 1})
        optimizer = torch.optim.Adam(self.policy.parameters(), lr=0.05)
        _, gap, clip_fraction = train_loop.cispo_update(self.policy, optimizer, batch, 1.0, 1.0, 0.2, steps=1)
        self.assertLess(gap, 1e-6)  # π_old was this policy: on-policy, every ratio 1
        self.assertEqual(clip_fraction, 0.0)
        with torch.no_grad():
            after = toy_policy.log_policy(self.policy(self.features), 1.0)[0]
        self.assertGreater(float(after[self.good]), float(self.before[self.good]))
        self.assertLess(float(after[self.bad]), float(self.before[self.bad]))

    def test_the_loss_is_cispos_on_the_recomputed_logprobs(self):
        batch = train_loop.load_batch(self.tmp)
        logprobs = train_loop.sampled_logprobs(self.policy, batch, 1.0)
        self.assertTrue(torch.allclose(logprobs, batch.old_logprobs, atol=1e-6))
        # At ratio 1 CISPO's loss is −mean(Â · log π): here −(log π_good − log π_bad)/2.
        optimizer = torch.optim.SGD(self.policy.parameters(), lr=0.0)
        loss, _, _ = train_loop.cispo_update(self.policy, optimizer, batch, 1.0, 1.0, 0.2, steps=1)
        self.assertAlmostEqual(loss, -(float(self.before[self.good]) - float(self.before[self.bad])) / 2, places=5)


if __name__ == "__main__":
    unittest.main()
