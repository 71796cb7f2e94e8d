#!/usr/bin/env bash
# The SDK for skill authors, as one would use it: installs this build into a fresh prefix,
# builds examples/plugins/wipe_table against it with find_package(saycan) alone, and loads the
# plugin so built into the installed `saycan serve`, which must then publish its skill.
#
#   installed_sdk_test.sh BUILD_DIR SOURCE_DIR CXX_COMPILER BUILD_TYPE DOMAIN
set -euo pipefail
build_dir=$1 source_dir=$2 cxx=$3 build_type=$4 domain=$5
work=$(mktemp -d)
serve=
cleanup() {
  if [ -n "$serve" ]; then kill -TERM "$serve" 2>/dev/null && wait "$serve" 2>/dev/null; fi
  rm -rf "$work"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*"
  for log in "$work"/*.log; do [ -f "$log" ] && { echo "--- $log"; tail -n 30 "$log"; }; done
  exit 1
}

prefix="$work/prefix"
cmake --install "$build_dir" --prefix "$prefix" >"$work/install.log" 2>&1 || fail "cmake --install"
for f in bin/saycan include/saycan/skills/skill_plugin.h lib/cmake/saycan/saycanConfig.cmake \
    lib/cmake/saycan/saycanConfigVersion.cmake lib/cmake/saycan/saycanTargets.cmake; do
  [ -e "$prefix/$f" ] || fail "the install has no $f"
done

# Only the installed prefix: the plugin's project must not reach into the saycan tree.
cmake -S "$source_dir/examples/plugins/wipe_table" -B "$work/plugin" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE="$build_type" >"$work/configure.log" 2>&1 ||
  fail "configuring the example plugin against the installed package"
grep -q "saycan_DIR:PATH=$prefix/" "$work/plugin/CMakeCache.txt" || fail "find_package(saycan) did not find the installed prefix"
if grep -rqF --include=flags.make -e "$source_dir/" "$work/plugin"; then fail "the plugin compiles with the saycan tree's headers"; fi
cmake --build "$work/plugin" -j2 >"$work/build.log" 2>&1 || fail "building the example plugin"
[ -f "$work/plugin/plugins/wipe_table.so" ] || fail "the build made no plugins/wipe_table.so"

robot="sdk-$$"
"$prefix/bin/saycan" serve --domain "$domain" --robot-id "$robot" --plugins "$work/plugin/plugins" >"$work/serve.log" 2>&1 &
serve=$!
for _ in $(seq 600); do
  grep -q " ready on DDS domain " "$work/serve.log" && break
  kill -0 "$serve" 2>/dev/null || fail "the installed saycan serve did not start"
  sleep 0.1
done
grep -q " ready on DDS domain " "$work/serve.log" || fail "the installed saycan serve was not ready within 60 s"
"$prefix/bin/saycan" skills --service --robot-id "$robot" --domain "$domain" --json >"$work/skills.log" 2>&1 ||
  fail "saycan skills --service"
grep -q '"text": "wipe the table"' "$work/skills.log" || fail "the running service does not list 'wipe the table'"
grep -qF "\"origin\": \"$work/plugin/plugins/wipe_table.so\"" "$work/skills.log" ||
  fail "the running service's 'wipe the table' is not the plugin built out of tree"
echo "installed the SDK, built wipe_table out of tree and loaded it into saycan serve"
