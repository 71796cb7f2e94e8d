# One skill's scores at one step.
string skill
float64 lm          # the language model's probability of the skill's text
float64 affordance  # V(s, g): the chance the skill succeeds from the current state
float64 combined    # what the planner maximised
int32 rank          # 1 for the chosen skill
bool excluded       # chosen too often in a row to be chosen again at this step
