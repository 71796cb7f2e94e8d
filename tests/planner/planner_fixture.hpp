// What the planner tests run on: the shipped kitchen and its skills, the shipped affordance
// model, and language models: a small one with random weights over a byte vocabulary (its
// preferences are arbitrary but fixed, which is all the loop's mechanics need) and the shipped
// one where it exists.
#pragma once

#include "affordance/affordance_scorer.hpp"
#include "affordance/learned_skill.hpp"
#include "affordance/model_file.hpp"
#include "lm/gguf_file.hpp"
#include "lm/language_model.hpp"
#include "lm/random_model.hpp"
#include "skills/builtin_skills.hpp"
#include "support/shipped_kitchen.hpp"
#include "support/temp_dir.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace saycan::planner::test {

inline const skills::SkillRegistry& kitchen_skills() {
  static const skills::SkillRegistry registry = [] {
    skills::SkillRegistry r;
    skills::register_builtin_skills(r, saycan::test::shipped_scene());
    return r;
  }();
  return registry;
}

// A registry of some of the kitchen's skills, in the order given.
inline skills::SkillRegistry some_skills(const std::vector<std::string>& texts) {
  skills::SkillRegistry r;
  for (const auto& t : texts) r.add(kitchen_skills().entry(t)->skill, "built-in");
  return r;
}

inline affordance::AffordanceScorer shipped_affordance(const skills::SkillRegistry& registry) {
  const affordance::FeatureLayout layout(saycan::test::shipped_scene());
  auto file = affordance::load_model(SAYCAN_MODELS_DIR "/affordance.uvfa", layout.describe());
  return affordance::AffordanceScorer(std::move(file.model), layout, registry,
                                      affordance::learned_embeddings(file.metadata));
}

// SentencePiece-style: the control tokens and the 256 byte tokens every text falls back to;
// `controls` adds control tokens after them (a chat template's markers), and a `chat_template`
// is written as tokenizer.chat_template.
inline std::vector<std::uint8_t> byte_vocabulary(const std::vector<std::string>& controls = {},
                                                 const std::string& chat_template = "") {
  lm::test::GgufWriter w;
  std::vector<std::string> tokens = {"<unk>", "<s>", "</s>"};
  std::vector<std::int32_t> types = {2, 3, 3};  // unknown, control, control
  for (const auto& c : controls) {
    tokens.push_back(c);
    types.push_back(3);
  }
  for (int b = 0; b < 256; ++b) {
    char name[8];
    std::snprintf(name, sizeof name, "<0x%02X>", b);
    tokens.push_back(name);
    types.push_back(6);  // byte
  }
  w.add_string("tokenizer.ggml.model", "llama");
  w.add_string_array("tokenizer.ggml.tokens", tokens);
  w.add_array("tokenizer.ggml.scores", std::vector<float>(tokens.size(), 0.0f));
  w.add_array("tokenizer.ggml.token_type", types);
  w.add<std::uint32_t>("tokenizer.ggml.unknown_token_id", 0);
  w.add<std::uint32_t>("tokenizer.ggml.bos_token_id", 1);
  w.add<std::uint32_t>("tokenizer.ggml.eos_token_id", 2);
  if (!chat_template.empty()) w.add_string("tokenizer.chat_template", chat_template);
  return w.bytes();
}

inline lm::LanguageModel make_random_language_model(
    std::size_t n_ctx, std::uint64_t seed = 7, const std::vector<std::uint8_t>& vocabulary_bytes = byte_vocabulary(),
    const std::string& architecture = "llama") {
  const saycan::test::TempDir dir;
  const auto vocabulary =
      lm::GgufFile::open(dir.write("vocabulary.gguf", std::string(vocabulary_bytes.begin(), vocabulary_bytes.end())));
  lm::test::RandomModelSpec spec;
  spec.vocabulary = &vocabulary;
  spec.architecture = architecture;
  spec.n_ctx = n_ctx;
  spec.seed = seed;
  const auto random = lm::test::make_random_model(spec);
  return lm::LanguageModel::load(dir.write("random.gguf", std::string(random.bytes.begin(), random.bytes.end())));
}

// Byte tokens: the header alone is some 600 of its 4096.
inline const lm::LanguageModel& random_language_model() {
  static const lm::LanguageModel model = make_random_language_model(4096);
  return model;
}

// The shipped model, or null while it is not there.
inline const lm::LanguageModel* shipped_language_model() {
  static const std::unique_ptr<const lm::LanguageModel> model =
      std::filesystem::exists(SAYCAN_MODELS_DIR "/saycan-lm.gguf")
          ? std::make_unique<const lm::LanguageModel>(lm::LanguageModel::load(SAYCAN_MODELS_DIR "/saycan-lm.gguf"))
          : nullptr;
  return model.get();
}

}  // namespace saycan::planner::test
