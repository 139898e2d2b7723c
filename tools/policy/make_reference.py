#!/usr/bin/python3
"""Builds the policy runtime's reference fixtures in tests/data/policy/ (docs/policy.md).

* reference_dit.pt: a small, seeded diffusion transformer with adaLN-Zero blocks (DiT, Peebles &
  Xie 2023), exported to TorchScript with the I/O contract of docs/policy.md. Its weights are
  seeded noise, not trained: adaLN-Zero initialises the modulation and output layers to zero, which
  would make every output zero, so every parameter is redrawn so that the fixtures exercise every
  path of the network.
* scheduler_reference.json: DDPM/DDIM reverse processes for several schedules and options, driven
  by an analytic stand-in for the network (see fake_model) and given noise draws.
* network_reference.json: one set of network inputs and the output of reference_dit.pt.
* sampler_reference.json: a full DDIM sampling with reference_dit.pt from given initial noise.

The C++ tests (tests/unit/policy/noise_scheduler_test.cpp, tests/integration/policy/
torchscript_denoiser_test.cpp) reproduce them within 1e-4, so CI needs no Python.
Run with Debian's interpreter and python3-torch:  /usr/bin/python3 tools/policy/make_reference.py
"""

import json
import math
import os
import sys

import numpy as np
import torch
from torch import nn

SEED = 20260707
POSES = 30
IMAGE_H = 32
IMAGE_W = 32
PATCH = 8
WIDTH = 48
HEADS = 4
DEPTH = 2

OUT_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tests", "data", "policy")


# ---------------------------------------------------------------------------------------------
# Scheduler: the same formulas as policy/noise_scheduler.cpp, in float64, with x kept in float32
# between steps exactly as the C++ sampler keeps it.


def squared_cosine_alpha_bar(t):
    s = 0.008
    return math.cos((t + s) / (1.0 + s) * math.pi / 2.0) ** 2


def make_betas(cfg):
    T = cfg["train_timesteps"]
    last = max(T - 1, 1)
    betas = []
    for i in range(T):
        if cfg["beta_schedule"] == "linear":
            betas.append(cfg["beta_start"] + (cfg["beta_end"] - cfg["beta_start"]) * i / last)
        elif cfg["beta_schedule"] == "cosine":
            betas.append(cfg["beta_start"] + (cfg["beta_end"] - cfg["beta_start"]) * 0.5 *
                         (1.0 - math.cos(math.pi * i / last)))
        else:
            betas.append(min(1.0 - squared_cosine_alpha_bar((i + 1) / T) / squared_cosine_alpha_bar(i / T), 0.999))
    return np.array(betas, dtype=np.float64)


class Scheduler:
    def __init__(self, cfg):
        self.cfg = cfg
        self.betas = make_betas(cfg)
        self.alphas_cumprod = np.cumprod(1.0 - self.betas)
        T = cfg["train_timesteps"]
        S = cfg["inference_steps"]
        self.ratio = T // S
        self.timesteps = [(S - 1 - k) * self.ratio for k in range(S)]

    def uses_noise(self, k):
        t = self.timesteps[k]
        if self.cfg["kind"] == "ddim":
            return self.cfg["eta"] > 0.0 and t > 0
        return t > 0

    def step(self, k, model_output, x, noise):
        cfg = self.cfg
        t = self.timesteps[k]
        prev = t - self.ratio
        a_t = self.alphas_cumprod[t]
        a_prev = self.alphas_cumprod[prev] if prev >= 0 else 1.0
        xt = x.astype(np.float64)
        out = model_output.astype(np.float64)
        if cfg["prediction"] == "epsilon":
            x0 = (xt - math.sqrt(1.0 - a_t) * out) / math.sqrt(a_t)
        else:
            x0 = out
        if cfg["clip_sample"]:
            x0 = np.clip(x0, -cfg["clip_range"], cfg["clip_range"])
        beta = 1.0 - a_t / a_prev
        if cfg["kind"] == "ddpm":
            coef_x0 = math.sqrt(a_prev) * beta / (1.0 - a_t)
            coef_xt = math.sqrt(1.0 - beta) * (1.0 - a_prev) / (1.0 - a_t)
            nxt = coef_x0 * x0 + coef_xt * xt
            if self.uses_noise(k):
                sigma = math.sqrt(max((1.0 - a_prev) / (1.0 - a_t) * beta, 1e-20))
                nxt = nxt + sigma * noise.astype(np.float64)
        else:
            sigma = cfg["eta"] * math.sqrt((1.0 - a_prev) / (1.0 - a_t)) * math.sqrt(beta)
            direction = math.sqrt(max(1.0 - a_prev - sigma * sigma, 0.0))
            eps = (xt - math.sqrt(a_t) * x0) / math.sqrt(1.0 - a_t)
            nxt = math.sqrt(a_prev) * x0 + direction * eps
            if self.uses_noise(k):
                nxt = nxt + sigma * noise.astype(np.float64)
        return nxt.astype(np.float32)


def fake_model(x, t, train_timesteps):
    """The analytic stand-in the C++ scheduler test implements too: 0.8·sin(x + t/T) − 0.1·x."""
    x64 = x.astype(np.float64)
    return (0.8 * np.sin(x64 + t / train_timesteps) - 0.1 * x64).astype(np.float32)


def scheduler_cases(rng):
    base = dict(kind="ddim", beta_schedule="squared_cosine", train_timesteps=100, beta_start=1e-4,
                beta_end=0.02, prediction="epsilon", clip_sample=True, clip_range=1.0, eta=0.0,
                inference_steps=10)
    variants = [
        dict(),
        dict(beta_schedule="linear"),
        dict(beta_schedule="cosine", inference_steps=20),
        dict(kind="ddpm", inference_steps=100, beta_schedule="linear"),
        dict(kind="ddpm", inference_steps=25, prediction="sample"),
        dict(eta=1.0, beta_schedule="linear", inference_steps=50),
        dict(eta=0.5, prediction="sample", clip_sample=False),
        dict(kind="ddpm", beta_schedule="cosine", clip_sample=False, inference_steps=10, train_timesteps=1000,
             beta_end=0.012, beta_start=0.00085),
    ]
    cases = []
    for v in variants:
        cfg = dict(base)
        cfg.update(v)
        sched = Scheduler(cfg)
        x = rng.standard_normal(POSES * 3).astype(np.float32)
        x_init = x.copy()
        noises = []
        for k in range(cfg["inference_steps"]):
            noise = rng.standard_normal(POSES * 3).astype(np.float32)
            noises.append(noise.tolist())
            out = fake_model(x, sched.timesteps[k], cfg["train_timesteps"])
            x = sched.step(k, out, x, noise)
        cases.append(dict(config=cfg, timesteps=sched.timesteps,
                          betas=sched.betas.tolist(), alphas_cumprod=sched.alphas_cumprod.tolist(),
                          x_init=x_init.tolist(), noises=noises, result=x.tolist()))
    return cases


# ---------------------------------------------------------------------------------------------
# The reference DiT.


def timestep_embedding(t, dim: int):
    half = dim // 2
    freqs = torch.exp(-math.log(10000.0) * torch.arange(half, dtype=torch.float32) / half)
    args = t.float().unsqueeze(1) * freqs.unsqueeze(0)
    return torch.cat([torch.cos(args), torch.sin(args)], dim=1)


class AdaLNZeroBlock(nn.Module):
    def __init__(self, width: int, heads: int):
        super().__init__()
        self.heads = heads
        self.norm1 = nn.LayerNorm(width, elementwise_affine=False, eps=1e-6)
        self.qkv = nn.Linear(width, 3 * width)
        self.proj = nn.Linear(width, width)
        self.norm2 = nn.LayerNorm(width, elementwise_affine=False, eps=1e-6)
        self.mlp = nn.Sequential(nn.Linear(width, 4 * width), nn.GELU(approximate="tanh"),
                                 nn.Linear(4 * width, width))
        self.modulation = nn.Sequential(nn.SiLU(), nn.Linear(width, 6 * width))
        # adaLN-Zero: every block starts as the identity.
        nn.init.zeros_(self.modulation[1].weight)
        nn.init.zeros_(self.modulation[1].bias)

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


class ReferenceDiT(nn.Module):
    def __init__(self):
        super().__init__()
        self.width = WIDTH
        self.poses = POSES
        self.action_in = nn.Linear(3, WIDTH)
        self.action_pos = nn.Parameter(torch.zeros(1, POSES, WIDTH))
        self.patch = nn.Conv2d(3, WIDTH, PATCH, stride=PATCH)
        tokens = (IMAGE_H // PATCH) * (IMAGE_W // PATCH)
        self.image_pos = nn.Parameter(torch.zeros(1, tokens, WIDTH))
        self.frame_kind = nn.Parameter(torch.zeros(2, WIDTH))  # context vs current frame
        self.time_mlp = nn.Sequential(nn.Linear(WIDTH, WIDTH), nn.SiLU(), nn.Linear(WIDTH, WIDTH))
        # waypoint (6), robot (5), odometry (6): contract 2
        self.cond_mlp = nn.Sequential(nn.Linear(6 + 5 + 6, WIDTH), nn.SiLU(), nn.Linear(WIDTH, WIDTH))
        self.blocks = nn.ModuleList([AdaLNZeroBlock(WIDTH, HEADS) for _ in range(DEPTH)])
        self.final_norm = nn.LayerNorm(WIDTH, elementwise_affine=False, eps=1e-6)
        self.final_modulation = nn.Sequential(nn.SiLU(), nn.Linear(WIDTH, 2 * WIDTH))
        self.action_out = nn.Linear(WIDTH, 3)
        nn.init.zeros_(self.final_modulation[1].weight)
        nn.init.zeros_(self.final_modulation[1].bias)
        nn.init.zeros_(self.action_out.weight)
        nn.init.zeros_(self.action_out.bias)

    def image_tokens(self, image, kind: int):
        tokens = self.patch(image).flatten(2).transpose(1, 2)
        return tokens + self.image_pos + self.frame_kind[kind]

    def forward(self, noisy_actions, timestep, waypoint, robot, odometry, context_image, current_image):
        c = self.time_mlp(timestep_embedding(timestep, self.width)) + \
            self.cond_mlp(torch.cat([waypoint, robot, odometry], dim=1))
        x = torch.cat([self.action_in(noisy_actions) + self.action_pos,
                       self.image_tokens(context_image, 0), self.image_tokens(current_image, 1)], dim=1)
        for block in self.blocks:
            x = block(x, c)
        shift, scale = self.final_modulation(c).unsqueeze(1).chunk(2, dim=-1)
        x = self.final_norm(x[:, :self.poses]) * (1 + scale) + shift
        return self.action_out(x)


class OlderContractModel(nn.Module):
    """A model that says it was trained for contract 1 (robot [1, 2], odometry [1, 3]): the loader refuses it."""

    def forward(self, noisy_actions, timestep, waypoint, robot, odometry, context_image, current_image):
        return noisy_actions


def seeded_weights(model):
    gen = torch.Generator().manual_seed(SEED)
    with torch.no_grad():
        for name, p in model.named_parameters():
            fan_in = p.shape[1] * (p[0][0].numel() if p.dim() > 2 else 1) if p.dim() >= 2 else 1
            std = 1.0 / math.sqrt(fan_in) if p.dim() >= 2 and "pos" not in name and "frame_kind" not in name else 0.1
            p.copy_(torch.randn(p.shape, generator=gen) * std)


def network_inputs(rng):
    return dict(
        noisy_actions=rng.standard_normal((1, POSES, 3)).astype(np.float32),
        timestep=np.array([37.0], dtype=np.float32),
        waypoint=np.array([[1.0, 0.55, 0.7, 1.8, -0.3, 0.4]], dtype=np.float32),
        robot=np.array([[0.9, 0.3, 0.45, 0.45, 1.0]], dtype=np.float32),
        odometry=np.array([[0.25, 0.02, 0.05, 0.3, 0.0, 0.1]], dtype=np.float32),
        context_image=rng.standard_normal((1, 3, IMAGE_H, IMAGE_W)).astype(np.float32),
        current_image=rng.standard_normal((1, 3, IMAGE_H, IMAGE_W)).astype(np.float32),
    )


ORDER = ["noisy_actions", "timestep", "waypoint", "robot", "odometry", "context_image", "current_image"]


def run_model(model, inputs):
    with torch.no_grad():
        return model(*[torch.from_numpy(inputs[k]) for k in ORDER]).numpy()


def main():
    torch.manual_seed(SEED)
    torch.set_num_threads(1)
    rng = np.random.default_rng(SEED)
    os.makedirs(OUT_DIR, exist_ok=True)

    with open(os.path.join(OUT_DIR, "scheduler_reference.json"), "w") as f:
        json.dump(dict(poses=POSES, cases=scheduler_cases(rng)), f)

    model = ReferenceDiT().eval()
    seeded_weights(model)
    scripted = torch.jit.script(model)
    scripted.save(os.path.join(OUT_DIR, "reference_dit.pt"))
    loaded = torch.jit.load(os.path.join(OUT_DIR, "reference_dit.pt"))

    torch.jit.script(OlderContractModel()).save(
        os.path.join(OUT_DIR, "older_contract.pt"),
        _extra_files={"robostral_policy.json": json.dumps(dict(format="robostral-policy-model/1"))})

    inputs = network_inputs(rng)
    output = run_model(loaded, inputs)
    with open(os.path.join(OUT_DIR, "network_reference.json"), "w") as f:
        json.dump(dict(image_height=IMAGE_H, image_width=IMAGE_W, poses=POSES,
                       inputs={k: dict(shape=list(v.shape), data=v.flatten().tolist()) for k, v in inputs.items()},
                       output=dict(shape=list(output.shape), data=output.flatten().tolist())), f)

    # A full DDIM sampling with the network, conditioning as above.
    cfg = dict(kind="ddim", beta_schedule="squared_cosine", train_timesteps=100, beta_start=1e-4, beta_end=0.02,
               prediction="epsilon", clip_sample=True, clip_range=1.0, eta=0.0, inference_steps=10)
    sched = Scheduler(cfg)
    x = rng.standard_normal(POSES * 3).astype(np.float32)
    x_init = x.copy()
    for k in range(cfg["inference_steps"]):
        step_inputs = dict(inputs)
        step_inputs["noisy_actions"] = x.reshape(1, POSES, 3)
        step_inputs["timestep"] = np.array([float(sched.timesteps[k])], dtype=np.float32)
        out = run_model(loaded, step_inputs).flatten()
        x = sched.step(k, out, x, np.zeros_like(x))
    with open(os.path.join(OUT_DIR, "sampler_reference.json"), "w") as f:
        json.dump(dict(config=cfg, x_init=x_init.tolist(), result=x.tolist()), f)

    params = sum(p.numel() for p in model.parameters())
    print(f"reference DiT: {params} parameters; fixtures in {os.path.normpath(OUT_DIR)}", file=sys.stderr)


if __name__ == "__main__":
    main()
