#!/usr/bin/python3
"""TEST DATA ONLY: writes a small synthetic policy data set in the documented training format.

The format is docs/policy.md's "Training data" (what `robostral-sim dataset policy` writes). The
samples here come from no simulator: the images are coloured rectangles on a noisy background and
the target chunk is a constant-velocity drive toward the waypoint's (dx, dy) with the robot's radius
setting the speed, so a network can learn something from them in a few hundred steps. They exist
for the training script's tests (tests/unit/tools/test_policy_train.py) and as an example of the
layout; never train a model to ship on them.

    /usr/bin/python3 tools/policy/synthetic_data.py OUT_DIR [--samples 64] [--shards 4] [--seed 1]
"""

import argparse
import io
import json
import math
import os
import tarfile

import numpy as np
from PIL import Image

FORMAT = "robostral-policy/1"


def _jpeg(pixels):
    buffer = io.BytesIO()
    Image.fromarray(pixels, mode="RGB").save(buffer, format="JPEG", quality=90)
    return buffer.getvalue()


def _image(rng, width, height, box):
    pixels = rng.integers(40, 80, size=(height, width, 3), dtype=np.uint8)
    x0, y0, x1, y1 = box
    pixels[y0:y1, x0:x1] = np.array([220, 60, 40], dtype=np.uint8)
    return pixels


def _add(tar, name, data):
    info = tarfile.TarInfo(name)
    info.size = len(data)
    info.mtime = 0  # byte-identical shards for a seed
    tar.addfile(info, io.BytesIO(data))


def make_sample(rng, width, height, poses, horizon_s):
    """One sample's JSON dict and its two frames (H×W×3 uint8, RGB)."""
    visible = bool(rng.random() < 0.7)
    u, v = float(rng.uniform(0.1, 0.9)), float(rng.uniform(0.55, 0.95))
    dist = float(rng.uniform(0.3, 3.0))
    bearing = float(rng.uniform(-1.0, 1.0))
    dx, dy, dtheta = dist * math.cos(bearing), dist * math.sin(bearing), float(rng.uniform(-0.5, 0.5))
    height_m, radius_m = float(rng.uniform(0.4, 1.8)), float(rng.uniform(0.15, 0.45))
    odometry = [float(rng.uniform(0.0, 0.3)), float(rng.uniform(-0.05, 0.05)), float(rng.uniform(-0.1, 0.1))]
    holonomic = bool(rng.random() < 0.5)
    # The target: constant speed (0.5–1.2 m/s, slower for wider robots) toward the goal, turning
    # toward its bearing; every step is relative to the previous pose.
    max_speed = 1.2 - radius_m
    speed = min(max_speed, dist / horizon_s)
    dt = horizon_s / poses
    turn = bearing / poses
    actions = []
    for i in range(poses):
        step = speed * dt
        if holonomic:
            actions.append([step * math.cos(bearing - turn * i), step * math.sin(bearing - turn * i), turn])
        else:
            actions.append([step, 0.0, turn])
    bx = int(round((u if visible else 0.5) * (width - 4)))
    by = int(round((v if visible else 0.5) * (height - 4)))
    context = _image(rng, width, height, (bx, by, bx + 4, by + 4))
    current = _image(rng, width, height, (max(bx - 1, 0), by, max(bx - 1, 0) + 5, by + 5))
    sample = {
        "waypoint": [1.0 if visible else 0.0, u if visible else 0.0, v if visible else 0.0, dx, dy, dtheta],
        "robot": [height_m, radius_m],
        "odometry": odometry,
        "actions": actions,
        "holonomic": holonomic,
        "velocity": [speed, 0.0, turn * poses / horizon_s],  # the chunk goes on at the speed it has
        "limits": {"vx": [max_speed, 1.0, 1.5], "vy": [max_speed if holonomic else 0.0, 1.0, 1.5],
                   "wz": [1.5, 3.0, 4.0]},
        "scene": "synthetic",
        "episode": int(rng.integers(0, 1000)),
        "perturbation": str(rng.choice(["none", "off_path", "near_wall", "turned_away"])),
        "camera": {"hfov_deg": float(rng.uniform(55, 100)), "height_m": 0.85 * height_m,
                   "pitch_deg": float(rng.uniform(0, 25))},
    }
    return sample, context, current


def write_dataset(out_dir, samples=64, shards=4, seed=1, width=16, height=12, poses=30, horizon_s=1.0):
    """Writes `samples` synthetic samples into `shards` tar shards under out_dir; returns dataset.json's dict."""
    os.makedirs(out_dir, exist_ok=True)
    rng = np.random.default_rng(seed)
    entries = []
    index = 0
    for p in range(shards):
        count = samples // shards + (1 if p < samples % shards else 0)
        name = f"policy-{0:05d}-{p:04d}.tar"
        with tarfile.open(os.path.join(out_dir, name), "w", format=tarfile.USTAR_FORMAT) as tar:
            for _ in range(count):
                sample, context, current = make_sample(rng, width, height, poses, horizon_s)
                key = f"{index:08d}"
                _add(tar, key + ".json", json.dumps(sample).encode())
                _add(tar, key + ".context.jpg", _jpeg(context))
                _add(tar, key + ".current.jpg", _jpeg(current))
                index += 1
        entries.append({"file": name, "samples": count})
    meta = {"format": FORMAT, "samples": samples, "shards": entries, "image_width": width,
            "image_height": height, "horizon_s": horizon_s, "poses": poses, "seed": seed,
            "generator": "tools/policy/synthetic_data.py (synthetic test data, not from the simulator)"}
    with open(os.path.join(out_dir, "dataset.json"), "w") as f:
        json.dump(meta, f, indent=1)
    return meta


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out")
    parser.add_argument("--samples", type=int, default=64)
    parser.add_argument("--shards", type=int, default=4)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--width", type=int, default=16)
    parser.add_argument("--height", type=int, default=12)
    args = parser.parse_args()
    write_dataset(args.out, args.samples, args.shards, args.seed, args.width, args.height)


if __name__ == "__main__":
    main()
