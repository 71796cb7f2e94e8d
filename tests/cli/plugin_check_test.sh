#!/usr/bin/env bash
# saycan plugin-check, and the commands that run it before a plugin enters their process: a
# good plugin loads, a truncated copy is refused before dlopen, and a plugin whose loading
# crashes is skipped with the signal while the others still load.
set -u
saycan="$1"
plugins="$2"
test_plugins="$3"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

fail() {
  echo "FAIL: $1"
  sed 's/^/  | /' "$work/out" "$work/err"
  failures=$((failures + 1))
}

"$saycan" plugin-check "$plugins/wipe_table.so" --json >"$work/out" 2>"$work/err"
[ $? -eq 0 ] && grep -q '"loads":true' "$work/out" && grep -q 'wipe the table' "$work/out" || fail "the example plugin does not pass plugin-check"

size=$(stat -c %s "$plugins/wipe_table.so")
head -c $((size / 2)) "$plugins/wipe_table.so" >"$work/cut.so"
"$saycan" plugin-check "$work/cut.so" >"$work/out" 2>"$work/err"
[ $? -eq 1 ] && grep -q "cut.so: cannot be loaded: .*outside the file" "$work/err" && [ "$(wc -l <"$work/err")" -eq 1 ] ||
  fail "a truncated plugin is not refused with one line naming it"

"$saycan" plugin-check >"$work/out" 2>"$work/err"
[ $? -eq 2 ] || fail "plugin-check without a file is not a usage error"

mkdir "$work/dir"
cp "$test_plugins/crashing_entry.so" "$plugins/wipe_table.so" "$work/dir/"
"$saycan" skills --plugins "$work/dir" >"$work/out" 2>"$work/err"
[ $? -eq 0 ] || fail "saycan skills fails when a plugin's loading crashes"
grep -q "skipped $work/dir/crashing_entry.so: loading it crashed with signal 4 (SIGILL) in a check process" "$work/err" ||
  fail "the crashing plugin is not reported with its signal"
grep -q "wipe the table" "$work/out" || fail "the good plugin beside the crashing one is not loaded"

[ "$failures" -eq 0 ] && echo "plugin-check: all passed"
exit $((failures > 0))
