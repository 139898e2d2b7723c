#!/usr/bin/python3
"""The reinforcement-learning loop end to end, on a toy policy: sample, simulate, reward, update.

  /usr/bin/python3 tools/rl/train_loop.py --out DIR [--updates 300] [--episodes 8] [--group 4]
      [--temperature 1.0] [--max-calls 12] [--seed 1] [--lr 0.01] [--eps-high 0.2] [--fresh-episodes]

Each update runs `robostral-sim rollouts` against tools/rl/toy_server.py (started here, on a free
loopback port) on the same training episodes with a fresh sampling seed per update (or, with
--fresh-episodes, on newly sampled episodes every update); reads the rollout
files (docs/rl.md, "Rollout format"); recomputes log π_θ of every sampled answer from the request the
planner built (its newest frame from the frame files, its instruction, its image count); minimises
tools/rl/cispo.py's loss with the server's log-probabilities as π_old and the files' group-relative
advantages; and writes the weights the server reloads for the next update. Before the first and after
the last update it evaluates the policy on held-out episodes (another sampler seed) the same way.

Writes into DIR: train-episodes.jsonl and holdout-episodes.jsonl (robostral-sim episodes), weights.pt,
curve.csv (one row per update), curve.png (mean reward per update and its trailing mean),
summary.json (start and end figures, held-out figures, wall time, the command), and rollouts/ (the
latest update's rollout folder; the evaluations' under eval-*/).
"""

import argparse
import csv
import glob
import json
import math
import os
import shutil
import subprocess
import sys
import time
import urllib.request

import numpy as np
import torch

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(ROOT, "tools", "policy"))
import cispo  # noqa: E402
import toy_policy  # noqa: E402
from train import write_png  # noqa: E402  (tools/policy/train.py's dependency-free PNG writer)

CURVE_FIELDS = ("update", "mean_reward", "success_rate", "oracle_success_rate", "mean_distance_m", "rollouts",
                "calls", "trained_calls", "zero_advantage_calls", "stop_share", "loss", "max_abs_log_ratio",
                "clip_fraction", "rollout_s", "train_s")


# ---------------------------------------------------------------------------------------------
# Rollout files.


def read_jsonl(pattern):
    rows = []
    for path in sorted(glob.glob(pattern)):
        with open(path) as f:
            rows.extend(json.loads(line) for line in f if line.strip())
    return rows


def rollout_figures(folder):
    """Mean reward, success rates and distance over the folder's rollouts-*.jsonl."""
    rollouts = read_jsonl(os.path.join(folder, "rollouts-*.jsonl"))
    if not rollouts:
        raise RuntimeError("no rollouts in %s" % folder)
    n = float(len(rollouts))
    return {
        "rollouts": len(rollouts),
        "mean_reward": sum(r["reward"] for r in rollouts) / n,
        "success_rate": sum(1 for r in rollouts if r["success"]) / n,
        "oracle_success_rate": sum(1 for r in rollouts if r["oracle_success"]) / n,
        "mean_distance_m": sum(r["distance_to_goal_m"] for r in rollouts) / n,
        "mean_calls": sum(r["calls"] for r in rollouts) / n,
    }


class Batch:
    """The trainable calls of a rollout folder: features (B, F), the sampled candidate (B,), π_old's
    log-probability of it (B,) and the rollout's advantage (B,); plus what was left out and why."""

    def __init__(self, features, actions, old_logprobs, advantages, skipped):
        self.features = features
        self.actions = actions
        self.old_logprobs = old_logprobs
        self.advantages = advantages
        self.skipped = skipped  # {"no_logprobs": n, "unknown_answer": n}

    def __len__(self):
        return int(self.actions.shape[0])


def load_batch(folder):
    """Every call of the folder's calls-*.jsonl whose answer is a candidate and has log-probabilities.

    π_old of an answer is the sum of its tokens' log-probabilities (one token per toy answer; a
    multi-token answer of a real model would be trained token by token instead).
    """
    read_image = toy_policy.rollout_image_reader(folder)
    features, actions, old, advantages = [], [], [], []
    skipped = {"no_logprobs": 0, "unknown_answer": 0}
    for call in read_jsonl(os.path.join(folder, "calls-*.jsonl")):
        if call.get("logprobs") is None:
            skipped["no_logprobs"] += 1
            continue
        k = toy_policy.CANDIDATE_INDEX.get(call.get("answer"))
        if k is None:
            skipped["unknown_answer"] += 1
            continue
        features.append(toy_policy.request_features(call["request"], read_image))
        actions.append(k)
        old.append(sum(token["logprob"] for token in call["logprobs"]))
        advantages.append(float(call["advantage"]))
    return Batch(torch.tensor(features, dtype=torch.float32).reshape(len(actions), toy_policy.FEATURES),
                 torch.tensor(actions, dtype=torch.long), torch.tensor(old, dtype=torch.float32),
                 torch.tensor(advantages, dtype=torch.float32), skipped)


def sampled_logprobs(policy, batch, temperature):
    """log π_θ (B,) of each call's sampled candidate, at the rollouts' temperature, with gradient."""
    log_probs = toy_policy.log_policy(policy(batch.features), temperature)
    return log_probs.gather(1, batch.actions.unsqueeze(1)).squeeze(1)


def cispo_update(policy, optimizer, batch, temperature, eps_low, eps_high, steps=1):
    """`steps` Adam steps on CISPO's loss over the whole batch (each answer one token).

    Returns the last step's loss, the largest |log π_θ − log π_old| before the first step (0 up to
    rounding when the server ran these weights: the on-policy check), and the clipped share of the
    last step's tokens.
    """
    mask = torch.ones(len(batch), 1, dtype=torch.bool)
    old = batch.old_logprobs.unsqueeze(1)
    first_gap, loss_value, clip_fraction = None, float("nan"), 0.0
    for _ in range(steps):
        logprobs = sampled_logprobs(policy, batch, temperature).unsqueeze(1)
        if first_gap is None:
            first_gap = float((logprobs.detach() - old).abs().max()) if len(batch) else 0.0
        _, clipped = cispo.clipped_importance_weights(logprobs, old, mask, eps_low, eps_high)
        loss = cispo.cispo_loss(logprobs, old, batch.advantages, mask, eps_low, eps_high)
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()
        loss_value = float(loss)
        clip_fraction = float(clipped.float().mean())
    return loss_value, first_gap, clip_fraction


# ---------------------------------------------------------------------------------------------
# Processes: the simulator and the server.


def run_sim(sim, args, log):
    command = [sim] + [str(a) for a in args]
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    log.write("$ %s\n%s" % (" ".join(command), result.stdout))
    log.flush()
    if result.returncode != 0:
        raise RuntimeError("%s exited %d:\n%s" % (" ".join(command), result.returncode, result.stdout))
    return result.stdout


def start_server(weights, seed):
    """toy_server.py on a free loopback port; returns (process, base URL)."""
    server = subprocess.Popen([sys.executable, os.path.join(HERE, "toy_server.py"), "--weights", weights,
                               "--port", "0", "--seed", str(seed)], stdout=subprocess.PIPE, text=True)
    line = server.stdout.readline().strip()
    if not line.startswith("listening on "):
        server.kill()
        raise RuntimeError("toy_server.py did not start: %r" % line)
    return server, line[len("listening on "):]


def wait_for_update(url, update, timeout_s=30.0):
    """Until the server has loaded the weights of `update` (it reloads on a changed file)."""
    deadline = time.monotonic() + timeout_s
    while True:
        with urllib.request.urlopen(url + "/health", timeout=5) as reply:
            if json.load(reply)["update"] == update:
                return
        if time.monotonic() > deadline:
            raise RuntimeError("the server did not load update %d" % update)
        time.sleep(0.05)


def rollouts(sim, url, episodes, out, group, temperature, seed, max_calls, log):
    """One `robostral-sim rollouts` run of an episode file into `out` (emptied first)."""
    shutil.rmtree(out, ignore_errors=True)  # the folder holds one run: no frames left from the last
    run_sim(sim, ["rollouts", "--vlm", url, "--episodes", episodes, "--group", group, "--temperature", temperature,
                  "--seed", seed, "--max-calls", max_calls, "--out", out], log)
    return rollout_figures(out)


# ---------------------------------------------------------------------------------------------
# The curve.


# 3 × 5 pixel glyphs for the axis labels (no font library): each row's three bits, left to right.
GLYPHS = {"0": (7, 5, 5, 5, 7), "1": (2, 6, 2, 2, 7), "2": (7, 1, 7, 4, 7), "3": (7, 1, 7, 1, 7), "4": (5, 5, 7, 1, 1),
          "5": (7, 4, 7, 1, 7), "6": (7, 4, 7, 5, 7), "7": (7, 1, 1, 1, 1), "8": (7, 5, 7, 5, 7), "9": (7, 5, 7, 1, 7),
          "-": (0, 0, 7, 0, 0)}


def draw_text(img, x, y, text, scale=2, color=(0, 0, 0)):
    """`text` (digits and minus) with its top left corner at (x, y)."""
    for glyph in text:
        for row, bits in enumerate(GLYPHS[glyph]):
            for col in range(3):
                if bits & (4 >> col):
                    img[y + row * scale:y + (row + 1) * scale, x + col * scale:x + (col + 1) * scale] = color
        x += 4 * scale


def plot_rewards(path, updates, rewards, width=640, height=360, window=20):
    """Mean reward per update in grey, its trailing `window`-update mean in blue. The y axis is the
    reward in metres (a grid line at each, labelled every other), the x axis the update (ten divisions)."""
    img = np.full((height, width, 3), 255, dtype=np.uint8)
    left, right, top, bottom = 40, width - 20, 10, height - 30
    if not rewards:
        write_png(path, width, height, img)
        return
    lo, hi = math.floor(min(rewards)), math.ceil(max(rewards))
    hi = max(hi, lo + 1)
    u0, u1 = updates[0], max(updates[-1], updates[0] + 1)

    def px(update, reward):
        x = left + (update - u0) / (u1 - u0) * (right - left)
        y = bottom - (reward - lo) / (hi - lo) * (bottom - top)
        return int(round(x)), int(round(y))

    for metre in range(lo, hi + 1):
        y = px(u0, metre)[1]
        img[y, left:right + 1] = 170 if metre % 2 == 0 else 225
        if metre % 2 == 0:
            draw_text(img, 4, max(0, y - 5), str(metre))
    for k in range(11):
        x = left + k * (right - left) // 10
        img[top:bottom + 1, x] = 225
        if k % 2 == 0:
            label = str(int(round(u0 + k * (u1 - u0) / 10)))
            draw_text(img, max(0, x - 4 * len(label)), bottom + 8, label)
    img[top:bottom + 1, left] = 0
    img[bottom, left:right + 1] = 0

    def line(points, color):
        for (x0, y0), (x1, y1) in zip(points, points[1:]):
            n = max(abs(x1 - x0), abs(y1 - y0), 1)
            for k in range(n + 1):
                x, y = x0 + (x1 - x0) * k // n, y0 + (y1 - y0) * k // n
                img[max(top, min(bottom, y)), max(left, min(right, x))] = color

    line([px(u, r) for u, r in zip(updates, rewards)], (190, 190, 190))
    smooth = [sum(rewards[max(0, i - window + 1):i + 1]) / (i + 1 - max(0, i - window + 1))
              for i in range(len(rewards))]
    line([px(u, r) for u, r in zip(updates, smooth)], (20, 60, 200))
    write_png(path, width, height, img)


# ---------------------------------------------------------------------------------------------


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--out", required=True, help="folder for the run's files")
    p.add_argument("--sim", default=os.path.join(ROOT, "build", "sim", "robostral-sim"))
    p.add_argument("--updates", type=int, default=300)
    p.add_argument("--scene", default="apartment", help="the training and held-out episodes' scene")
    p.add_argument("--episodes", type=int, default=8, help="training episodes per update")
    p.add_argument("--episode-seed", type=int, default=7, help="their sampler seed")
    p.add_argument("--fresh-episodes", action="store_true",
                   help="sample new training episodes every update (sampler seed --episode-seed + update) "
                        "instead of the same ones")
    p.add_argument("--holdout-episodes", type=int, default=16)
    p.add_argument("--holdout-seed", type=int, default=1007, help="the held-out episodes' sampler seed")
    p.add_argument("--group", type=int, default=4, help="rollouts per episode (G)")
    p.add_argument("--temperature", type=float, default=1.0)
    p.add_argument("--max-calls", type=int, default=12, help="VLM calls before a rollout is cut off")
    p.add_argument("--seed", type=int, default=1, help="the policy's initial weights and the rollouts' seeds")
    p.add_argument("--lr", type=float, default=0.01, help="Adam's learning rate")
    p.add_argument("--steps", type=int, default=2, help="Adam steps on each update's batch")
    p.add_argument("--eps-low", type=float, default=1.0, help="CISPO's ε_low (1: no lower bound, as the paper)")
    p.add_argument("--eps-high", type=float, default=0.2, help="CISPO's ε_high")
    args = p.parse_args(argv)
    for name in ("updates", "episodes", "holdout_episodes", "group", "max_calls", "steps"):
        if getattr(args, name) < (0 if name in ("updates", "holdout_episodes") else 1):
            p.error("--%s is too small" % name.replace("_", "-"))
    if args.fresh_episodes and args.episode_seed <= args.holdout_seed < args.episode_seed + args.updates:
        p.error("--holdout-seed is among the fresh training episodes' seeds")
    if not os.access(args.sim, os.X_OK):
        p.error("no robostral-sim at %s (build it, or pass --sim)" % args.sim)
    return args


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    args = parse_args(argv)
    torch.set_num_threads(1)
    os.makedirs(args.out, exist_ok=True)
    start = time.monotonic()
    log = open(os.path.join(args.out, "sim.log"), "w")
    weights = os.path.join(args.out, "weights.pt")
    policy = toy_policy.ToyPolicy(args.seed)
    toy_policy.save_weights(policy, weights, update=0)
    optimizer = torch.optim.Adam(policy.parameters(), lr=args.lr)

    train_episodes = os.path.join(args.out, "train-episodes.jsonl")
    holdout_episodes = os.path.join(args.out, "holdout-episodes.jsonl")
    run_sim(args.sim, ["episodes", "--scene", args.scene, "--count", args.episodes, "--seed", args.episode_seed,
                       "--out", train_episodes], log)
    if args.holdout_episodes:
        run_sim(args.sim, ["episodes", "--scene", args.scene, "--count", args.holdout_episodes, "--seed",
                           args.holdout_seed, "--out", holdout_episodes], log)

    server, url = start_server(weights, args.seed)
    summary = {"command": "/usr/bin/python3 tools/rl/train_loop.py " + " ".join(argv), "args": vars(args),
               "candidates": list(toy_policy.CANDIDATES)}
    try:
        def evaluate(name, update):
            wait_for_update(url, update)
            figures = {}
            if args.holdout_episodes:
                figures["holdout_sampled"] = rollouts(args.sim, url, holdout_episodes,
                                                      os.path.join(args.out, "eval-%s-holdout" % name), args.group,
                                                      args.temperature, 999, args.max_calls, log)
                figures["holdout_greedy"] = rollouts(args.sim, url, holdout_episodes,
                                                     os.path.join(args.out, "eval-%s-holdout-greedy" % name), 1, 0.0,
                                                     999, args.max_calls, log)
            figures["train_greedy"] = rollouts(args.sim, url, train_episodes,
                                               os.path.join(args.out, "eval-%s-train-greedy" % name), 1, 0.0, 999,
                                               args.max_calls, log)
            return figures

        summary["start"] = evaluate("start", 0)
        curve = []
        csv_file = open(os.path.join(args.out, "curve.csv"), "w", newline="")
        writer = csv.DictWriter(csv_file, fieldnames=CURVE_FIELDS)
        writer.writeheader()
        folder = os.path.join(args.out, "rollouts")
        for update in range(args.updates):
            t0 = time.monotonic()
            wait_for_update(url, update)
            episodes = train_episodes
            if args.fresh_episodes:  # the same sampler as the held-out set's, a new seed each update
                episodes = os.path.join(args.out, "update-episodes.jsonl")
                run_sim(args.sim, ["episodes", "--scene", args.scene, "--count", args.episodes, "--seed",
                                   args.episode_seed + update, "--out", episodes], log)
            figures = rollouts(args.sim, url, episodes, folder, args.group, args.temperature,
                               args.seed * 100003 + update, args.max_calls, log)
            t1 = time.monotonic()
            batch = load_batch(folder)
            loss, gap, clip_fraction = cispo_update(policy, optimizer, batch, args.temperature, args.eps_low,
                                                    args.eps_high, args.steps)
            toy_policy.save_weights(policy, weights, update=update + 1)
            row = {
                "update": update, "mean_reward": figures["mean_reward"], "success_rate": figures["success_rate"],
                "oracle_success_rate": figures["oracle_success_rate"], "mean_distance_m": figures["mean_distance_m"],
                "rollouts": figures["rollouts"], "calls": len(batch) + sum(batch.skipped.values()),
                "trained_calls": len(batch), "zero_advantage_calls": int((batch.advantages == 0).sum()),
                "stop_share": float((batch.actions == 0).float().mean()) if len(batch) else 0.0, "loss": loss,
                "max_abs_log_ratio": gap, "clip_fraction": clip_fraction, "rollout_s": t1 - t0,
                "train_s": time.monotonic() - t1}
            writer.writerow(row)
            csv_file.flush()
            curve.append(row)
            print("update %d: mean reward %.3f, success %.2f, %d calls, |log r| %.1e, %.1f s" %
                  (update, row["mean_reward"], row["success_rate"], row["calls"], gap, time.monotonic() - t0),
                  flush=True)
            if update % 10 == 9 or update + 1 == args.updates:
                plot_rewards(os.path.join(args.out, "curve.png"), [r["update"] for r in curve],
                             [r["mean_reward"] for r in curve])
        csv_file.close()
        summary["end"] = evaluate("end", args.updates)
        if curve:
            window = curve[:min(20, len(curve))], curve[-min(20, len(curve)):]
            summary["train_first_20"] = {k: sum(r[k] for r in window[0]) / len(window[0])
                                         for k in ("mean_reward", "success_rate", "mean_distance_m")}
            summary["train_last_20"] = {k: sum(r[k] for r in window[1]) / len(window[1])
                                        for k in ("mean_reward", "success_rate", "mean_distance_m")}
    finally:
        server.terminate()
        server.wait()
        log.close()
    summary["wall_s"] = time.monotonic() - start
    with open(os.path.join(args.out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2)
    print(json.dumps({k: v for k, v in summary.items() if k not in ("args", "candidates")}, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
