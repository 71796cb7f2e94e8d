#!/usr/bin/env bash
# Trains the value function for a robot from nothing: rollouts of the real skills of the robot
# in seeded random kitchens, then training; both seeded, so the same machine gives the same
# file (for the shipped robot, models/affordance.uvfa). Also trains, for evaluation only, a
# model that never saw the lime or the tea bottle, and evaluates both on fresh rollouts of the
# same robot. Run from the repository after scripts/setup; prints its run time at the end.
#
#   tools/affordance/make_model.sh [--robot PROFILE] [--out FILE] [ROLLOUTS]   (default 48000)
#
# The model records the robot it was trained for, and every command that plans refuses it for
# another. For the shipped robot it goes to models/affordance.uvfa, which the shipped profile
# names; for another, to FILE or beside its profile (my_robot/my_robot.json gives
# my_robot/my_robot.uvfa), and the script prints the line that names it in the profile.
#
# Two in five attempts are drawn among all skills, not only the possible ones: the planner
# scores every skill at every step, and the model must rule out what the hand cannot do.
set -euo pipefail
usage() { sed -n '2,/^set /p' "$0" | sed '$d; s/^# \{0,1\}//'; }
profile=
out=
rollouts=48000
# PROFILE and FILE as the caller meant them, made absolute before the repository becomes the folder.
while [ $# -gt 0 ]; do
  case "$1" in
    --robot) [ $# -ge 2 ] || { echo "make_model: --robot needs a profile" >&2; exit 2; }; profile=$(realpath -m "$2"); shift 2 ;;
    --out) [ $# -ge 2 ] || { echo "make_model: --out needs a file" >&2; exit 2; }; out=$(realpath -m "$2"); shift 2 ;;
    -h | --help) usage; exit 0 ;;
    -*) echo "make_model: unknown option $1 (see --help)" >&2; exit 2 ;;
    *) rollouts=$1; shift ;;
  esac
done
cd "$(dirname "$0")/../.."
shipped=models/robot/saycan_robot.json
profile=${profile:-$shipped}
[ -f "$profile" ] || { echo "make_model: no robot profile $profile" >&2; exit 2; }
possible_share=0.6
saycan=build/default/service/saycan
[ -x "$saycan" ] || { echo "make_model: build first (scripts/setup)" >&2; exit 1; }
stem=$(basename "$profile" .json)
if [ "$(realpath "$profile")" = "$(realpath "$shipped")" ]; then
  work=build/affordance
  out=${out:-models/affordance.uvfa}
else
  work=build/affordance/$stem
  out=${out:-$(dirname "$profile")/$stem.uvfa}
fi
mkdir -p "$work"
robot=(--robot "$profile")
started=$(date +%s)

"$saycan" collect "${robot[@]}" --rollouts "$rollouts" --possible-share "$possible_share" --seed 1 --out "$work/rollouts.bin"
"$saycan" train-affordance "${robot[@]}" --data "$work/rollouts.bin" --out "$out" --seed 1 --quiet

held_out="lime,tea bottle"
"$saycan" collect "${robot[@]}" --rollouts "$rollouts" --possible-share "$possible_share" --seed 2 --exclude "$held_out" --out "$work/rollouts-held-out.bin"
"$saycan" train-affordance "${robot[@]}" --data "$work/rollouts-held-out.bin" --out "$work/held-out.uvfa" --seed 1 --quiet

"$saycan" eval-affordance "${robot[@]}" --model "$out" --json --quiet >"$work/eval.json"
"$saycan" eval-affordance "${robot[@]}" --model "$work/held-out.uvfa" --unseen "$held_out" --json --quiet >"$work/eval-held-out.json"
cat "$work/eval.json" "$work/eval-held-out.json"
echo "make_model: done in $(( $(date +%s) - started )) s; wrote $out"
# The profile names its model relative to itself.
named=$(python3 -c 'import json, os, sys
p = json.load(open(sys.argv[1]))
print(os.path.join(os.path.dirname(sys.argv[1]), p["affordance"]) if "affordance" in p else "")' "$profile")
if [ -z "$named" ] || [ "$(realpath -m "$named")" != "$(realpath -m "$out")" ]; then
  echo "make_model: to drive the robot with it, add to $profile: \"affordance\": \"$(realpath -m --relative-to="$(dirname "$profile")" "$out")\""
fi
