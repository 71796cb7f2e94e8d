#pragma once
// A language model from one GGUF file: the transformer that computes the logits and the
// tokenizer its vocabulary defines.
//
//   auto model = saycan::lm::LanguageModel::load("models/lm.gguf");
//   saycan::lm::TextScorer scorer(model, candidate_texts);
#include <filesystem>
#include <utility>

#include "lm/model_config.hpp"
#include "lm/tokenizer.hpp"
#include "lm/transformer.hpp"

namespace saycan::lm {

class LanguageModel {
 public:
  // Throws GgufError or LmError naming the file.
  static LanguageModel load(const std::filesystem::path& gguf);

  const Tokenizer& tokenizer() const { return tokenizer_; }
  const ModelConfig& config() const { return transformer_.config(); }
  const Transformer& transformer() const { return transformer_; }
  // See Transformer::set_output_rows: before any session runs the model.
  void set_output_rows(OutputRows rows) { transformer_.set_output_rows(std::move(rows)); }

 private:
  LanguageModel(Transformer transformer, Tokenizer tokenizer);

  Transformer transformer_;
  Tokenizer tokenizer_;
};

}  // namespace saycan::lm
