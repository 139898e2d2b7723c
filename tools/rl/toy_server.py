#!/usr/bin/python3
"""An OpenAI-compatible chat-completions server for the toy policy (tools/rl/toy_policy.py).

  /usr/bin/python3 tools/rl/toy_server.py --weights W.pt [--port 8000] [--host 127.0.0.1] [--seed 0]

It serves `POST /v1/chat/completions` (and `/chat/completions`) with the planner's request
(docs/vlm.md, "Request layout"), samples one of the toy policy's candidate answers at the request's
`temperature` with the request's `seed` (robostral-sim rollouts sends one per call; without one, the
server's own seeded generator), and answers as vLLM does: `choices[0].message.content` is the answer
in the planner's native format, and with `"logprobs": true` `choices[0].logprobs.content` holds its
tokens. The whole candidate is one token, so its log-probability is log π(candidate) at the request's
temperature (the trainer recomputes exactly this). `GET /v1/models` lists the model; `GET /health`
says which update of the weights is loaded. The weights file is reloaded whenever its modification
time or size changes (the trainer rewrites it atomically after every update); a missing file serves a
fresh uniform policy of `--seed`. `--port 0` picks a free port; the first line on stdout is always
`listening on http://HOST:PORT`, for a parent process to read.
"""

import argparse
import http.server
import json
import os
import random
import sys
import threading
import time

import torch

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import toy_policy  # noqa: E402

MODEL_NAME = "robostral-toy-policy"


class PolicyHolder:
    """The policy and the weights file it came from, reloaded when the file changes. One lock: the
    planner makes one call at a time, so contention is rare, and a reload must not race a forward."""

    def __init__(self, weights, seed):
        self.weights = weights
        self.seed = seed
        self.lock = threading.Lock()
        self.policy = toy_policy.ToyPolicy(seed)
        self.update = None  # None: the fresh policy, no file loaded
        self.stamp = None
        self.rng = random.Random(seed)

    def refresh(self):
        """Reloads the weights when their file's mtime or size changed. Call with the lock held."""
        if not self.weights:
            return
        try:
            stat = os.stat(self.weights)
        except FileNotFoundError:
            return
        stamp = (stat.st_mtime_ns, stat.st_size)
        if stamp != self.stamp:
            self.update = toy_policy.load_weights(self.policy, self.weights)
            self.stamp = stamp

    def log_probs(self, request, temperature):
        features = torch.tensor([toy_policy.request_features(request, toy_policy.data_url_bytes)])
        with self.lock:
            self.refresh()
            with torch.no_grad():
                return toy_policy.log_policy(self.policy(features), temperature)[0]

    def fallback_seed(self):
        with self.lock:
            return self.rng.getrandbits(31)


def number(request, key, default, low, high):
    value = request.get(key, default)
    if value is None:
        value = default
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not low <= value <= high:
        raise toy_policy.RequestError("%s must be a number from %g to %g" % (key, low, high))
    return value


def token_entry(text, logprob):
    return {"token": text, "logprob": logprob, "bytes": list(text.encode()), "top_logprobs": []}


def complete(holder, request):
    """The chat completion (a dict) answering `request` (a dict); RequestError for a bad body."""
    if not isinstance(request, dict):
        raise toy_policy.RequestError("the body is not a JSON object")
    temperature = float(number(request, "temperature", 1.0, 0.0, 2.0))
    seed = request.get("seed")
    if seed is None:
        seed = holder.fallback_seed()
    elif isinstance(seed, bool) or not isinstance(seed, int):
        raise toy_policy.RequestError("seed must be an integer")
    log_probs = holder.log_probs(request, temperature)
    k = toy_policy.sample_candidate(log_probs, temperature, seed)
    text = toy_policy.CANDIDATES[k]
    choice = {"index": 0, "message": {"role": "assistant", "content": text}, "finish_reason": "stop"}
    if request.get("logprobs"):
        entry = token_entry(text, float(log_probs[k]))
        top = int(number(request, "top_logprobs", 0, 0, 20))
        if top > 0:
            order = sorted(range(len(toy_policy.CANDIDATES)), key=lambda j: -float(log_probs[j]))[:top]
            entry["top_logprobs"] = [token_entry(toy_policy.CANDIDATES[j], float(log_probs[j])) for j in order]
        choice["logprobs"] = {"content": [entry]}
    else:
        choice["logprobs"] = None
    return {
        "id": "chatcmpl-toy-%d" % seed,
        "object": "chat.completion",
        "created": int(time.time()),
        "model": request.get("model") or MODEL_NAME,
        "system_fingerprint": "update-%s" % holder.update,
        "choices": [choice],
        "usage": {"prompt_tokens": 0, "completion_tokens": 1, "total_tokens": 1},
    }


class Handler(http.server.BaseHTTPRequestHandler):
    protocol_version = "HTTP/1.1"  # keep-alive: the planner keeps one connection open
    # The headers and the body are two writes: with Nagle's algorithm the body would wait for the
    # client's delayed ACK (about 40 ms a call, most of a rollout's time).
    disable_nagle_algorithm = True
    holder = None  # set by serve()

    def log_message(self, *_):
        pass  # one line per call would drown a rollout run's output

    def send_json(self, status, body):
        data = json.dumps(body).encode()
        self.send_response(status)
        self.send_header("Content-Type", "application/json")
        self.send_header("Content-Length", str(len(data)))
        self.end_headers()
        self.wfile.write(data)

    def error(self, status, message):
        self.send_json(status, {"error": {"message": message, "type": "invalid_request_error", "code": status}})

    def do_GET(self):  # noqa: N802 (http.server's name)
        if self.path in ("/v1/models", "/models"):
            self.send_json(200, {"object": "list", "data": [{"id": MODEL_NAME, "object": "model"}]})
        elif self.path == "/health":
            with self.holder.lock:
                self.holder.refresh()
                update = self.holder.update
            self.send_json(200, {"status": "ok", "update": update})
        else:
            self.error(404, "no such path: %s" % self.path)

    def do_POST(self):  # noqa: N802
        length = int(self.headers.get("Content-Length") or 0)
        body = self.rfile.read(length)
        if self.path not in ("/v1/chat/completions", "/chat/completions"):
            self.error(404, "no such path: %s" % self.path)
            return
        try:
            reply = complete(self.holder, json.loads(body))
        except (ValueError, toy_policy.RequestError) as error:  # json's errors are ValueErrors too
            self.error(400, str(error))
            return
        self.send_json(200, reply)


def serve(holder, host, port):
    """A started server (its serve_forever not yet called); server.server_address[1] is its port."""
    handler = type("BoundHandler", (Handler,), {"holder": holder})
    server = http.server.ThreadingHTTPServer((host, port), handler)
    server.daemon_threads = True
    return server


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--weights", default="", help="the policy's weights file (train_loop.py writes it)")
    parser.add_argument("--host", default="127.0.0.1")
    parser.add_argument("--port", type=int, default=8000, help="0: a free port")
    parser.add_argument("--seed", type=int, default=0, help="a fresh policy's seed, and of calls sent without one")
    args = parser.parse_args(argv)
    torch.set_num_threads(1)
    holder = PolicyHolder(args.weights, args.seed)
    with holder.lock:
        holder.refresh()
    server = serve(holder, args.host, args.port)
    print("listening on http://%s:%d" % (args.host, server.server_address[1]), flush=True)
    try:
        server.serve_forever()
    except KeyboardInterrupt:
        pass
    finally:
        server.server_close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
