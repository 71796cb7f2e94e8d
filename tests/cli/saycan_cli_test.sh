#!/usr/bin/env bash
# The command line's contract: --help everywhere, exit 0 on success, 2 on a usage error and 1
# on any other failure, each failure with a one-line reason on stderr that names the problem.
set -u
saycan="$1"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

# expect CODE PATTERN -- ARGS...: runs saycan, checks the exit code and that stdout+stderr match.
expect() {
  local code="$1" pattern="$2"
  shift 3
  "$saycan" "$@" >"$work/out" 2>"$work/err"
  local got=$?
  if [ "$got" -ne "$code" ] || ! grep -Eq -- "$pattern" "$work/out" "$work/err"; then
    echo "FAIL: saycan $* -> exit $got (wanted $code), output did not match /$pattern/:"
    sed 's/^/  | /' "$work/out" "$work/err"
    failures=$((failures + 1))
  fi
  if [ "$code" -ne 0 ] && [ "$(wc -l <"$work/err")" -ne 1 ]; then
    echo "FAIL: saycan $* -> stderr is not one line:"
    sed 's/^/  | /' "$work/err"
    failures=$((failures + 1))
  fi
}

expect 0 "motion-demo" -- --help
expect 0 "usage: saycan motion-demo" -- motion-demo --help
expect 0 "usage: saycan bench motion" -- bench motion --help
expect 2 "unknown command 'fly'" -- fly
expect 2 "did you mean bench motion" -- bench
expect 2 "unknown option --speed" -- motion-demo --speed 3
expect 2 "--queries expects a whole number" -- bench motion --queries many
expect 2 "--seed needs a value" -- motion-demo --seed
expect 1 "no object 'unicorn'" -- motion-demo --object unicorn
expect 1 "unknown planner 'Dijkstra'" -- motion-demo --planner Dijkstra
expect 1 "cannot be opened" -- motion-demo --scene "$work/none.json"
echo '{"floor": ' >"$work/broken.json"
expect 1 "broken.json' is not valid JSON" -- motion-demo --scene "$work/broken.json"
expect 0 '"ok": true' -- motion-demo --json --object "coke can"
expect 0 "pre-grasp 10.0 cm above the lime" -- motion-demo --object lime
expect 0 '"checks_per_second"' -- bench motion --json --quiet --queries 3

if [ "$failures" -ne 0 ]; then
  echo "$failures command-line check(s) failed"
  exit 1
fi
echo "all command-line checks passed"
