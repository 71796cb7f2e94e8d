#include "cli/planner_loading.hpp"

#include "cli/plugin_vetting.hpp"

#include "affordance/learned_skill.hpp"
#include "affordance/model_robot.hpp"
#include "planner/learned_words.hpp"
#include "planner/step_limit.hpp"
#include "sim/robot_identity.hpp"
#include "skills/builtin_skills.hpp"
#include "skills/plugin_loader.hpp"

#include <iostream>

namespace saycan::cli {

skills::SkillRegistry load_skills(const Args& args, const sim::Scene& scene, const std::string& command) {
  std::vector<skills::PluginLoadReport::Skipped> skipped;
  auto registry = load_skills(args, scene, skipped);
  for (const auto& s : skipped) std::cerr << "saycan " << command << ": skipped " << s.error << "\n";
  return registry;
}

skills::SkillRegistry load_skills(const Args& args, const sim::Scene& scene,
                                  std::vector<skills::PluginLoadReport::Skipped>& skipped) {
  skills::SkillRegistry registry;
  skills::register_builtin_skills(registry, scene);
  if (const auto dir = args.value("plugins"))
    skipped = skills::load_plugin_directory(*dir, registry, scene, child_process_vetter(args)).skipped;
  return registry;
}

std::filesystem::path affordance_model_file(const Args& args, const sim::Robot& robot) {
  if (const auto given = args.value("affordance")) return *given;
  if (robot.profile.affordance.empty()) {
    const std::string profile = robot.profile.file.string();
    throw std::runtime_error(
        "robot profile '" + profile +
        "' names no affordance model: train one for the robot with "
        "`tools/affordance/make_model.sh --robot " +
        profile + "` and name it in the profile (\"affordance\": \"FILE.uvfa\"), or give --affordance MODEL");
  }
  return robot.profile.affordance;
}

affordance::ModelFile load_affordance_model(const std::filesystem::path& file, const sim::Robot& robot,
                                            const affordance::FeatureLayout& layout) {
  auto model = affordance::load_model(file, layout.describe());
  affordance::require_model_robot(file, model.metadata, sim::robot_identity(robot), robot.profile.file);
  return model;
}

affordance::AffordanceScorer load_affordance(const Args& args, const sim::Robot& robot, const sim::Scene& scene,
                                             const skills::SkillRegistry& registry) {
  const affordance::FeatureLayout layout(scene);
  auto file = load_affordance_model(affordance_model_file(args, robot), robot, layout);
  return affordance::AffordanceScorer(std::move(file.model), layout, registry,
                                      affordance::learned_embeddings(file.metadata));
}

std::vector<std::string> serve_child_words(const Args& args) {
  std::vector<std::string> out;
  for (const auto& o : kServeChildOptions) {
    if (const auto v = args.value(o.name)) out.insert(out.end(), {"--" + o.name, *v});
  }
  return out;
}

std::vector<std::string> language_model_files(const Args& args) {
  if (!args.value("model")) return {(sim::models_dir() / "saycan-lm.gguf").string()};
  auto files = args.list("model");
  if (files.empty()) throw UsageError("option --model names no file");
  return files;
}

std::vector<lm::LanguageModel> load_language_models(const Args& args) {
  std::vector<lm::LanguageModel> out;
  for (const auto& file : language_model_files(args)) {
    out.push_back(lm::LanguageModel::load(file));
    const auto dir = args.value("plugins");
    if (!dir) continue;
    const auto words = planner::words_file(*dir, file);
    if (!std::filesystem::exists(words)) continue;
    try {
      out.back().set_output_rows(planner::load_words(words, out.back()).rows);
    } catch (const std::exception& e) {
      std::cerr << "saycan: the plugged-in skills' words are not used: " << e.what() << "\n";
    }
  }
  return out;
}

planner::SkillLikelihood skill_likelihood(const Args& args) {
  if (args.flag("length-normalised") && args.flag("text-likelihood"))
    throw UsageError("--length-normalised and --text-likelihood exclude each other");
  if (args.flag("length-normalised")) return planner::SkillLikelihood::text_mean;
  if (args.flag("text-likelihood")) return planner::SkillLikelihood::text;
  return planner::SkillLikelihood::among_skills;
}

planner::PlannerOptions planner_options(const Args& args) {
  planner::PlannerOptions options;
  if (const auto mode = args.value("mode")) {
    try {
      options.mode = planner::parse_mode(*mode);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
  }
  options.step_limit = static_cast<int>(args.integer_or("step-limit", options.step_limit, 1, planner::kMaxStepLimit));
  options.likelihood = skill_likelihood(args);
  options.scene_line = !args.flag("no-scene");
  options.spelling = !args.flag("as-typed");
  if (const auto prompt = args.value("prompt")) {
    const auto style = planner::parse_prompt_style(*prompt);
    if (!style) throw UsageError("--prompt is auto, native or few-shot, not '" + *prompt + "'");
    options.prompt = *style;
  }
  return options;
}

}  // namespace saycan::cli
