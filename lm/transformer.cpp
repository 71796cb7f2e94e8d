#include "lm/transformer.hpp"

#include <string>
#include <utility>
#include <vector>

#include "lm/lm_error.hpp"

namespace saycan::lm {

Transformer::Transformer(GgufFile file, ModelConfig config, ModelWeights weights)
    : file_(std::move(file)), config_(std::move(config)), weights_(std::move(weights)) {}

Transformer Transformer::load(const std::filesystem::path& gguf) { return from_gguf(GgufFile::open(gguf)); }

Transformer Transformer::from_gguf(GgufFile file) {
  ModelConfig config = ModelConfig::from_gguf(file);
  ModelWeights weights = ModelWeights::from_gguf(file, config);
  // The weights view the mapping, which stays where it is when the file object moves.
  return Transformer(std::move(file), std::move(config), std::move(weights));
}

void Transformer::set_output_rows(OutputRows rows) {
  if (!rows.empty() && rows.n_embd() != config_.n_embd) {
    throw LmError(file_.source() + ": output rows of " + std::to_string(rows.n_embd()) + " floats, the model's are " +
                  std::to_string(config_.n_embd));
  }
  std::vector<Token> all(rows.tokens().begin(), rows.tokens().end());
  all.insert(all.end(), rows.shifted().begin(), rows.shifted().end());
  for (Token t : all) {
    if (static_cast<std::size_t>(t) >= config_.n_vocab) {
      throw LmError(file_.source() + ": an output row for token " + std::to_string(t) + ", outside the vocabulary of " +
                    std::to_string(config_.n_vocab));
    }
  }
  output_rows_ = std::move(rows);
}

}  // namespace saycan::lm
