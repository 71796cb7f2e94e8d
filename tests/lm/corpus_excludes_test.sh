#!/usr/bin/env bash
# tools/lm/check_corpus_excludes.py on real dialogues: 20,000 of the generator's pass; the same
# corpus with one benchmark instruction planted (cased and punctuated otherwise) fails naming its
# id and not its text; a file that is no dialogue corpus is refused.
set -u
saycan="$1"
root="$(cd "$(dirname "$0")/../.." && pwd)"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; sed 's/^/  | /' "$work/out"; failures=$((failures + 1)); }
check() { /usr/bin/python3 "$root/tools/lm/check_corpus_excludes.py" "$@" >"$work/out" 2>&1; }

"$saycan" skills --json >"$work/skills.json" || exit 1
/usr/bin/python3 "$root/tools/lm/make_corpus.py" --skills "$work/skills.json" --out "$work/corpus.txt" \
  --dialogues 20000 --seed 1 >/dev/null || exit 1

check --corpus "$work/corpus.txt"
[ $? -eq 0 ] || fail "the generated dialogues hold a benchmark instruction"

read -r id text < <(/usr/bin/python3 -c '
import json, sys
entry = json.loads(open(sys.argv[1]).readlines()[40])
print(entry["id"], entry["instruction"])' "$root/bench/wild.jsonl")
planted="$(echo "$text" | tr '[:lower:]' '[:upper:]')!!"
{ cat "$work/corpus.txt"; echo "Human:   $planted"; echo "Robot: 1. done."; } >"$work/planted.txt"
check --corpus "$work/planted.txt"
code=$?
[ $code -eq 1 ] || fail "a planted instruction: exit $code, not 1"
grep -q "($id)" "$work/out" || fail "a planted instruction: the output does not name $id"
! grep -qiF "$text" "$work/out" || fail "a planted instruction: the output shows its text"

check --corpus "$work/planted.txt" --bench "$root/bench/instructions.jsonl"
[ $? -eq 0 ] || fail "--bench: an instruction of another file counted"

echo "not a dialogue" >"$work/plain.txt"
check --corpus "$work/plain.txt"
code=$?
[ $code -eq 2 ] && grep -q "not a dialogue corpus" "$work/out" || fail "a file without Human: lines: exit $code"

if [ "$failures" -ne 0 ]; then
  echo "$failures check(s) failed"
  exit 1
fi
echo "check_corpus_excludes: all checks passed"
