#include "cli/cli.hpp"

namespace saycan::cli {

std::vector<Command> command_table() {
  return {motion_demo_command(),     bench_motion_command(), world_command(),         skills_command(),
          bench_skills_command(),    bench_lm_command(),     collect_command(),       train_affordance_command(),
          eval_affordance_command(), learn_skill_command(),  serve_command(),         send_command(),
          scores_command(),          status_command(),       cancel_command(),        reload_command(),
          security_init_command(),   security_add_command(), bench_service_command(), bench_soak_command(),
          bench_decision_command(),  tokenize_command(),     run_command(),           eval_command(),
          eval_lm_command(),         plugin_check_command(), dashboard_command(),     robot_setup_command()};
}

}  // namespace saycan::cli
