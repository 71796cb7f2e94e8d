#!/usr/bin/env bash
# Reproduces models/affordance.uvfa from nothing: rollouts of the real skills in seeded random
# kitchens, then training; both seeded, so the same machine gives the same file. Also trains,
# for evaluation only, a model that never saw the lime or the tea bottle, and evaluates both on
# fresh rollouts. Run from the repository after scripts/setup; prints its run time at the end.
#
#   tools/affordance/make_model.sh [ROLLOUTS]      (default 48000)
#
# Two in five attempts are drawn among all skills, not only the possible ones: the planner
# scores every skill at every step, and the model must rule out what the hand cannot do.
set -euo pipefail
cd "$(dirname "$0")/../.."
rollouts="${1:-48000}"
possible_share=0.6
saycan=build/default/service/saycan
work=build/affordance
mkdir -p "$work"
[ -x "$saycan" ] || { echo "make_model: build first (scripts/setup)" >&2; exit 1; }
started=$(date +%s)

"$saycan" collect --rollouts "$rollouts" --possible-share "$possible_share" --seed 1 --out "$work/rollouts.bin"
"$saycan" train-affordance --data "$work/rollouts.bin" --out models/affordance.uvfa --seed 1 --quiet

held_out="lime,tea bottle"
"$saycan" collect --rollouts "$rollouts" --possible-share "$possible_share" --seed 2 --exclude "$held_out" --out "$work/rollouts-held-out.bin"
"$saycan" train-affordance --data "$work/rollouts-held-out.bin" --out "$work/held-out.uvfa" --seed 1 --quiet

"$saycan" eval-affordance --model models/affordance.uvfa --json --quiet >"$work/eval.json"
"$saycan" eval-affordance --model "$work/held-out.uvfa" --unseen "$held_out" --json --quiet >"$work/eval-held-out.json"
cat "$work/eval.json" "$work/eval-held-out.json"
echo "make_model: done in $(( $(date +%s) - started )) s"
