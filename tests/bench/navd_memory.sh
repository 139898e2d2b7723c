#!/usr/bin/env bash
# The daemon's resident memory in simulation (docs/benchmarks.md, section daemon): runs
# robostral-navd on the simulated robot through one episode with recording on and prints VmRSS at
# start-up, its peak, and at the end. Never pass/fail.
#   tests/bench/navd_memory.sh [build-dir] [seconds]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${1:-$root/build}
seconds=${2:-60}
dir=$(mktemp -d)
pid=0
trap 'kill "$pid" 2>/dev/null || true; rm -rf "$dir"' EXIT
cat >"$dir/navd.yaml" <<YAML
platform: {type: sim, name: mem-bot}
camera: {source: sim, fps: 10}
planner: {min_period_s: 0.5, timeout_s: 10}
controller: {missed_deadlines_fault: 50}
dds: {enabled: false}
rt: {lock_memory: false}
recording: {enabled: true, directory: $dir/rec}
simulation: {enabled: true, scene: apartment, episodes: $dir/episodes.jsonl, time_limit_s: $seconds}
YAML
"$build/daemon/robostral-nav" episodes --scene apartment --count 1 --seed 7 --config "$dir/navd.yaml" \
  --out "$dir/episodes.jsonl" >/dev/null
instruction=$("$build/daemon/robostral-nav" episodes --list "$dir/episodes.jsonl")
rss() { awk '/VmRSS/ {print $2}' "/proc/$pid/status"; }
"$build/daemon/robostral-navd" --config "$dir/navd.yaml" --instruct "$instruction" >"$dir/navd.log" 2>&1 &
pid=$!
for _ in $(seq 600); do grep -q "robostral-navd ready" "$dir/navd.log" && break; sleep 0.1; done
grep -q "robostral-navd ready" "$dir/navd.log" || { cat "$dir/navd.log" >&2; exit 1; }
start=$(rss)
peak=$start
for _ in $(seq "$seconds"); do
  sleep 1
  kill -0 "$pid" 2>/dev/null || break
  now=$(rss)
  [ "$now" -gt "$peak" ] && peak=$now
done
end=$(rss)
kill -TERM "$pid"; wait "$pid" || true
echo "robostral-navd in simulation, ${seconds} s (one apartment episode, recording on):"
echo "  VmRSS at ready ${start} kB, peak ${peak} kB, at the end ${end} kB"
grep "simulation: episode 0 ended" "$dir/navd.log" | sed 's/^.*simulation: /  /' || echo "  (episode still running at the end)"
