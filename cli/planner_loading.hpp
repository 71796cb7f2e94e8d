// What the commands that plan (run, eval, eval-lm) load, from their options or the shipped
// defaults under models/: the skills (built in, and --plugins), the affordance model over
// them, the language model, and the planner's options.
#pragma once

#include "affordance/affordance_scorer.hpp"
#include "cli/cli.hpp"
#include "lm/language_model.hpp"
#include "planner/planner.hpp"
#include "skills/plugin_loader.hpp"
#include "skills/skill_registry.hpp"

#include <set>
#include <string>
#include <vector>

namespace saycan::cli {

inline const std::set<std::string> kPlannerOptions = {"model", "affordance", "plugins", "mode", "step-limit", "prompt"};
inline const std::set<std::string> kPlannerFlags = {"length-normalised", "text-likelihood", "no-scene", "as-typed"};
// How skills' texts are scored (planner/relevance.hpp), for every command that plans.
#define SAYCAN_LIKELIHOOD_OPTIONS_HELP                                                                  \
  "  --text-likelihood    rank skills by their texts' log-probability over the whole vocabulary\n"    \
  "                       (SayCan's), not renormalised among the skills' texts at each token\n"     \
  "  --length-normalised  the same, by the mean log-probability of their tokens, not the sum\n"
// The --model line of every command that reads language models.
#define SAYCAN_MODEL_OPTION_HELP                                                         \
  "  --model GGUF[,GGUF]  the language model, or several, an ensemble: p_LM is then\n"    \
  "                       the mean of their distributions (default models/saycan-lm.gguf)\n"
inline constexpr const char* kPlannerOptionsHelp =
    "  --mode M             saycan (p_LM × V, default), no-affordance (p_LM alone) or affordance-only (V alone)\n"
    SAYCAN_MODEL_OPTION_HELP
    "  --prompt P           how the language model reads the dialogue: native (the shipped model's\n"
    "                       dialogues), few-shot (SayCan's prompt, in the model's chat template when\n"
    "                       its file has one), or auto (default: native for a model trained by\n"
    "                       tools/lm, few-shot for any other)\n"
    "  --affordance MODEL   the affordance model (default models/affordance.uvfa)\n"
    "  --plugins DIR        skill plugins and manifests to add to the built-in skills\n"
    "  --step-limit N       steps at most before giving up, 1 to 100 (default 16)\n"
    SAYCAN_LIKELIHOOD_OPTIONS_HELP
    "  --no-scene           leave the Scene line out of the prompt: the model is not told where the robot\n"
    "                       is, what it holds or the drawer, as in SayCan; only the affordance knows\n"
    "  --as-typed           give the model the request as typed: not in lower case, no typing errors\n"
    "                       mended (\"Bring me a pepsy\" is otherwise read as \"bring me a pepsi\")\n";

// The built-in skills and those of --plugins DIR (a file that cannot be loaded is skipped
// with its reason on stderr).
skills::SkillRegistry load_skills(const Args& args, const sim::Scene& scene, const std::string& command);
// The same, with what was skipped in `skipped` instead of on stderr.
skills::SkillRegistry load_skills(const Args& args, const sim::Scene& scene, std::vector<skills::PluginLoadReport::Skipped>& skipped);
affordance::AffordanceScorer load_affordance(const Args& args, const sim::Scene& scene, const skills::SkillRegistry& registry);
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
