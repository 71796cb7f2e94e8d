#include "come_to_rest.hpp"

namespace saycan::household {

skills::SkillOutcome come_to_rest(skills::Execution& run) {
  if (run.outcome().ok) run.tuck("cannot tuck the arm");
  else run.recover();
  return run.outcome();
}

}  // namespace saycan::household
