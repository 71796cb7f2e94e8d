#pragma once
// The network of a GGUF model file: its hyperparameters and its weights, which view the
// file's mapping (held here) rather than copy it. Sessions run it; LanguageModel pairs it
// with the file's tokenizer.
//
//   auto net = saycan::lm::Transformer::load("model.gguf");
//   saycan::lm::Session session(net);
#include <filesystem>

#include "lm/gguf_file.hpp"
#include "lm/model_config.hpp"
#include "lm/model_weights.hpp"
#include "lm/output_rows.hpp"

namespace saycan::lm {

class Transformer {
 public:
  // Throws GgufError for a file that is not valid GGUF and LmError for one that is not a
  // model this engine runs, both naming the file.
  static Transformer load(const std::filesystem::path& gguf);
  static Transformer from_gguf(GgufFile file);

  const GgufFile& file() const { return file_; }
  const ModelConfig& config() const { return config_; }
  const ModelWeights& weights() const { return weights_; }
  // Output rows that replace the file's for their tokens (OutputRows), or none. Set them before
  // any session runs the model: sessions read them on every forward pass, unguarded. Throws
  // LmError for rows of another width than n_embd or a token outside the vocabulary.
  void set_output_rows(OutputRows rows);
  const OutputRows& output_rows() const { return output_rows_; }

 private:
  Transformer(GgufFile file, ModelConfig config, ModelWeights weights);

  GgufFile file_;
  ModelConfig config_;
  ModelWeights weights_;
  OutputRows output_rows_;
};

}  // namespace saycan::lm
