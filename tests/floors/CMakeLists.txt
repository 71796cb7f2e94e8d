# The headline figures held to floors just under what they measure today (README), so that a
# change that costs plan success, the language model's top-1 or an affordance family's AUC fails
# CI instead of only moving a table. Each figure is deterministic for its seed, so the floors are
# tight: at most one step of eval-lm's held-out set more ranked wrong, no other loss. A change
# that moves a figure on purpose moves its floor with the README's figure.
# Together they take about 110 s of CPU time, 70 s on two idle cores (eval-lm 27, the wide
# development set 13, the other evals 1 to 6 each, eval-affordance 4 and 7, bench skills 2 and
# 3); label `floors` (`ctest --preset default -L floors`). The figures
# are a Release build's, and a sanitized build would take hours over them: only Release has them.

if(NOT CMAKE_BUILD_TYPE STREQUAL "Release")
  return()
endif()

# Plan and execution success on bench/instructions.jsonl, seed 1, the shipped models: 120 of 133.
add_test(NAME floor_eval_plan_success
  COMMAND saycan eval ${SAYCAN_SOURCE_ROOT}/bench/instructions.jsonl --quiet
    --min plan_success=0.902 --min exec_success=0.902)

# People's requests of the development set written apart from the generator
# (bench/people_wide_dev.jsonl), seed 1, the shipped models: plan 195 of 250, execution 196.
add_test(NAME floor_eval_people_wide_dev
  COMMAND saycan eval ${SAYCAN_SOURCE_ROOT}/bench/people_wide_dev.jsonl --quiet
    --min plan_success=0.780 --min exec_success=0.784)

# The skills plugged in after training, with the words the build learned for them from their
# phrasings (bench/plugins), seed 1: direct requests 13 of 14, paraphrases 11 of 13; on the
# development set, 35 of 36 and 24 of 36.
add_test(NAME floor_eval_plugged_skills
  COMMAND saycan eval ${SAYCAN_SOURCE_ROOT}/bench/wild_plugged.jsonl --plugins ${CMAKE_BINARY_DIR}/bench/plugins --quiet
    --min classes.plugged_direct.plan_success=0.928 --min classes.plugged_paraphrased.plan_success=0.846)
add_test(NAME floor_eval_plugged_dev
  COMMAND saycan eval ${SAYCAN_SOURCE_ROOT}/bench/plugged_dev.jsonl --plugins ${CMAKE_BINARY_DIR}/bench/plugins --quiet
    --min classes.plugged_direct.plan_success=0.972 --min classes.plugged_paraphrased.plan_success=0.666)

# Top-1 of the shipped language model, teacher-forced: held-out dialogues 0.9661 (3,619 of 3,746
# steps), the benchmark's instructions 0.9269, the paraphrases 0.9078.
add_test(NAME floor_eval_lm_top1
  COMMAND saycan eval-lm --quiet --min top1_heldout=0.966 --min top1_bench=0.926 --min top1_paraphrase=0.907)

# The shipped affordance model's ROC AUC on 4,000 fresh rollouts of seed 7000001, overall 0.99861
# and per family: close drawer 0.99675, open drawer 0.89700, pick 0.97919, put down 1.
add_test(NAME floor_eval_affordance_auc
  COMMAND saycan eval-affordance --model ${SAYCAN_SOURCE_ROOT}/models/affordance.uvfa --quiet
    --min auc_seen=0.998 "--min=auc_by_family.close drawer=0.996" "--min=auc_by_family.open drawer=0.896"
    --min auc_by_family.pick=0.979 "--min=auc_by_family.put down=0.999")

# The second shipped robot, the Panda-like arm, with the value function trained for it
# (models/robot/panda/panda_mounted.uvfa): plan success on bench/instructions.jsonl, seed 1,
# 120 of 133 (execution 120), and its affordance model's AUC, overall 0.99605, close drawer
# 0.91884, open drawer 1, pick 0.92213, put down 0.99983.
add_test(NAME floor_eval_plan_success_panda
  COMMAND saycan eval ${SAYCAN_SOURCE_ROOT}/bench/instructions.jsonl
    --robot ${SAYCAN_SOURCE_ROOT}/models/robot/panda/panda_mounted.json --quiet
    --min plan_success=0.902 --min exec_success=0.902)
add_test(NAME floor_eval_affordance_auc_panda
  COMMAND saycan eval-affordance --model ${SAYCAN_SOURCE_ROOT}/models/robot/panda/panda_mounted.uvfa
    --robot ${SAYCAN_SOURCE_ROOT}/models/robot/panda/panda_mounted.json --quiet
    --min auc_seen=0.995 "--min=auc_by_family.close drawer=0.918" "--min=auc_by_family.open drawer=0.999"
    --min auc_by_family.pick=0.921 "--min=auc_by_family.put down=0.999")

# The real skills on 2,000 random kitchens of seed 1, on the shipped robot and on the shipped
# Panda-like arm (models/robot/panda): success per family, which counts the attempts a random
# kitchen makes impossible (the object elsewhere, the drawer already open) alike for both.
# Shipped robot: pick 76 of 342, put down 101 of 201, open drawer 33 of 48, close drawer 13 of
# 23; the Panda-like arm, whose kitchens differ a little (its hand decides where things lie in
# the drawer): pick 102 of 350, put down 100 of 204, open drawer 34 of 50, close drawer 15 of 25.
add_test(NAME floor_bench_skills_shipped_robot
  COMMAND saycan bench skills --rollouts 2000 --quiet --json
    --min families.pick.success_rate=0.222 "--min=families.put down.success_rate=0.502"
    "--min=families.open drawer.success_rate=0.687" "--min=families.close drawer.success_rate=0.565")
add_test(NAME floor_bench_skills_panda
  COMMAND saycan bench skills --robot ${SAYCAN_SOURCE_ROOT}/models/robot/panda/panda_mounted.json --rollouts 2000
    --quiet --json --min families.pick.success_rate=0.291 "--min=families.put down.success_rate=0.490"
    "--min=families.open drawer.success_rate=0.679" "--min=families.close drawer.success_rate=0.599")

# Each runs on every core (the language model's thread pool, the rollout workers), and a pool
# that shares its cores with another test slows down many times over: so each has both of
# CTest's slots, and starts first, as the longest tests of the suite.
set_tests_properties(floor_eval_plan_success floor_eval_people_wide_dev floor_eval_plugged_skills floor_eval_plugged_dev
  floor_eval_lm_top1
  floor_eval_affordance_auc floor_bench_skills_shipped_robot floor_bench_skills_panda floor_eval_plan_success_panda
  floor_eval_affordance_auc_panda
  PROPERTIES
  LABELS floors PROCESSORS 2 COST 10000 TIMEOUT 1200)
