#!/usr/bin/python3
"""Writes tests/data/policy/shipped_model_reference.json: the shipped model's chunk for fixed inputs.

models/policy/model.pt (with its policy.yaml's image size and scheduler) is run by Python on seeded
inputs and a seeded initial noise, through the whole DDIM sampling of policy/noise_scheduler.hpp
(tools/policy/make_reference.py's Scheduler). The C++ test (tests/integration/policy/
torchscript_denoiser_test.cpp, ShippedModel...) loads the same file and must give the same chunk
within 1e-4: it fails when the model, its export or the C++ sampler changes. Run after replacing
the model:   /usr/bin/python3 tools/policy/make_shipped_fixture.py
"""

import json
import os
import re
import sys

import numpy as np
import torch

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from make_reference import ORDER, POSES, Scheduler, run_model  # noqa: E402

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
MODEL_DIR = os.path.join(ROOT, "models", "policy")
OUT = os.path.join(ROOT, "tests", "data", "policy", "shipped_model_reference.json")
SEED = 20261217


def yaml_value(text, key):
    """A scalar of the flat policy.yaml train.py writes (no YAML library in Debian's python3 by default)."""
    match = re.search(rf"^\s*{key}:\s*([^\s#]+)", text, re.MULTILINE)
    if not match:
        raise KeyError(f"{MODEL_DIR}/policy.yaml has no {key}")
    value = match.group(1)
    try:
        return int(value)
    except ValueError:
        try:
            return float(value)
        except ValueError:
            return {"true": True, "false": False}.get(value, value)


def main():
    torch.set_num_threads(1)
    with open(os.path.join(MODEL_DIR, "policy.yaml")) as f:
        yaml = f.read()
    width, height = yaml_value(yaml, "image_width"), yaml_value(yaml, "image_height")
    cfg = {k: yaml_value(yaml, k) for k in ("beta_schedule", "train_timesteps", "prediction", "clip_sample",
                                           "clip_range", "eta", "inference_steps")}
    if not re.search(r"scheduler:\s*\n\s*kind:\s*ddim\b", yaml):
        raise SystemExit(f"{MODEL_DIR}/policy.yaml: this fixture is written for the DDIM sampler")
    cfg.update(kind="ddim", beta_start=1e-4, beta_end=0.02)
    model = torch.jit.load(os.path.join(MODEL_DIR, "model.pt"))

    rng = np.random.default_rng(SEED)
    inputs = dict(
        waypoint=np.array([[1.0, 0.55, 0.62, 2.1, -0.4, 0.3]], dtype=np.float32),
        robot=np.array([[0.9, 0.3, 0.45, 0.45, 1.0]], dtype=np.float32),
        odometry=np.array([[0.25, 0.02, 0.05, 0.3, 0.0, 0.1]], dtype=np.float32),
        context_image=rng.standard_normal((1, 3, height, width)).astype(np.float32),
        current_image=rng.standard_normal((1, 3, height, width)).astype(np.float32),
    )
    sched = Scheduler(cfg)
    x = rng.standard_normal(POSES * 3).astype(np.float32)
    x_init = x.copy()
    for k in range(cfg["inference_steps"]):
        step = dict(inputs, noisy_actions=x.reshape(1, POSES, 3),
                    timestep=np.array([float(sched.timesteps[k])], dtype=np.float32))
        x = sched.step(k, run_model(model, {name: step[name] for name in ORDER}).flatten(), x, np.zeros_like(x))
    with open(OUT, "w") as f:
        json.dump(dict(image_width=width, image_height=height, config=cfg,
                       inputs={k: dict(shape=list(v.shape), data=v.flatten().tolist()) for k, v in inputs.items()},
                       x_init=x_init.tolist(), result=x.tolist()), f)
    print(f"shipped model fixture: {os.path.normpath(OUT)}", file=sys.stderr)


if __name__ == "__main__":
    main()
