#!/usr/bin/env bash
# `cmake --install` puts the binaries, the unit, its sysusers.d and tmpfiles.d entries and the
# example configurations where README.md and docs/configuration.md say.
set -u
build=$1
fail() { echo "FAIL: $*" >&2; exit 1; }
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT

out=$(cmake --install "$build" --prefix "$prefix" 2>&1) || fail "cmake --install failed: $out"
for f in bin/robostral-navd bin/robostral-nav bin/robostral-sim \
         lib/systemd/system/robostral-navd.service \
         lib/sysusers.d/robostral-navd.conf lib/tmpfiles.d/robostral-navd.conf \
         lib/udev/rules.d/60-robostral-rrc.rules lib/robostral/librobostral_opencv_camera.so \
         share/robostral-navd/examples/sim.yaml share/robostral-navd/examples/jetauto.yaml \
         share/robostral-navd/examples/odrive_diff.yaml share/robostral-navd/examples/agilex.yaml \
         share/robostral-navd/examples/galaxea_r1.yaml share/robostral-navd/examples/ros2_cmd_vel.yaml \
         share/robostral-navd/examples/unitree_go2.yaml share/robostral-navd/examples/px4.yaml \
         share/robostral/policy/model.pt share/robostral/policy/policy.yaml; do
  [ -f "$prefix/$f" ] || fail "cmake --install did not install $f (got: $(cd "$prefix" && find . -type f | sort | tr '\n' ' '))"
done
# The unit names the binaries where this install put them.
grep -Fqx "ExecStart=$prefix/bin/robostral-navd --config /etc/robostral-navd/config.yaml" \
  "$prefix/lib/systemd/system/robostral-navd.service" ||
  fail "the installed unit does not run robostral-navd on /etc/robostral-navd/config.yaml"
# After any end of the daemon, a crash or SIGKILL included, the platform's stop is sent on its own.
grep -Fqx "ExecStopPost=$prefix/bin/robostral-navd --safe-stop --config /etc/robostral-navd/config.yaml" \
  "$prefix/lib/systemd/system/robostral-navd.service" ||
  fail "the installed unit does not run robostral-navd --safe-stop after the daemon ends"
# The libraries opened on demand export their one entry point (core/plugin_library.hpp).
nm -D --defined-only "$prefix/lib/robostral/librobostral_opencv_camera.so" | grep -q " robostral_opencv_camera_v1$" ||
  fail "the installed camera library does not export robostral_opencv_camera_v1"
if [ -f "$build/policy/librobostral_torchscript.so" ]; then
  nm -D --defined-only "$prefix/lib/robostral/librobostral_torchscript.so" |
    grep -q " robostral_torchscript_denoiser_v1$" || fail "the TorchScript backend is not installed"
fi
# The shipped policy model is the one of the source tree (models/policy/), found beside the installed bin/.
cmp -s "$prefix/share/robostral/policy/model.pt" "$(dirname "$0")/../../../models/policy/model.pt" ||
  fail "the installed share/robostral/policy/model.pt is not models/policy/model.pt"
# A bad configuration exits 2, which the unit's RestartPreventExitStatus keeps from restarting in a loop.
grep -q "^RestartPreventExitStatus=2$" "$prefix/lib/systemd/system/robostral-navd.service" ||
  fail "the unit restarts on a bad configuration"
ls "$prefix"/share/doc/robostral-navd/README.md "$prefix"/share/doc/robostral-navd/configuration.md >/dev/null 2>&1 ||
  fail "README.md and configuration.md are not under share/doc/robostral-navd"
# An installed example is valid for the installed daemon.
"$prefix/bin/robostral-navd" --check-config "$prefix/share/robostral-navd/examples/sim.yaml" >/dev/null 2>&1 ||
  fail "the installed sim example does not pass --check-config"
echo "install: every file in place under $prefix"
