#include "lm/transformer.hpp"

#include <utility>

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

}  // namespace saycan::lm
