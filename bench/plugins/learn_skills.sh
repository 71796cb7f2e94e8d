#!/bin/sh
# Fits the value function to each skill of the bench plugin directory (saycan learn-skill), into
# the model the benchmark runs read by default, so that `saycan eval bench/wild_plugged.jsonl
# --plugins build/default/bench/plugins` scores them with learned values. Run it again after the
# value function is retrained: a retrained model starts without them.
#
#   bench/plugins/learn_skills.sh [ROLLOUTS]     (from the repository's root; default 400)
set -eu
saycan=build/default/service/saycan
plugins=build/default/bench/plugins
rollouts=${1:-400}
for skill in "wipe the table" "empty the trash can" "wave to the user" "shake the water bottle" "weigh the orange" "sweep the floor"; do
  nice -n 19 "$saycan" learn-skill "$skill" --plugins "$plugins" --rollouts "$rollouts" --threads 2 --quiet
done
