"""The toy navigation policy of the reinforcement-learning demonstration (docs/rl.md, "The toy loop").

A tiny network that reads what the planner sends (the instruction and the newest camera frame of a
chat-completions request, docs/vlm.md "Request layout") and chooses one answer among a fixed set of
candidates written in the planner's native format (docs/vlm.md "Output contract"). The server
(toy_server.py) samples from it; the trainer (train_loop.py) recomputes the log-probability of each
sampled answer from the request stored in the rollout files. Both call the same functions here, on
the same JPEG bytes, so on-policy the two log-probabilities are equal and CISPO's ratio is exactly 1.

The candidates are fixed, not the expert's: the planner's request carries no pose, so a server behind
the OpenAI API cannot ask the simulator's labeller for its proposals without changing what the planner
sends. Every candidate is an answer the native parser accepts and the validator passes.

Features (all computed from the request alone):
* the newest frame, decoded (PIL, JPEG draft mode), shrunk to FRAME_W × FRAME_H RGB, scaled to −0.5..0.5;
* the instruction's words hashed into WORD_BUCKETS indicator bits (crc32, so stable across processes);
* the number of images in the request, one-hot up to HISTORY_SLOTS (the call's index within an
  episode until the planner first trims its history).
"""

import base64
import io
import math
import os
import random
import re
import zlib

import torch
from PIL import Image
from torch import nn

# The answers the toy policy chooses among, in the planner's native format. Points aim at the floor
# ahead (v below the horizon of every sampled robot's camera) and carry a displacement the planner
# uses when the pixel has no floor point; moves are in the robot's frame (x forward, y left, θ left).
CANDIDATES = (
    '{"action":"stop"}',
    '{"action":"move","dx":1.0,"dy":0.0,"dtheta":0.0}',
    '{"action":"move","dx":2.0,"dy":0.0,"dtheta":0.0}',
    '{"action":"move","dx":0.0,"dy":0.0,"dtheta":0.785}',
    '{"action":"move","dx":0.0,"dy":0.0,"dtheta":-0.785}',
    '{"action":"move","dx":0.0,"dy":0.0,"dtheta":3.14}',
    '{"action":"point","u":0.2,"v":0.75,"dtheta":0.0,"dx":1.0,"dy":0.6}',
    '{"action":"point","u":0.5,"v":0.75,"dtheta":0.0,"dx":1.5,"dy":0.0}',
    '{"action":"point","u":0.8,"v":0.75,"dtheta":0.0,"dx":1.0,"dy":-0.6}',
)
CANDIDATE_INDEX = {text: k for k, text in enumerate(CANDIDATES)}

FRAME_W, FRAME_H = 12, 9
WORD_BUCKETS = 64
HISTORY_SLOTS = 16
FEATURES = FRAME_W * FRAME_H * 3 + WORD_BUCKETS + HISTORY_SLOTS
HIDDEN = 64


class RequestError(ValueError):
    """The body is not a planner request this policy can read (the server answers HTTP 400)."""


class ToyPolicy(nn.Module):
    """features (B, FEATURES) → logits (B, len(CANDIDATES)). The last layer starts at zero, so a fresh
    policy is uniform over the candidates whatever its seed; the seed fixes the hidden layer."""

    def __init__(self, seed=0):
        super().__init__()
        generator = torch.Generator().manual_seed(seed)
        self.hidden = nn.Linear(FEATURES, HIDDEN)
        self.out = nn.Linear(HIDDEN, len(CANDIDATES))
        with torch.no_grad():
            bound = 1.0 / math.sqrt(FEATURES)
            self.hidden.weight.copy_(torch.rand(HIDDEN, FEATURES, generator=generator) * 2 * bound - bound)
            self.hidden.bias.zero_()
            self.out.weight.zero_()
            self.out.bias.zero_()

    def forward(self, features):
        return self.out(torch.tanh(self.hidden(features)))


def log_policy(logits, temperature):
    """log π over the candidates at the sampling temperature (B, K). Temperature 0 is greedy sampling;
    its log-probabilities are reported at temperature 1, as vLLM's raw_logprobs are."""
    return torch.log_softmax(logits / (temperature if temperature > 0 else 1.0), dim=-1)


# ---------------------------------------------------------------------------------------------
# Reading a request.


def _user_parts(request):
    messages = request.get("messages") if isinstance(request, dict) else None
    if not isinstance(messages, list):
        raise RequestError("the body has no messages")
    for message in reversed(messages):
        if isinstance(message, dict) and message.get("role") == "user" and isinstance(message.get("content"), list):
            return message["content"]
    raise RequestError("the request has no user message with content parts")


def request_instruction(request):
    """The first text part of the user turn (the planner's "Instruction: ..." line)."""
    for part in _user_parts(request):
        if isinstance(part, dict) and part.get("type") == "text" and isinstance(part.get("text"), str):
            return part["text"]
    raise RequestError("the user message has no text part")


def request_images(request):
    """The image URLs of the user turn in order (data URLs as sent, or frame files in a rollout)."""
    urls = []
    for part in _user_parts(request):
        if isinstance(part, dict) and part.get("type") == "image_url":
            url = part.get("image_url", {}).get("url") if isinstance(part.get("image_url"), dict) else None
            if not isinstance(url, str):
                raise RequestError("an image_url part has no url")
            urls.append(url)
    if not urls:
        raise RequestError("the request holds no image")
    return urls


def data_url_bytes(url):
    """The bytes of a base64 data URL (what the planner sends)."""
    head, sep, payload = url.partition(",")
    if not sep or not head.startswith("data:") or not head.endswith(";base64"):
        raise RequestError("an image url is not a base64 data URL")
    try:
        return base64.b64decode(payload, validate=True)
    except ValueError as error:
        raise RequestError("an image's base64 does not decode: %s" % error) from None


def frame_features(jpeg):
    """The newest frame as FRAME_W × FRAME_H × 3 values in −0.5..0.5 (float32 list)."""
    try:
        image = Image.open(io.BytesIO(jpeg))
        image.draft("RGB", (FRAME_W * 8, FRAME_H * 8))  # the JPEG decoder's own 1/2..1/8 scaling: fast
        image = image.convert("RGB").resize((FRAME_W, FRAME_H), Image.BOX)
    except (OSError, ValueError) as error:
        raise RequestError("the newest image is not a JPEG PIL can read: %s" % error) from None
    return [value / 255.0 - 0.5 for value in image.tobytes()]


def instruction_features(text):
    bits = [0.0] * WORD_BUCKETS
    for word in re.findall(r"[a-z]+", text.lower()):
        bits[zlib.crc32(word.encode()) % WORD_BUCKETS] = 1.0
    return bits


def history_features(image_count):
    slots = [0.0] * HISTORY_SLOTS
    slots[min(image_count, HISTORY_SLOTS) - 1] = 1.0
    return slots


def request_features(request, read_image):
    """The feature vector (a list of FEATURES floats) of a request; read_image(url) → the JPEG bytes
    of its newest image (data_url_bytes for a live request, a frame file's bytes for a rollout)."""
    urls = request_images(request)
    features = frame_features(read_image(urls[-1]))
    features += instruction_features(request_instruction(request))
    features += history_features(len(urls))
    return features


def rollout_image_reader(folder):
    """read_image for a rollout folder's stored requests, whose image URLs are frame files relative to it."""

    def read(url):
        if url.startswith("data:"):
            return data_url_bytes(url)
        with open(os.path.join(folder, url), "rb") as f:
            return f.read()

    return read


def sample_candidate(log_probs, temperature, seed):
    """The sampled candidate's index: greedy at temperature 0, else inverse-CDF with random.Random(seed)."""
    if temperature <= 0:
        return int(torch.argmax(log_probs))
    u = random.Random(seed).random()
    total = 0.0
    probs = torch.exp(log_probs.double()).tolist()
    for k, p in enumerate(probs):
        total += p
        if u < total:
            return k
    return len(probs) - 1


# ---------------------------------------------------------------------------------------------
# Weights on disk: written by the trainer, reloaded by the server when they change.


def save_weights(policy, path, update=0):
    """Atomically (a temporary file, then rename), so the server never reads half a file."""
    tmp = "%s.tmp%d" % (path, os.getpid())
    torch.save({"state_dict": policy.state_dict(), "update": update, "candidates": list(CANDIDATES)}, tmp)
    os.replace(tmp, path)


def load_weights(policy, path):
    """Loads path into policy; returns the update number stored with it."""
    saved = torch.load(path)
    if saved.get("candidates") != list(CANDIDATES):
        raise ValueError("%s was trained on another candidate set" % path)
    policy.load_state_dict(saved["state_dict"])
    return int(saved.get("update", 0))
