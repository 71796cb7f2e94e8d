# /<robot>/saycan/score_table: one step's scores of every skill, in the registry's order, and
# what came of the chosen one.
string request_id
int32 step          # 1, 2, ...
string mode         # the request's mode, which says what "combined" combines
ScoreRow[] rows
string chosen
bool ok             # whether the chosen skill succeeded
string reason       # why it failed
float64 decision_ms # language model and affordance, wall time
float64 duration_s  # execution, simulated time
