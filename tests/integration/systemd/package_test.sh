#!/usr/bin/env bash
# The Debian packages of this build tree (cmake/RobostralPackaging.cmake): robostral-navd holds the
# daemon and everything its unit needs, robostral-navd-torchscript (where built) the one library that
# needs libtorch, robostral-navd-tools the command-line tools; each depends on the libraries its
# binaries link, the maintainer scripts enable and start nothing, and lintian finds no error.
set -u
build=$1
fail() { echo "FAIL: $*" >&2; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

log=$(cpack --config "$build/CPackConfig.cmake" -B "$out" 2>&1) || fail "cpack failed: $log"
navd=$(ls "$out"/robostral-navd_*.deb 2>/dev/null) || fail "no robostral-navd package: $log"
tools=$(ls "$out"/robostral-navd-tools_*.deb 2>/dev/null) || fail "no robostral-navd-tools package: $log"
files_of() { dpkg-deb --fsys-tarfile "$1" | tar -t | sed 's|^\./|/|'; }
holds() {  # package file...: each file is in the package
  local package=$1 list f
  list=$(files_of "$package")
  for f in "${@:2}"; do
    grep -qxF "$f" <<<"$list" || fail "$(basename "$package") lacks $f (it holds: $(grep -v '/$' <<<"$list" | tr '\n' ' '))"
  done
}
holds "$navd" /usr/bin/robostral-navd /usr/lib/systemd/system/robostral-navd.service \
  /usr/lib/sysusers.d/robostral-navd.conf /usr/lib/tmpfiles.d/robostral-navd.conf \
  /usr/lib/udev/rules.d/60-robostral-rrc.rules /usr/lib/robostral/librobostral_opencv_camera.so \
  /usr/share/robostral/policy/model.pt /usr/share/robostral-navd/examples/jetauto.yaml \
  /usr/share/doc/robostral-navd/copyright /usr/share/doc/robostral-navd/changelog.gz
holds "$tools" /usr/bin/robostral-nav /usr/share/doc/robostral-navd-tools/copyright \
  /usr/share/doc/robostral-navd-tools/changelog.gz
files_of "$navd" | grep -qx '/usr/bin/robostral-nav' && fail "robostral-nav is in robostral-navd, not only in the tools"
files_of "$tools" | grep -qx '/usr/bin/robostral-navd' && fail "robostral-navd is in the tools package too"

# The unit runs the packaged binary.
unit=$(dpkg-deb --fsys-tarfile "$navd" | tar -xO ./usr/lib/systemd/system/robostral-navd.service)
grep -qx "ExecStart=/usr/bin/robostral-navd --config /etc/robostral-navd/config.yaml" <<<"$unit" ||
  fail "the packaged unit does not start /usr/bin/robostral-navd: $(grep '^Exec' <<<"$unit")"

# Dependencies: found by dpkg-shlibdeps for what the binaries link; the tools need the daemon's package.
depends=$(dpkg-deb -f "$navd" Depends)
for library in libc6 libstdc++6 libddsc0debian libyaml-cpp0.7 libopencv-core406 libsystemd0; do
  grep -q "\b$library\b" <<<"$depends" || fail "robostral-navd does not depend on $library: $depends"
done
grep -q libtorch <<<"$depends" && fail "robostral-navd depends on libtorch, which only the diffusion policy needs"
dpkg-deb -f "$tools" Depends | grep -q "robostral-navd (= " ||
  fail "robostral-navd-tools does not depend on its robostral-navd: $(dpkg-deb -f "$tools" Depends)"
packages=("$navd" "$tools")
if [ -f "$build/policy/librobostral_torchscript.so" ]; then
  torch=$(ls "$out"/robostral-navd-torchscript_*.deb 2>/dev/null) || fail "no robostral-navd-torchscript package: $log"
  holds "$torch" /usr/lib/robostral/librobostral_torchscript.so /usr/share/doc/robostral-navd-torchscript/copyright
  dpkg-deb -f "$torch" Depends | grep -q "robostral-navd (= .*libtorch" ||
    fail "robostral-navd-torchscript does not depend on robostral-navd and libtorch: $(dpkg-deb -f "$torch" Depends)"
  packages+=("$torch")
fi

# Maintainer scripts: the user, directories, udev and systemd are set up; nothing is started.
dpkg-deb -e "$navd" "$out/control"
for script in postinst prerm postrm; do
  [ -x "$out/control/$script" ] || fail "robostral-navd has no executable $script"
done
grep -q "systemd-sysusers robostral-navd.conf" "$out/control/postinst" || fail "postinst does not create the user"
grep -q "systemd-tmpfiles --create robostral-navd.conf" "$out/control/postinst" ||
  fail "postinst does not create the directories"
grep -q "systemctl daemon-reload" "$out/control/postinst" || fail "postinst does not reload systemd"
grep -q "udevadm control --reload-rules" "$out/control/postinst" || fail "postinst does not reload udev's rules"
if grep -nE "systemctl.*(start|enable|restart)|deb-systemd-invoke.*start" "$out/control/postinst"; then
  fail "postinst starts or enables the service"
fi

lint=$(lintian --fail-on error "${packages[@]}" 2>&1) || fail "lintian reports errors:
$lint"
echo "package: ${#packages[@]} packages hold what they should; lintian: $(grep -c '^W:' <<<"$lint") warnings, no error"
