// What the commands that plan (run, eval, eval-lm) load, from their options or the shipped
// defaults under models/: the skills (built in, and --plugins), the affordance model over
// them, the language model, and the planner's options.
#pragma once

#include "affordance/affordance_scorer.hpp"
#include "affordance/model_file.hpp"
#include "cli/cli.hpp"
#include "lm/language_model.hpp"
#include "planner/planner.hpp"
#include "sim/robot.hpp"
#include "skills/plugin_loader.hpp"
#include "skills/skill_registry.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace saycan::cli {

// The --model of every command that reads language models.
inline const Option kModelOption = {
    "model", "GGUF[,GGUF]",
    "the language model, or several, an ensemble: p_LM is then the mean of their distributions "
    "(default models/saycan-lm.gguf)"};
inline const Option kPluginsOption = {"plugins", "DIR", "skill plugins and manifests to add to the built-in skills"};
inline const Option kAffordanceOption = {
    "affordance", "MODEL", "the affordance model, trained for the robot (default: the one its profile names)"};
// How skills' texts are scored (planner/relevance.hpp), for every command that plans.
inline const Options kLikelihoodOptions = {
    {"text-likelihood", "",
     "rank skills by their texts' log-probability over the whole vocabulary (SayCan's), not renormalised among the "
     "skills' "
     "texts at each token"},
    {"length-normalised", "", "the same, by the mean log-probability of their tokens, not the sum"},
};
// What planner_options() and the loaders below read, for every command that plans.
inline const Options kPlannerOptions = join({
    {{"mode", "M", "saycan (p_LM × V, default), no-affordance (p_LM alone) or affordance-only (V alone)"},
     kModelOption,
     {"prompt", "P",
      "how the language model reads the dialogue: native (the shipped model's dialogues), few-shot (SayCan's prompt, "
      "in the "
      "model's chat template when its file has one), or auto (default: native for a model trained by tools/lm, "
      "few-shot for "
      "any other)"},
     kAffordanceOption,
     kPluginsOption,
     {"step-limit", "N", "steps at most before giving up, 1 to 100 (default 16)"}},
    kLikelihoodOptions,
    {{"no-scene", "",
      "leave the Scene line out of the prompt: the model is not told where the robot is, what it holds or the drawer, "
      "as in "
      "SayCan; only the affordance knows"},
     {"as-typed", "",
      "give the model the request as typed: not in lower case, no typing errors mended (\"Bring me a pepsy\" is "
      "otherwise "
      "read as \"bring me a pepsi\")"}},
});

// What the benchmarks that start `saycan serve` as a child take and pass on to it.
inline const Options kServeChildOptions = {
    {"model", "GGUF", "passed to saycan serve"},
    {"affordance", "MODEL", "passed to saycan serve"},
    {"plugins", "DIR", "passed to saycan serve"},
};
// The words of `args` that pass kServeChildOptions on.
std::vector<std::string> serve_child_words(const Args& args);

// The built-in skills and those of --plugins DIR (a file that cannot be loaded is skipped
// with its reason on stderr).
skills::SkillRegistry load_skills(const Args& args, const sim::Scene& scene, const std::string& command);
// The same, with what was skipped in `skipped` instead of on stderr.
skills::SkillRegistry load_skills(const Args& args, const sim::Scene& scene,
                                  std::vector<skills::PluginLoadReport::Skipped>& skipped);
// The affordance model for `robot`: --affordance MODEL, else the one its profile names (a
// profile that names none is refused, saying how to train one). Refused, naming both robots,
// when it was trained for another robot or records none (affordance/model_robot.hpp).
std::filesystem::path affordance_model_file(const Args& args, const sim::Robot& robot);
affordance::ModelFile load_affordance_model(const std::filesystem::path& file, const sim::Robot& robot,
                                            const affordance::FeatureLayout& layout);
affordance::AffordanceScorer load_affordance(const Args& args, const sim::Robot& robot, const sim::Scene& scene,
                                             const skills::SkillRegistry& registry);
// The files of --model A.gguf[,B.gguf...] (several make an ensemble), or the shipped model's;
// and those models loaded, each with the words `learn-skill` taught it for the skills of
// --plugins DIR (DIR/<model>.words, planner/learned_words.hpp) when there are any. Words that
// do not fit the model are reported on stderr and left out.
std::vector<std::string> language_model_files(const Args& args);
std::vector<lm::LanguageModel> load_language_models(const Args& args);
// --length-normalised, --text-likelihood, or neither (the default, among the skills).
planner::SkillLikelihood skill_likelihood(const Args& args);
planner::PlannerOptions planner_options(const Args& args);

}  // namespace saycan::cli
