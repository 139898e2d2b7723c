#!/usr/bin/python3
"""Trains the diffusion policy's DiT on a policy data set and exports it to TorchScript.

The data set is docs/policy.md's "Training data" (tar shards of JPEG + JSON, as written by
`robostral-sim dataset policy`); the exported `model.pt` meets docs/policy.md's TorchScript I/O
contract. Epsilon-prediction DDPM training with the scheduler of policy/noise_scheduler.hpp
(squared_cosine betas, T = 100 by default).

    /usr/bin/python3 tools/policy/train.py --data DATA --out OUT [--steps 5000] [--seed 1] [--resume]
    torchrun --nproc_per_node=2 tools/policy/train.py --data DATA --out OUT ...   (DDP: gloo on CPU, nccl on CUDA)

OUT receives checkpoint.pt (every --checkpoint-every steps, and on SIGTERM/SIGINT), model.pt,
loss.csv, loss.png, model_card.md and policy.yaml (the policy.diffusion keys the daemon needs).
`--resume` continues from OUT/checkpoint.pt: weights, EMA, optimizer, step and data position, so the
result equals an uninterrupted run's. Only rank 0 writes. Needs Debian's python3-torch, python3-numpy
and python3-pil (JPEG decoding).
"""

import argparse
import copy
import hashlib
import io
import json
import math
import os
import signal
import struct
import sys
import tarfile
import time
import zlib

import numpy as np
import torch
import torch.distributed as dist
import torch.nn.functional as F
from torch import nn

try:
    from PIL import Image
except ImportError:  # pragma: no cover
    Image = None

DATA_FORMAT = "robostral-policy/1"
# Contract 2 (docs/policy.md): the robot token carries the base's speed limits and the odometry token
# its velocity, so a chunk is timed for the robot that drives it.
MODEL_FORMAT = "robostral-policy-model/2"
ROBOT_FEATURES = 5   # height, radius, max vx, max vy (0: cannot slide), max ωz
MOTION_FEATURES = 6  # odometry context → current (x, y, θ), body velocity at the current frame (vx, vy, ωz)
CHECKPOINT_VERSION = 2
IMAGE_MEAN = (0.485, 0.456, 0.406)  # policy.diffusion.image_mean / image_std defaults (policy/policy_config.hpp)
IMAGE_STD = (0.229, 0.224, 0.225)
ARCH_KEYS = ("poses", "image_width", "image_height", "patch", "width", "depth", "heads", "mlp_ratio")


# ---------------------------------------------------------------------------------------------
# Scheduler: policy/noise_scheduler.hpp's betas (docs/policy.md), in float64.


def make_alphas_cumprod(schedule, train_timesteps, beta_start=1e-4, beta_end=0.02):
    T = train_timesteps
    last = max(T - 1, 1)

    def squared_cosine(t):
        return math.cos((t + 0.008) / 1.008 * math.pi / 2.0) ** 2

    betas = []
    for i in range(T):
        if schedule == "linear":
            betas.append(beta_start + (beta_end - beta_start) * i / last)
        elif schedule == "cosine":
            betas.append(beta_start + (beta_end - beta_start) * 0.5 * (1.0 - math.cos(math.pi * i / last)))
        elif schedule == "squared_cosine":
            betas.append(min(1.0 - squared_cosine((i + 1) / T) / squared_cosine(i / T), 0.999))
        else:
            raise ValueError(f"unknown beta schedule {schedule!r}")
    return np.cumprod(1.0 - np.array(betas, dtype=np.float64))


# ---------------------------------------------------------------------------------------------
# The network: a DiT (Peebles & Xie 2023) over action, conditioning and image tokens.


def timestep_embedding(t, dim: int):
    half = dim // 2
    freqs = torch.exp(-math.log(10000.0) * torch.arange(half, dtype=torch.float32, device=t.device) / half)
    args = t.float().unsqueeze(1) * freqs.unsqueeze(0)
    return torch.cat([torch.cos(args), torch.sin(args)], dim=1)


class AdaLNZeroBlock(nn.Module):
    """Pre-norm transformer block whose norms are shifted, scaled and gated from the conditioning c."""

    def __init__(self, width: int, heads: int, mlp_ratio: int):
        super().__init__()
        self.heads = heads
        self.norm1 = nn.LayerNorm(width, elementwise_affine=False, eps=1e-6)
        self.qkv = nn.Linear(width, 3 * width)
        self.proj = nn.Linear(width, width)
        self.norm2 = nn.LayerNorm(width, elementwise_affine=False, eps=1e-6)
        self.mlp = nn.Sequential(nn.Linear(width, mlp_ratio * width), nn.GELU(approximate="tanh"),
                                 nn.Linear(mlp_ratio * width, width))
        self.modulation = nn.Sequential(nn.SiLU(), nn.Linear(width, 6 * width))

    def attention(self, x):
        b, n, c = x.shape
        qkv = self.qkv(x).reshape(b, n, 3, self.heads, c // self.heads).permute(2, 0, 3, 1, 4)
        q, k, v = qkv[0], qkv[1], qkv[2]
        weights = torch.softmax(q @ k.transpose(-2, -1) / math.sqrt(c // self.heads), dim=-1)
        return self.proj((weights @ v).transpose(1, 2).reshape(b, n, c))

    def forward(self, x, c):
        shift1, scale1, gate1, shift2, scale2, gate2 = self.modulation(c).unsqueeze(1).chunk(6, dim=-1)
        x = x + gate1 * self.attention(self.norm1(x) * (1 + scale1) + shift1)
        x = x + gate2 * self.mlp(self.norm2(x) * (1 + scale2) + shift2)
        return x


class PolicyDiT(nn.Module):
    """docs/policy.md's denoiser: (x_t, t, waypoint, robot, odometry, context, current) → ε, [B, N, 3].

    Tokens: N action tokens (x_t per step + a learned position), three conditioning tokens (waypoint,
    robot, odometry), and the patches of both frames (learned position + a frame embedding). Every
    block is conditioned by adaLN-Zero on c = MLP(timestep embedding) + MLP(waypoint, robot, odometry);
    the output is read from the action tokens.
    """

    def __init__(self, poses: int, image_width: int, image_height: int, patch: int, width: int, depth: int,
                 heads: int, mlp_ratio: int = 4):
        super().__init__()
        if image_width % patch or image_height % patch:
            raise ValueError(f"image {image_width}x{image_height} is not a multiple of the patch size {patch}")
        if width % heads or width % 2:
            raise ValueError(f"width {width} must be even and a multiple of heads {heads}")
        self.width = width
        self.poses = poses
        self.action_in = nn.Linear(3, width)
        self.action_pos = nn.Parameter(torch.randn(1, poses, width) * 0.02)
        self.waypoint_in = nn.Linear(6, width)
        self.robot_in = nn.Linear(ROBOT_FEATURES, width)
        self.odometry_in = nn.Linear(MOTION_FEATURES, width)
        self.cond_kind = nn.Parameter(torch.randn(3, width) * 0.02)
        self.patch = nn.Conv2d(3, width, patch, stride=patch)
        tokens = (image_height // patch) * (image_width // patch)
        self.image_pos = nn.Parameter(torch.randn(1, tokens, width) * 0.02)
        self.frame_kind = nn.Parameter(torch.randn(2, width) * 0.02)
        self.time_mlp = nn.Sequential(nn.Linear(width, width), nn.SiLU(), nn.Linear(width, width))
        self.cond_mlp = nn.Sequential(nn.Linear(6 + ROBOT_FEATURES + MOTION_FEATURES, width), nn.SiLU(), nn.Linear(width, width))
        self.blocks = nn.ModuleList([AdaLNZeroBlock(width, heads, mlp_ratio) for _ in range(depth)])
        self.final_norm = nn.LayerNorm(width, elementwise_affine=False, eps=1e-6)
        self.final_modulation = nn.Sequential(nn.SiLU(), nn.Linear(width, 2 * width))
        self.action_out = nn.Linear(width, 3)
        self._init_weights()

    def _init_weights(self):
        for m in self.modules():
            if isinstance(m, nn.Linear):
                nn.init.xavier_uniform_(m.weight)
                nn.init.zeros_(m.bias)
        w = self.patch.weight.data
        nn.init.xavier_uniform_(w.view(w.shape[0], -1))
        nn.init.zeros_(self.patch.bias)
        # adaLN-Zero: every block starts as the identity, the output as zero.
        for block in self.blocks:
            nn.init.zeros_(block.modulation[1].weight)
            nn.init.zeros_(block.modulation[1].bias)
        for layer in (self.final_modulation[1], self.action_out):
            nn.init.zeros_(layer.weight)
            nn.init.zeros_(layer.bias)

    def image_tokens(self, image, kind: int):
        tokens = self.patch(image).flatten(2).transpose(1, 2)
        return tokens + self.image_pos + self.frame_kind[kind]

    def forward(self, noisy_actions, timestep, waypoint, robot, odometry, context_image, current_image):
        c = self.time_mlp(timestep_embedding(timestep, self.width)) + \
            self.cond_mlp(torch.cat([waypoint, robot, odometry], dim=1))
        cond = torch.stack([self.waypoint_in(waypoint), self.robot_in(robot), self.odometry_in(odometry)], dim=1)
        x = torch.cat([self.action_in(noisy_actions) + self.action_pos, cond + self.cond_kind,
                       self.image_tokens(context_image, 0), self.image_tokens(current_image, 1)], dim=1)
        for block in self.blocks:
            x = block(x, c)
        shift, scale = self.final_modulation(c).unsqueeze(1).chunk(2, dim=-1)
        x = self.final_norm(x[:, :self.poses]) * (1 + scale) + shift
        return self.action_out(x)


def build_model(arch):
    return PolicyDiT(**{k: arch[k] for k in ARCH_KEYS})


# ---------------------------------------------------------------------------------------------
# Data: docs/policy.md "Training data".


def robot_features(sample):
    """The robot token: the sample's size and the maximum velocities of its `limits`."""
    limits = sample["limits"]
    vy = limits["vy"][0] if sample["holonomic"] else 0.0
    return [*sample["robot"], limits["vx"][0], vy, limits["wz"][0]]


def motion_features(sample):
    """The odometry token: the motion since the context frame and the velocity the chunk starts from."""
    return [*sample["odometry"], *sample["velocity"]]


def read_dataset(root):
    """dataset.json's dict, with "shards" normalised to [{"file", "samples"}] in the listed order."""
    with open(os.path.join(root, "dataset.json")) as f:
        meta = json.load(f)
    if meta.get("format") != DATA_FORMAT:
        raise ValueError(f"{root}: format {meta.get('format')!r}, expected {DATA_FORMAT!r}")
    shards = []
    for entry in meta["shards"]:
        if isinstance(entry, str):  # a bare file name: count its samples
            with tarfile.open(os.path.join(root, entry)) as tar:
                entry = {"file": entry, "samples": sum(m.name.endswith(".json") for m in tar.getmembers())}
        shards.append({"file": entry["file"], "samples": int(entry["samples"])})
    if not shards:
        raise ValueError(f"{root}: no shards")
    meta["shards"] = shards
    return meta


def _mix(*values):
    """A 63-bit seed from integers (stable across processes and Python versions)."""
    digest = hashlib.sha256(",".join(str(v) for v in values).encode()).digest()
    return int.from_bytes(digest[:8], "little") >> 1


def read_shard(path):
    """{key: {"json": bytes, "context.jpg": bytes, "current.jpg": bytes}} of one tar shard."""
    groups = {}
    with tarfile.open(path) as tar:
        for member in tar:
            if not member.isfile():
                continue
            base = os.path.basename(member.name)
            key, _, kind = base.partition(".")
            groups.setdefault(os.path.join(os.path.dirname(member.name), key), {})[kind] = \
                tar.extractfile(member).read()
    for key, parts in groups.items():
        missing = {"json", "context.jpg", "current.jpg"} - parts.keys()
        if missing:
            raise ValueError(f"{path}: sample {key} lacks {sorted(missing)}")
    return groups


def decode_image(data, width, height, mean, std):
    """JPEG bytes → [3, H, W] float32, docs/policy.md's normalisation (area resize, RGB, /255, mean/std)."""
    if Image is None:
        raise RuntimeError("JPEG decoding needs PIL: apt-get install python3-pil (scripts/packages.txt)")
    with Image.open(io.BytesIO(data)) as im:
        pixels = np.asarray(im.convert("RGB"), dtype=np.uint8)
    x = torch.from_numpy(pixels.copy()).permute(2, 0, 1).float().div_(255.0)
    if x.shape[1] != height or x.shape[2] != width:
        x = F.interpolate(x.unsqueeze(0), size=(height, width), mode="area").squeeze(0)
    return (x - torch.tensor(mean).view(3, 1, 1)) / torch.tensor(std).view(3, 1, 1)


class ShardStream(torch.utils.data.IterableDataset):
    """An endless, deterministic stream of collated batches for one rank.

    Epoch e visits the shards in a permutation seeded by (seed, e); rank r of W takes every W-th
    shard of it (every W-th sample when there are fewer shards than ranks), each shard's samples in a
    permutation seeded by (seed, e, shard). Consecutive samples form batches; DataLoader worker w of
    K decodes batches w, w + K, ..., which the loader returns in order. Batch b of the stream is the
    same whatever the number of workers, so `start_batch` (the optimizer step when resuming) picks
    up exactly where a run stopped.
    """

    def __init__(self, root, meta, batch_size, seed, rank=0, world=1, start_batch=0, image_width=None,
                 image_height=None, action_scale=(0.05, 0.05, 0.1), mean=IMAGE_MEAN, std=IMAGE_STD):
        super().__init__()
        self.root, self.meta, self.batch_size, self.seed = root, meta, batch_size, seed
        self.rank, self.world, self.start_batch = rank, world, start_batch
        self.image_width = image_width or meta["image_width"]
        self.image_height = image_height or meta["image_height"]
        self.action_scale = torch.tensor(action_scale, dtype=torch.float32)
        self.mean, self.std = mean, std
        self.poses = int(meta["poses"])

    def epoch_plan(self, epoch):
        """[(shard index, sample stride, sample offset)] of this rank in an epoch."""
        shards = self.meta["shards"]
        order = np.random.default_rng(_mix(self.seed, "epoch", epoch)).permutation(len(shards)).tolist()
        if len(shards) >= self.world:
            return [(i, 1, 0) for i in order[self.rank::self.world]]
        return [(i, self.world, self.rank) for i in order]

    def _count(self, shard, stride, offset):
        n = self.meta["shards"][shard]["samples"]
        return len(range(offset, n, stride))

    def sample_refs(self, start):
        """(shard index, epoch, position in the shard's permutation) from stream position `start` on."""
        epoch = 0
        while True:
            plan = self.epoch_plan(epoch)
            total = sum(self._count(*p) for p in plan)
            if total == 0:
                raise ValueError("this rank gets no samples: fewer samples than ranks")
            if start >= total:
                start -= total
                epoch += 1
                continue
            for shard, stride, offset in plan:
                n = self._count(shard, stride, offset)
                if start >= n:
                    start -= n
                    continue
                for j in range(start, n):
                    yield shard, epoch, offset + j * stride
                start = 0
            epoch += 1

    def _load(self, shard, epoch, cache):
        if cache.get("id") != (shard, epoch):
            entry = self.meta["shards"][shard]
            groups = read_shard(os.path.join(self.root, entry["file"]))
            if len(groups) != entry["samples"]:
                raise ValueError(f"{entry['file']}: {len(groups)} samples, dataset.json says {entry['samples']}")
            keys = sorted(groups)
            perm = np.random.default_rng(_mix(self.seed, "shard", epoch, shard)).permutation(len(keys))
            cache.update(id=(shard, epoch), groups=groups, keys=[keys[p] for p in perm])
        return cache

    def decode(self, parts):
        sample = json.loads(parts["json"])
        actions = torch.tensor(sample["actions"], dtype=torch.float32)
        if actions.shape != (self.poses, 3):
            raise ValueError(f"actions of shape {tuple(actions.shape)}, expected ({self.poses}, 3)")
        return dict(
            actions=actions / self.action_scale,
            waypoint=torch.tensor(sample["waypoint"], dtype=torch.float32),
            robot=torch.tensor(robot_features(sample), dtype=torch.float32),
            odometry=torch.tensor(motion_features(sample), dtype=torch.float32),
            context_image=decode_image(parts["context.jpg"], self.image_width, self.image_height, self.mean, self.std),
            current_image=decode_image(parts["current.jpg"], self.image_width, self.image_height, self.mean, self.std))

    def __iter__(self):
        info = torch.utils.data.get_worker_info()
        worker, workers = (info.id, info.num_workers) if info else (0, 1)
        cache, pending = {}, []
        start = self.start_batch * self.batch_size
        for i, (shard, epoch, pos) in enumerate(self.sample_refs(start)):
            batch = self.start_batch + i // self.batch_size
            if batch % workers != worker:
                continue
            self._load(shard, epoch, cache)
            pending.append(self.decode(cache["groups"][cache["keys"][pos]]))
            if len(pending) == self.batch_size:
                yield {k: torch.stack([s[k] for s in pending]) for k in pending[0]}
                pending = []


def _quiet_worker(_):
    # Ctrl-C and SIGTERM reach the whole process group: the main process checkpoints and stops the workers.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_IGN)


# ---------------------------------------------------------------------------------------------
# Outputs.


def write_png(path, width, height, pixels):
    """pixels: height × width × 3 uint8 → an RGB PNG (zlib + struct, no imaging library)."""
    raw = b"".join(b"\x00" + pixels[y].tobytes() for y in range(height))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xffffffff)

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)) +
                chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def plot_loss(path, steps, losses, width=640, height=360):
    """Loss against step, log10 y axis: every step in grey, a trailing 50-step mean in blue.

    Grid lines at every power of ten (dark) and its 2× and 5× (light); x grid every tenth of the run.
    """
    img = np.full((height, width, 3), 255, dtype=np.uint8)
    left, right, top, bottom = 40, width - 10, 10, height - 30
    losses = np.maximum(np.asarray(losses, dtype=np.float64), 1e-8)
    if len(losses) == 0:
        write_png(path, width, height, img)
        return
    lo, hi = math.floor(math.log10(losses.min())), math.ceil(math.log10(losses.max()))
    hi = max(hi, lo + 1)
    s0, s1 = steps[0], max(steps[-1], steps[0] + 1)

    def px(step, loss):
        x = left + (step - s0) / (s1 - s0) * (right - left)
        y = bottom - (math.log10(loss) - lo) / (hi - lo) * (bottom - top)
        return int(round(x)), int(round(y))

    for decade in range(lo, hi + 1):
        for mult, shade in ((1, 170), (2, 225), (5, 225)):
            value = mult * 10.0 ** decade
            if value <= 10.0 ** hi:
                img[px(s0, value)[1], left:right + 1] = shade
    for k in range(11):
        img[top:bottom + 1, left + k * (right - left) // 10] = 225
    img[top:bottom + 1, left] = 0
    img[bottom, left:right + 1] = 0

    def line(points, color):
        for (x0, y0), (x1, y1) in zip(points, points[1:]):
            n = max(abs(x1 - x0), abs(y1 - y0), 1)
            for k in range(n + 1):
                x, y = x0 + (x1 - x0) * k // n, y0 + (y1 - y0) * k // n
                img[max(top, min(bottom, y)), max(left, min(right, x))] = color

    line([px(s, l) for s, l in zip(steps, losses)], (190, 190, 190))
    sums = np.concatenate([[0.0], np.cumsum(losses)])
    first = np.maximum(np.arange(len(losses)) - 49, 0)
    smooth = (sums[1:] - sums[first]) / (np.arange(len(losses)) + 1 - first)
    line([px(s, l) for s, l in zip(steps, smooth)], (20, 60, 200))
    write_png(path, width, height, img)


def policy_yaml(args, meta, model_file):
    scale = ", ".join(f"{v:g}" for v in args.action_scale)
    return f"""# policy.diffusion keys for the model trained by tools/policy/train.py (docs/policy.md, docs/configuration.md)
policy:
  kind: diffusion
  chunk_poses: {meta['poses']}
  horizon_s: {meta.get('horizon_s', 1.0):g}
  diffusion:
    model_path: {model_file}
    image_width: {args.image_width}
    image_height: {args.image_height}
    image_mean: [{', '.join(f'{v:g}' for v in IMAGE_MEAN)}]
    image_std: [{', '.join(f'{v:g}' for v in IMAGE_STD)}]
    action_scale: [{scale}]
    action_steps: incremental
    scheduler:
      kind: ddim
      beta_schedule: {args.beta_schedule}
      train_timesteps: {args.train_timesteps}
      prediction: epsilon
      clip_sample: true
      clip_range: 1.0
      eta: 0.0
      inference_steps: 10
"""


def model_card(args, meta, params, history, wall_s, world, command):
    final = np.mean([row[1] for row in history[-100:]]) if history else float("nan")
    data_keys = {k: v for k, v in meta.items() if k != "shards"}
    return f"""# Diffusion policy model card

Trained by `tools/policy/train.py` (docs/policy.md: "TorchScript I/O contract", "Training data").

## Training

* command: `{command}`
* processes (DDP world size): {world}; batch {args.batch_size} per process, {args.batch_size * world} per step
* seed: {args.seed}
* steps: {len(history) and history[-1][0]} of {args.steps}; wall time {wall_s:.0f} s (summed over resumed runs)
* final loss (ε-MSE, mean of the last {min(100, len(history))} steps): {final:.4f}; curve in `loss.png`, `loss.csv`
* optimizer: AdamW, lr {args.lr:g}, {args.warmup} warm-up steps then cosine to {args.lr * 0.1:g}, weight decay {args.weight_decay:g}, gradient clip {args.grad_clip:g}; EMA {args.ema:g} (the exported weights {'are the EMA' if args.ema > 0 else 'are the raw weights'})

## Model

* DiT, adaLN-Zero: width {args.width}, depth {args.depth}, {args.heads} heads, MLP ×{args.mlp_ratio}, {args.patch}×{args.patch} patches
  of {args.image_width}×{args.image_height} images ({2 * (args.image_width // args.patch) * (args.image_height // args.patch)} image tokens, 3 conditioning tokens, {meta['poses']} action tokens)
* parameters: {params}
* prediction: epsilon; scheduler {args.beta_schedule}, train_timesteps {args.train_timesteps}
* action_scale (m, m, rad per step): {list(args.action_scale)}; action_steps: incremental
* image normalisation: mean {list(IMAGE_MEAN)}, std {list(IMAGE_STD)} (RGB, on pixel / 255)
* daemon configuration: `policy.yaml`

## Data

* path: `{os.path.abspath(args.data)}`
* {meta['samples']} samples in {len(meta['shards'])} shards; dataset.json: `{json.dumps(data_keys)}`

## Evaluation

_Not yet filled: the evaluation step (`eval --mode both` on unseen seeds and scenes, wall contacts,
SPL, SR, the intrinsics test of issue 16) writes its figures here._
"""


# ---------------------------------------------------------------------------------------------
# Training.


def parse_args(argv):
    p = argparse.ArgumentParser(description="Train the diffusion policy DiT (docs/policy.md).")
    p.add_argument("--data", required=True, help="data set folder (dataset.json + shards)")
    p.add_argument("--out", required=True, help="output folder")
    p.add_argument("--steps", type=int, default=5000)
    p.add_argument("--batch-size", type=int, default=32, help="per process")
    p.add_argument("--lr", type=float, default=3e-4)
    p.add_argument("--warmup", type=int, default=200)
    p.add_argument("--weight-decay", type=float, default=0.0)
    p.add_argument("--grad-clip", type=float, default=1.0)
    p.add_argument("--ema", type=float, default=0.999, help="EMA decay of the exported weights; 0: none")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--image-width", type=int, default=64)
    p.add_argument("--image-height", type=int, default=48)
    p.add_argument("--patch", type=int, default=8)
    p.add_argument("--width", type=int, default=128)
    p.add_argument("--depth", type=int, default=4)
    p.add_argument("--heads", type=int, default=4)
    p.add_argument("--mlp-ratio", type=int, default=4)
    p.add_argument("--action-scale", type=lambda s: [float(v) for v in s.split(",")], default=[0.05, 0.05, 0.1],
                   help="m,m,rad per step = one network unit (policy.diffusion.action_scale)")
    p.add_argument("--beta-schedule", default="squared_cosine", choices=["linear", "cosine", "squared_cosine"])
    p.add_argument("--train-timesteps", type=int, default=100)
    p.add_argument("--workers", type=int, default=1, help="DataLoader worker processes per rank")
    p.add_argument("--threads", type=int, default=0, help="torch threads per process; 0: cores / local ranks")
    p.add_argument("--device", default="auto", choices=["auto", "cpu", "cuda"])
    p.add_argument("--checkpoint-every", type=int, default=250)
    p.add_argument("--log-every", type=int, default=50)
    p.add_argument("--resume", action="store_true", help="continue from OUT/checkpoint.pt when it exists")
    p.add_argument("--stop-at", type=int, default=0, help="checkpoint and stop at this step (as if interrupted)")
    p.add_argument("--print-digest", action="store_true", help="every rank prints a digest of its final weights")
    args = p.parse_args(argv)
    if len(args.action_scale) != 3 or min(args.action_scale) <= 0:
        p.error("--action-scale needs three positive numbers")
    return args


def weights_digest(module):
    h = hashlib.sha256()
    for name, tensor in sorted(module.state_dict().items()):
        h.update(name.encode())
        h.update(tensor.detach().cpu().contiguous().numpy().tobytes())
    return h.hexdigest()


def learning_rate(args, step):
    if step < args.warmup:
        return args.lr * (step + 1) / args.warmup
    progress = (step - args.warmup) / max(1, args.steps - args.warmup)
    return args.lr * (0.1 + 0.9 * 0.5 * (1.0 + math.cos(math.pi * min(1.0, progress))))


def _atomic_save(obj, path):
    tmp = path + ".tmp"
    torch.save(obj, tmp)
    os.replace(tmp, path)


def export(model, arch, args, meta, path):
    """Scripts `model` (CPU, eval), saves it with metadata, reloads it and checks one contract call."""
    model = copy.deepcopy(model).cpu().eval()
    scripted = torch.jit.script(model)
    metadata = dict(format=MODEL_FORMAT, arch=arch, action_scale=list(args.action_scale),
                    action_steps="incremental", prediction="epsilon", beta_schedule=args.beta_schedule,
                    train_timesteps=args.train_timesteps, image_width=args.image_width,
                    image_height=args.image_height, image_mean=list(IMAGE_MEAN), image_std=list(IMAGE_STD),
                    horizon_s=meta.get("horizon_s", 1.0), seed=args.seed)
    torch.jit.save(scripted, path, _extra_files={"robostral_policy.json": json.dumps(metadata)})
    loaded = torch.jit.load(path)
    inputs = contract_inputs(arch["poses"], arch["image_width"], arch["image_height"])
    with torch.no_grad():
        out, ref = loaded(*inputs), model(*inputs)
    if out.shape != (1, arch["poses"], 3) or out.dtype != torch.float32 or not torch.allclose(out, ref, atol=1e-5):
        raise RuntimeError(f"exported model fails the contract check: {tuple(out.shape)} {out.dtype}")


def contract_inputs(poses, width, height, batch=1):
    g = torch.Generator().manual_seed(0)
    return (torch.randn(batch, poses, 3, generator=g), torch.full((batch,), 37.0),
            torch.tensor([[1.0, 0.55, 0.7, 1.8, -0.3, 0.4]]).repeat(batch, 1), torch.tensor([[0.9, 0.3, 0.45, 0.45, 1.0]]).repeat(batch, 1),
            torch.tensor([[0.25, 0.02, 0.05, 0.3, 0.0, 0.1]]).repeat(batch, 1), torch.randn(batch, 3, height, width, generator=g),
            torch.randn(batch, 3, height, width, generator=g))


def train(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    command = " ".join(["/usr/bin/python3", "tools/policy/train.py"] + (sys.argv[1:] if argv is None else list(argv)))
    world = int(os.environ.get("WORLD_SIZE", "1"))
    rank = int(os.environ.get("RANK", "0"))
    local_rank = int(os.environ.get("LOCAL_RANK", "0"))
    local_world = int(os.environ.get("LOCAL_WORLD_SIZE", str(world)))
    use_cuda = args.device == "cuda" or (args.device == "auto" and torch.cuda.is_available())
    device = torch.device(f"cuda:{local_rank}" if use_cuda else "cpu")
    if use_cuda:
        torch.cuda.set_device(device)
    if world > 1:
        dist.init_process_group("nccl" if use_cuda else "gloo")
    torch.set_num_threads(args.threads or max(1, (os.cpu_count() or 1) // local_world))
    if args.workers > 0 and torch.multiprocessing.get_start_method(allow_none=True) is None:
        torch.multiprocessing.set_start_method("fork" if sys.platform != "win32" else "spawn")
    if world > 1:
        command = f"torchrun --nproc_per_node={local_world} " + command.split(" ", 1)[1]

    meta = read_dataset(args.data)
    arch = dict(poses=int(meta["poses"]), image_width=args.image_width, image_height=args.image_height,
                patch=args.patch, width=args.width, depth=args.depth, heads=args.heads, mlp_ratio=args.mlp_ratio)
    torch.manual_seed(args.seed)
    model = build_model(arch).to(device)
    ema = copy.deepcopy(model).eval() if args.ema > 0 else None
    params = sum(p.numel() for p in model.parameters())
    decay, no_decay = [], []
    for name, p in model.named_parameters():
        (decay if p.dim() >= 2 and "pos" not in name and "kind" not in name else no_decay).append(p)
    opt = torch.optim.AdamW([dict(params=decay, weight_decay=args.weight_decay),
                             dict(params=no_decay, weight_decay=0.0)], lr=args.lr)

    if rank == 0:
        os.makedirs(args.out, exist_ok=True)
    ckpt_path = os.path.join(args.out, "checkpoint.pt")
    step, history, wall_before = 0, [], 0.0
    if args.resume and os.path.exists(ckpt_path):
        ckpt = torch.load(ckpt_path, map_location=device)
        if ckpt["version"] != CHECKPOINT_VERSION or ckpt["arch"] != arch:
            raise SystemExit(f"{ckpt_path}: another architecture {ckpt['arch']} (this run: {arch})")
        if ckpt["world"] * ckpt["batch_size"] != world * args.batch_size or ckpt["seed"] != args.seed:
            print(f"train: resuming with another seed, world size or batch size: the data order differs "
                  f"from an uninterrupted run", file=sys.stderr)
        model.load_state_dict(ckpt["model"])
        if ema is not None and ckpt.get("ema") is not None:
            ema.load_state_dict(ckpt["ema"])
        opt.load_state_dict(ckpt["optimizer"])
        torch.set_rng_state(ckpt["torch_rng"])
        step, history, wall_before = ckpt["step"], ckpt["history"], ckpt["wall_s"]
        if rank == 0:
            print(f"train: resumed at step {step} from {ckpt_path}", file=sys.stderr)
    net = nn.parallel.DistributedDataParallel(model, device_ids=[device.index] if use_cuda else None) \
        if world > 1 else model

    alphas_cumprod = torch.tensor(make_alphas_cumprod(args.beta_schedule, args.train_timesteps), dtype=torch.float32)
    sqrt_ab, sqrt_1m_ab = alphas_cumprod.sqrt().to(device), (1.0 - alphas_cumprod).sqrt().to(device)

    stream = ShardStream(args.data, meta, args.batch_size, args.seed, rank, world, start_batch=step,
                         image_width=args.image_width, image_height=args.image_height,
                         action_scale=args.action_scale)
    loader = torch.utils.data.DataLoader(stream, batch_size=None, num_workers=args.workers,
                                         worker_init_fn=_quiet_worker if args.workers else None,
                                         pin_memory=use_cuda)

    stop = {"signal": 0}

    def on_signal(signum, _frame):
        stop["signal"] = signum

    previous = {s: signal.signal(s, on_signal) for s in (signal.SIGTERM, signal.SIGINT)}

    def save_checkpoint():
        if rank == 0:
            _atomic_save(dict(version=CHECKPOINT_VERSION, arch=arch, step=step, model=model.state_dict(),
                              ema=ema.state_dict() if ema is not None else None, optimizer=opt.state_dict(),
                              torch_rng=torch.get_rng_state(), history=history, wall_s=wall_now(),
                              world=world, batch_size=args.batch_size, seed=args.seed, args=vars(args)),
                         ckpt_path)
            write_curve()

    def write_curve():
        with open(os.path.join(args.out, "loss.csv"), "w") as f:
            f.write("step,loss,lr,wall_s\n")
            for row in history:
                f.write(f"{row[0]},{row[1]:.6f},{row[2]:.6g},{row[3]:.1f}\n")
        plot_loss(os.path.join(args.out, "loss.png"), [r[0] for r in history], [r[1] for r in history])

    started = time.monotonic()

    def wall_now():
        return wall_before + time.monotonic() - started

    if rank == 0:
        print(f"train: {params} parameters, {meta['samples']} samples, world {world}, from step {step} to "
              f"{args.steps}", file=sys.stderr, flush=True)
    batches = iter(loader)
    window = []
    try:
        while step < args.steps:
            batch = {k: v.to(device, non_blocking=True) for k, v in next(batches).items()}
            x0 = batch["actions"]
            # Timesteps and noise from a generator seeded by (seed, rank, step): no state to carry
            # across a resume, and the same draws whatever happened before.
            gen = torch.Generator().manual_seed(_mix(args.seed, "noise", rank, step))
            t = torch.randint(0, args.train_timesteps, (x0.shape[0],), generator=gen).to(device)
            noise = torch.randn(x0.shape, generator=gen).to(device)
            x_t = sqrt_ab[t].view(-1, 1, 1) * x0 + sqrt_1m_ab[t].view(-1, 1, 1) * noise
            pred = net(x_t, t.float(), batch["waypoint"], batch["robot"], batch["odometry"],
                       batch["context_image"], batch["current_image"])
            loss = F.mse_loss(pred, noise)
            lr = learning_rate(args, step)
            for group in opt.param_groups:
                group["lr"] = lr
            opt.zero_grad(set_to_none=True)
            loss.backward()
            if args.grad_clip > 0:
                nn.utils.clip_grad_norm_(model.parameters(), args.grad_clip)
            opt.step()
            if ema is not None:
                with torch.no_grad():
                    for pe, pm in zip(ema.parameters(), model.parameters()):
                        pe.mul_(args.ema).add_(pm.detach(), alpha=1.0 - args.ema)
            step += 1
            # One all-reduce a step: the mean loss, and whether any rank was signalled (all stop together).
            shared = torch.tensor([loss.item(), float(stop["signal"])], device=device)
            if world > 1:
                dist.all_reduce(shared)
                shared[0] /= world
            history.append((step, float(shared[0]), lr, wall_now()))
            window.append(float(shared[0]))
            interrupted = shared[1].item() > 0 or step == args.stop_at
            if rank == 0 and (step % args.log_every == 0 or step == args.steps):
                print(f"step {step} loss {np.mean(window):.4f} lr {lr:.3g} {wall_now():.0f}s", file=sys.stderr,
                      flush=True)
                window = []
            if step % args.checkpoint_every == 0 or interrupted or step == args.steps:
                save_checkpoint()
                if world > 1:
                    dist.barrier()
            if interrupted:
                if rank == 0:
                    print(f"train: stopped at step {step}; checkpoint {ckpt_path} (--resume goes on)",
                          file=sys.stderr, flush=True)
                if args.print_digest:
                    print(f"rank {rank} step {step} digest {weights_digest(model)}", flush=True)
                signum = stop["signal"] or (int(signal.SIGTERM) if shared[1].item() > 0 else 0)
                return 128 + signum if signum else 0
        if args.print_digest:
            print(f"rank {rank} step {step} digest {weights_digest(model)}", flush=True)
        if rank == 0:
            final = ema if ema is not None else model
            export(final, arch, args, meta, os.path.join(args.out, "model.pt"))
            write_curve()
            with open(os.path.join(args.out, "model_card.md"), "w") as f:
                f.write(model_card(args, meta, params, history, wall_now(), world, command))
            with open(os.path.join(args.out, "policy.yaml"), "w") as f:
                f.write(policy_yaml(args, meta, "model.pt"))
            print(f"train: {step} steps, wrote {args.out}/model.pt", file=sys.stderr, flush=True)
        return 0
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)
        del batches
        if world > 1:
            dist.barrier()
            dist.destroy_process_group()


if __name__ == "__main__":
    sys.exit(train())
