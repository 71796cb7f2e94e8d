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
# --robot is the robot profile on every command; the id of a robot's service is --robot-id.
expect 2 "unknown option --robot \(did you mean --robot-id\?\)" -- send "bring me a snack" --robot demo
expect 2 "--robot takes a robot profile \(FILE.json\), not 'demo'; the robot id is --robot-id" -- serve --robot demo
expect 2 "--queries expects a whole number" -- bench motion --queries many
expect 2 "--seed needs a value" -- motion-demo --seed
expect 1 "no object 'unicorn'" -- motion-demo --object unicorn
expect 1 "unknown planner 'Dijkstra'" -- motion-demo --planner Dijkstra
expect 1 "cannot be opened" -- motion-demo --scene "$work/none.json"
echo '{"floor": ' >"$work/broken.json"
expect 1 "broken.json' is not valid JSON" -- motion-demo --scene "$work/broken.json"
expect 0 '"ok": true' -- motion-demo --json --object "coke can"
expect 0 "pre-grasp 10.0 cm above the lime" -- motion-demo --object lime
# A profile mistake stops the start with the key, the value and what is allowed.
robot_dir="$(dirname "$0")/../../models/robot"
cp "$robot_dir/saycan_robot.urdf" "$work/"
sed 's/"left_finger_joint"/"elbow_joint"/' "$robot_dir/saycan_robot.json" >"$work/elbow.json"
expect 1 "elbow.json: gripper.finger_joint: 'elbow_joint' is a joint of the arm; expected a moving joint below gripper.link" -- motion-demo --robot "$work/elbow.json"
# A cache folder that cannot be made costs only the time.
touch "$work/blocker"
SAYCAN_CACHE_DIR="$work/blocker/saycan" expect 0 "pre-grasp 10.0 cm above the lime" -- motion-demo --object lime
expect 0 '"checks_per_second"' -- bench motion --json --quiet --queries 3

# saycan robot-setup: the matrix sampled once into the SRDF the profile names, which later loads
# read; a URDF edited since is refused with what to run.
mkdir "$work/setup"
cp "$robot_dir/saycan_robot.urdf" "$robot_dir/saycan_robot.json" "$work/setup/"
expect 0 "usage: saycan robot-setup PROFILE.json" -- robot-setup --help
expect 2 "expected one robot profile, PROFILE.json" -- robot-setup
expect 1 "robot profile '$work/none.json': .*none.json.*cannot be opened" -- robot-setup "$work/none.json"
expect 1 "cannot write $work/blocker/robot.srdf: no folder $work/blocker" -- robot-setup "$work/setup/saycan_robot.json" --output "$work/blocker/robot.srdf"
expect 1 "srdf: $work/setup/saycan_robot.srdf does not exist; run \`saycan robot-setup $work/setup/saycan_robot.json\` to make it" -- motion-demo --robot "$work/setup/saycan_robot.json"
expect 0 "^wrote $work/setup/saycan_robot.srdf: [0-9]+ pairs of links not checked \([0-9]+ Adjacent, .*\), 2 poses, digest [0-9a-f]{16}; sampled 200 states" -- robot-setup "$work/setup/saycan_robot.json" --samples 200 --quiet
expect 0 "pre-grasp 10.0 cm above the lime" -- motion-demo --object lime --robot "$work/setup/saycan_robot.json"
echo '<!-- edited -->' >>"$work/setup/saycan_robot.urdf"
expect 1 "saycan_robot.srdf is stale: .*run \`saycan robot-setup $work/setup/saycan_robot.json\` to remake it" -- motion-demo --robot "$work/setup/saycan_robot.json"
echo "my notes" >"$work/setup/saycan_robot.srdf"
expect 1 "saycan_robot.srdf is not an SRDF; --force replaces it" -- robot-setup "$work/setup/saycan_robot.json" --samples 200
expect 0 "^wrote $work/setup/saycan_robot.srdf" -- robot-setup "$work/setup/saycan_robot.json" --samples 200 --force
expect 0 "pre-grasp 10.0 cm above the lime" -- motion-demo --object lime --robot "$work/setup/saycan_robot.json"

# --min KEY=VALUE: every benchmark command holds its figures to floors, exit 1 when one is short.
for command in "bench motion" "bench skills" "bench lm" "bench service" "bench decision" eval eval-lm eval-affordance; do
  # shellcheck disable=SC2086  # "bench motion" is two words
  expect 0 "--min KEY=VALUE +exit 1 when the figure KEY" -- $command --help
done
expect 0 '"plan_success_rate"' -- bench motion --json --quiet --queries 3 --min plan_success_rate=1 --min checks_per_second=1
expect 1 '^saycan bench motion: plan_success_rate is 1, below its floor 1\.5$' -- bench motion --quiet --queries 3 --min plan_success_rate=1.5
expect 2 "option --min: no figure 'plan_rate'; the figures are .*plan_success_rate" -- bench motion --quiet --queries 3 --min plan_rate=1
expect 2 "option --min expects KEY=NUMBER, got 'plan_success_rate'" -- bench motion --min plan_success_rate
expect 0 '"rollouts_per_second"' -- bench skills --json --quiet --rollouts 20 --min rollouts_per_second=0.1

# saycan bench decision: the same instructions with the built-in skills and with composites
# added up to --skills, which the scene's objects and locations bound.
bench_dir="$(dirname "$0")/../../bench"
expect 0 '"skills": 120' -- bench decision "$bench_dir/instructions.jsonl" --count 1 --skills 120 --json --quiet --min base.steps=1
expect 0 '^   53 skills: decision median' -- bench decision "$bench_dir/instructions.jsonl" --count 1 --skills 60 --quiet
expect 2 "--skills 10 is fewer than the 53 skills there are already" -- bench decision "$bench_dir/instructions.jsonl" --skills 10
expect 1 "the scene's 15 objects and 5 locations make at most 803 skills, not 5000" -- bench decision "$bench_dir/instructions.jsonl" --skills 5000 --quiet

# saycan skills: the 53 built-in skills, and with a plugin directory ($2: the build's) the
# plugin's and the manifest's; a broken plugin is one line on stderr and changes nothing else.
plugins="${2:-}"
test_plugins="${3:-}"
expect 0 "usage: saycan skills" -- skills --help
expect 1 "plugin directory '$work/none' is not a directory" -- skills --plugins "$work/none"
# count_skills ARGS...: how many skills `saycan skills --json ARGS` lists (one "origin" line each).
count_skills() { "$saycan" skills --json "$@" 2>/dev/null | grep -c '"origin":'; }
if [ "$(count_skills)" -ne 53 ]; then
  echo "FAIL: saycan skills --json lists $(count_skills) skills, not the 53 built-in ones"
  failures=$((failures + 1))
fi
if [ -n "$plugins" ]; then
  expect 0 '"text": "wipe the table"' -- skills --json --plugins "$plugins"
  expect 0 "origin\": \"$plugins/wipe_table.so\"" -- skills --json --plugins "$plugins"
  expect 0 '"family": "composite"' -- skills --json --plugins "$plugins"
  expect 0 "throw away the coke can +composite +coke can +trash can" -- skills --plugins "$plugins"
  if [ "$(count_skills --plugins "$plugins")" -ne 55 ]; then
    echo "FAIL: saycan skills --plugins $plugins lists $(count_skills --plugins "$plugins") skills, not 53 + 2"
    failures=$((failures + 1))
  fi
fi
if [ -n "$plugins" ] && [ -n "$test_plugins" ]; then
  mkdir "$work/broken"
  cp "$plugins/wipe_table.so" "$test_plugins/wrong_abi.so" "$work/broken/"
  yes 'these bytes are not a shared library' | head -n 100 >"$work/broken/garbage.so"
  "$saycan" skills --json --plugins "$work/broken" >"$work/out" 2>"$work/err"
  got=$?
  if [ "$got" -ne 0 ] || [ "$(grep -c '"origin":' "$work/out")" -ne 54 ] || [ "$(wc -l <"$work/err")" -ne 2 ] ||
    ! grep -q "^saycan skills: skipped $work/broken/garbage.so: cannot be loaded" "$work/err" ||
    ! grep -q "^saycan skills: skipped $work/broken/wrong_abi.so: was built for skill plugin ABI" "$work/err"; then
    echo "FAIL: saycan skills --plugins (a broken plugin beside a good one) -> exit $got:"
    sed 's/^/  | /' "$work/err"
    failures=$((failures + 1))
  fi
fi

# The affordance commands, and the model file's refusals as a user meets them.
models="$(dirname "$0")/../../models"
expect 0 'collected 40 rollouts' -- collect --rollouts 40 --out "$work/r.bin" --quiet
expect 0 'trained \(bce\)' -- train-affordance --data "$work/r.bin" --out "$work/m.uvfa" --quiet --epochs 3
expect 0 '"auc_seen"' -- eval-affordance --model "$models/affordance.uvfa" --rollouts 40 --json --quiet
# The shipped model gives fewer than 1 % of the skills a full or empty hand rules out a V above 0.05.
expect 0 'ruled out by hand   0\.00[0-9] ' -- eval-affordance --model "$models/affordance.uvfa" --rollouts 40 --quiet
expect 2 'possible-share expects a number from 0 to 1, got .2.' -- collect --rollouts 5 --out "$work/x.bin" --possible-share 2
expect 2 '--out FILE is required' -- collect --rollouts 5
expect 1 "no object 'unicorn'" -- collect --rollouts 5 --out "$work/x.bin" --exclude unicorn
if [ -n "$plugins" ]; then
  # A copy of the plugin directory, which learn-skill writes the model's words into.
  cp -r "$plugins" "$work/plugins"
  expect 0 "'wipe the table': AUC .* before .* after" -- learn-skill "wipe the table" --plugins "$work/plugins" --rollouts 40 --out "$work/learned.uvfa" --quiet
  expect 0 "words of 1 plugged-in skills for .*saycan-lm.gguf: [0-9]* tokens fitted on .* wrote .*plugins/saycan-lm.words" -- \
    learn-skill "wipe the table" --plugins "$work/plugins" --words-only
  # The fit shows how far it has come, stage by stage, with the time left.
  for stage in "dialogue [0-9]+/[0-9]+, about [0-9]+ s left" "fit iteration 500/500, about 0 s left"; do
    tr '\r' '\n' <"$work/err" | grep -Eq "^.*words for saycan-lm.gguf: $stage" ||
      { echo "FAIL: learn-skill --words-only showed no progress /$stage/:"; sed 's/^/  | /' "$work/err"; failures=$((failures + 1)); }
  done
  # With its words the model chooses the skill; words learned for another model are left out,
  # by name, and planning goes on without them.
  echo '{"id": "wipe-1", "family": "wipe", "instruction": "wipe the table", "initial": {"robot_at": "table", "holding": "sponge"}, "success": {"did": "wipe the table"}}' >"$work/wipe.jsonl"
  expect 0 "^all +1 +1\.00 +1\.00" -- eval "$work/wipe.jsonl" --plugins "$work/plugins" --quiet
  sed -i 's/"model_digest":"[0-9a-f]*"/"model_digest":"0123456789abcdef"/' "$work/plugins/saycan-lm.words"
  expect 0 "saycan-lm.words: was learned for another model" -- eval "$work/wipe.jsonl" --plugins "$work/plugins" --quiet
fi
expect 1 "unknown skill 'fly to the moon'" -- learn-skill "fly to the moon" --rollouts 40 --out "$work/learned.uvfa"
head -c 600 "$models/affordance.uvfa" >"$work/cut.uvfa"
expect 1 'cut.uvfa.*truncated' -- eval-affordance --model "$work/cut.uvfa" --rollouts 10
printf 'not a model at all' >"$work/junk.uvfa"
expect 1 'junk.uvfa.*not a saycan affordance model' -- eval-affordance --model "$work/junk.uvfa" --rollouts 10
sed 's/"category": "cleaning"/"category": "tool"/' "$models/scenes/kitchen.json" >"$work/other-kitchen.json"
expect 1 'affordance.uvfa.*layout' -- eval-affordance --model "$models/affordance.uvfa" --scene "$work/other-kitchen.json" --rollouts 10

# A value function drives the robot it was trained for: another robot (the shipped URDF under
# another name) is refused the shipped model by every command that plans, the service at its
# start included, and plans with its own, which its profile names.
mkdir "$work/other"
sed 's/<robot name="saycan_robot"/<robot name="other_robot"/' "$robot_dir/saycan_robot.urdf" >"$work/other/other_robot.urdf"
grep -v '"srdf"\|"affordance"' "$robot_dir/saycan_robot.json" | sed 's/saycan_robot.urdf/other_robot.urdf/' >"$work/other/other_robot.json"
other="$work/other/other_robot.json"
expect 1 "robot profile '$other' names no affordance model: train one for the robot with \`tools/affordance/make_model.sh --robot $other\` and name it in the profile" -- run "bring me a snack" --robot "$other"
refused="affordance.uvfa: the model was trained for robot saycan_robot \(digest [0-9a-f]{16}\), not for robot other_robot \(digest [0-9a-f]{16}\) that this drives; .*make_model.sh --robot $other"
expect 1 "$refused" -- run "bring me a snack" --robot "$other" --affordance "$models/affordance.uvfa"
expect 1 "$refused" -- eval "$bench_dir/instructions.jsonl" --robot "$other" --affordance "$models/affordance.uvfa" --quiet
expect 1 "$refused" -- eval-affordance --robot "$other" --model "$models/affordance.uvfa" --rollouts 10
expect 1 "^saycan serve: .*$refused" -- serve --robot "$other" --affordance "$models/affordance.uvfa"
expect 1 "$refused" -- learn-skill "pick up the apple" --robot "$other" --affordance "$models/affordance.uvfa" --rollouts 20 --out "$work/x.uvfa"
# Its rollouts say whose they are: neither resumed into nor trained on as another robot's.
expect 1 "r.bin: cannot resume: the file holds rollouts of robot saycan_robot \(digest [0-9a-f]{16}\), not of other_robot" -- collect --robot "$other" --rollouts 50 --out "$work/r.bin" --resume --quiet
expect 1 "r.bin: the rollouts are of robot saycan_robot .*, not of robot other_robot .* of $other; give --robot the profile" -- train-affordance --robot "$other" --data "$work/r.bin" --out "$work/x.uvfa" --quiet
expect 0 'collected 40 rollouts' -- collect --robot "$other" --rollouts 40 --out "$work/other/r.bin" --quiet
expect 0 'trained \(bce\)' -- train-affordance --robot "$other" --data "$work/other/r.bin" --out "$work/other/other_robot.uvfa" --quiet --epochs 3
expect 1 "other_robot.uvfa: the model was trained for robot other_robot .*, not for robot saycan_robot" -- run "bring me a snack" --affordance "$work/other/other_robot.uvfa"
sed -i 's/"urdf": "other_robot.urdf",/"urdf": "other_robot.urdf",\n  "affordance": "other_robot.uvfa",/' "$other"
expect 0 '"auc_seen"' -- eval-affordance --robot "$other" --model "$work/other/other_robot.uvfa" --rollouts 20 --json --quiet
# Whether the plan succeeds is the instruction benchmark's to say; here, that it plans.
"$saycan" run "bring me a snack" --robot "$other" --json >"$work/out" 2>"$work/err"
if ! grep -q '"instruction": "bring me a snack"' "$work/out"; then
  echo "FAIL: saycan run --robot $other with the model its profile names did not plan:"
  sed 's/^/  | /' "$work/err"
  failures=$((failures + 1))
fi

# saycan bench lm: errors only here; scripts/peer-check runs it on a model, against llama.cpp.
expect 0 "usage: saycan bench lm" -- bench lm --help
expect 1 "none.gguf: cannot open" -- bench lm --no-peer --model "$work/none.gguf"
expect 1 "peer program '$work/none' is not there" -- bench lm --peer "$work/none" --model "$work/none.gguf"

# saycan tokenize; on llama.cpp's vocabulary files where ../shared is beside the checkout.
expect 0 "usage: saycan tokenize" -- tokenize --help
expect 2 "needs --model GGUF" -- tokenize hello
expect 2 "expects one TEXT, got 2" -- tokenize --model "$work/none.gguf" hello world
expect 1 "none.gguf: cannot open" -- tokenize --model "$work/none.gguf" hello
vocab="$(dirname "$0")/../../../shared/peer/llama.cpp-vocab"
if [ -d "$vocab" ]; then
  expect 0 '^15043 3186$' -- tokenize --model "$vocab/ggml-vocab-llama-spm.gguf" "Hello world"
  expect 0 '"tokens": \[' -- tokenize --json --model "$vocab/ggml-vocab-qwen2.gguf" -- "-Hello"
else
  echo "skipped saycan tokenize on vocabulary files: $vocab is absent"
fi

# The planner's commands: what they refuse before loading any model, and a model that is not there.
expect 0 "usage: saycan run" -- run --help
expect 0 "usage: saycan eval FILE" -- eval --help
expect 0 "usage: saycan eval-lm" -- eval-lm --help
expect 2 "the instruction is empty" -- run "  "
expect 2 "not valid UTF-8 \(byte 9\)" -- run $'bring me \xff'
expect 2 "1001 bytes long; at most 1000" -- run "$(head -c 1001 /dev/zero | tr '\0' a)"
expect 2 "unknown mode 'fast'" -- run "bring me a snack" --mode fast
expect 0 "usage: saycan bench soak" -- bench soak --help
expect 2 "option --minutes expects a number from" -- bench soak --minutes 0
expect 2 "option --log-max-mb expects a number from" -- serve --log-max-mb 0
# DDS Security: the CAs and identities, and what --security refuses before joining.
expect 0 "usage: saycan security init DIR" -- security init --help
expect 0 "usage: saycan security add DIR NAME --role ROLE" -- security add --help
expect 0 "governance $work/ca/governance.p7s" -- security init "$work/ca"
expect 2 "holds a CA already" -- security init "$work/ca"
expect 0 "alice: operator; use --security $work/ca/alice" -- security add "$work/ca" alice --role operator
expect 0 "kitchen: service of robot kitchen" -- security add "$work/ca" kitchen --role service --robot-id kitchen
expect 2 "unknown role 'admin'" -- security add "$work/ca" eve --role admin
expect 2 "a service identity needs its robot id" -- security add "$work/ca" svc --role service
expect 2 "only an operator may hold cancel-any" -- security add "$work/ca" olga --role observer --cancel-any
expect 2 "an identity's name is 1 to 64 letters" -- security add "$work/ca" "a,b" --role observer
expect 1 "no identity CA $work/none/identity_ca.pem" -- security add "$work/none" alice --role operator
expect 2 "--security expects DIR/NAME" -- status --security "$work/ca/"
expect 1 "no identity certificate $work/ca/nobody.pem" -- status --security "$work/ca/nobody"
# One step limit everywhere: what send accepts is what the service accepts.
expect 2 "option --step-limit expects a whole number from 0 to 100, got '101'" -- send "bring me a snack" --step-limit 101
expect 2 "option --step-limit expects a whole number from 1 to 100, got '101'" -- run "bring me a snack" --step-limit 101
expect 2 "give one instruction" -- run bring me a snack
expect 0 "usage: saycan dashboard" -- dashboard --help
expect 2 "--listen 0.0.0.0 reaches beyond this machine: give the writes' token with --token-file FILE" -- dashboard --listen 0.0.0.0:0
expect 2 "--listen '8080' is not HOST:PORT" -- dashboard --listen 8080
expect 2 "the port must be a number from 0 to 65535" -- dashboard --listen 127.0.0.1:70000
printf 'short\n' >"$work/token"
expect 1 "a token must be 16 to 256 characters, not 5" -- dashboard --listen 127.0.0.1:0 --token-file "$work/token"
expect 1 "none.gguf: cannot open" -- run "bring me a snack" --model "$work/none.gguf"
expect 2 "give the benchmark file" -- eval
expect 1 "none.jsonl: cannot be opened" -- eval "$work/none.jsonl"
expect 1 "none.gguf: cannot open" -- eval-lm --model "$work/none.gguf"
expect 2 "option --model names no file" -- run "bring me a snack" --model ,
if [ -f "$models/saycan-lm.gguf" ]; then
  expect 1 "none.gguf: cannot open" -- run "bring me a snack" --model "$models/saycan-lm.gguf,$work/none.gguf"
  cp "$models/saycan-lm.gguf" "$work/copy.gguf"
  expect 0 "done after [0-9]+ steps" -- run "bring me a snack" --model "$models/saycan-lm.gguf,$work/copy.gguf"
  expect 0 "done after [0-9]+ steps" -- run "bring me a snack" --html "$work/run.html"
  grep -q "<svg" "$work/run.html" || { echo "FAIL: saycan run --html wrote no drawing"; failures=$((failures + 1)); }
  expect 0 '"done": true' -- run "bring me a snack" --json
  echo '{"family": "nl_single", "instruction": "x", "plan": ["done"], "accept": [["done"]], "initial": {"robot_at": "moon"}}' >"$work/heldout.jsonl"
  expect 1 "heldout.jsonl:1: initial.robot_at: unknown location 'moon'" -- eval-lm --heldout "$work/heldout.jsonl" --quiet
  expect 1 "no 'done' within the step limit of 1" -- run "bring me a snack" --step-limit 1
  echo '{"id": "x-1", "family": "nl_single", "instruction": "go to the table", "success": {"robot_at": "table"}}' >"$work/one.jsonl"
  expect 0 '"families": \{' -- eval "$work/one.jsonl" --json --quiet
  # The shipped models go to the table and say done, on seed 1 as on every other.
  expect 0 "done after 2 steps; plan succeeded, execution succeeded" -- eval "$work/one.jsonl" --only x-1 --tables
  expect 0 '"plan_success": 1\.0' -- eval "$work/one.jsonl" --json --quiet --min plan_success=1 --min families.nl_single.exec_success=1
  expect 1 '^saycan eval: mean_steps is 2, below its floor 3$' -- eval "$work/one.jsonl" --quiet --min mean_steps=3
  expect 2 "option --min: no figure 'families.drawer.plan_success'; the figures are .*families.nl_single.plan_success" -- eval "$work/one.jsonl" --quiet --min families.drawer.plan_success=0.5
  expect 2 "no instruction with id 'x-2' in" -- eval "$work/one.jsonl" --only x-1,x-2
  expect 2 "leave out --json" -- eval "$work/one.jsonl" --tables --json
  # Lines with a "class" are counted per class as well as per family; a file without any shows no classes.
  if "$saycan" eval "$work/one.jsonl" --json --quiet | grep -q '"classes"'; then
    echo "FAIL: saycan eval reports classes for a file whose lines have none"
    failures=$((failures + 1))
  fi
  {
    echo '{"id": "c-1", "family": "nl_single", "class": "misspelling", "instruction": "go to teh table", "success": {"robot_at": "table"}}'
    echo '{"id": "c-2", "family": "nl_single", "class": "framing", "instruction": "could you go to the table?", "success": {"robot_at": "table"}}'
    echo '{"id": "c-3", "family": "nl_single", "class": "framing", "instruction": "I would like you at the trash can", "success": {"robot_at": "trash can"}}'
  } >"$work/classes.jsonl"
  expect 0 '"classes": \{' -- eval "$work/classes.jsonl" --json --quiet
  expect 0 '"framing": \{' -- eval "$work/classes.jsonl" --json --quiet
  expect 0 '"failures": \[\]' -- eval "$work/classes.jsonl" --json --quiet
  expect 0 '^nl_single +3 +1\.00 +1\.00 +2\.0$' -- eval "$work/classes.jsonl" --quiet
  expect 0 '^class +n +plan +exec +steps' -- eval "$work/classes.jsonl" --quiet
  expect 0 '^framing +2 +1\.00 +1\.00 +2\.0$' -- eval "$work/classes.jsonl" --quiet
  expect 0 '^misspelling +1 +1\.00 +1\.00 +2\.0$' -- eval "$work/classes.jsonl" --quiet
fi

if [ "$failures" -ne 0 ]; then
  echo "$failures command-line check(s) failed"
  exit 1
fi
echo "all command-line checks passed"
