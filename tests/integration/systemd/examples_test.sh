#!/usr/bin/env bash
# Every example configuration under systemd/examples passes `robostral-navd --check-config`, every
# key it uses is documented in docs/configuration.md, and there is one per platform.
set -u
navd=$1
examples=$2
docs=$3
fail() { echo "FAIL: $*" >&2; exit 1; }

for platform in sim jetauto odrive_diff agilex galaxea_r1 ros2_cmd_vel unitree_go2 px4; do
  file="$examples/$platform.yaml"
  [ -f "$file" ] || fail "no example for platform $platform ($file)"
  grep -Eq "^  type: $platform\$" "$file" || fail "$file: platform.type is not $platform"
done

count=0
for file in "$examples"/*.yaml; do
  out=$("$navd" --check-config "$file" 2>&1); rc=$?
  [ $rc -eq 0 ] || fail "$file: --check-config exit $rc: $out"
  # Keys: words before ': ' (block and flow mappings), comments removed.
  keys=$(sed -e 's/[[:space:]]#.*$//' -e 's/^#.*$//' "$file" | grep -oE '[A-Za-z_][A-Za-z0-9_]*:( |$)' |
         sed 's/:.*$//' | sort -u)
  for key in $keys; do
    # In backticks (a table row, a key path) or a section heading.
    grep -Eq "\`([^\`]*[^A-Za-z0-9_\`])?$key([^A-Za-z0-9_\`][^\`]*)?\`|^#+ $key\$" "$docs" ||
      fail "$file: key '$key' is not documented in $docs"
  done
  count=$((count + 1))
done
echo "examples: $count files valid, every key documented"
