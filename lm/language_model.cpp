#include "lm/language_model.hpp"

#include <string>
#include <utility>

#include "lm/lm_error.hpp"

namespace saycan::lm {

LanguageModel::LanguageModel(Transformer transformer, Tokenizer tokenizer)
    : transformer_(std::move(transformer)), tokenizer_(std::move(tokenizer)) {}

LanguageModel LanguageModel::load(const std::filesystem::path& gguf) {
  GgufFile file = GgufFile::open(gguf);
  Tokenizer tokenizer = Tokenizer::from_gguf(file);
  Transformer transformer = Transformer::from_gguf(std::move(file));
  // Every token id the tokenizer produces must have a row of logits.
  if (tokenizer.size() > transformer.config().n_vocab) {
    throw LmError(transformer.file().source() + ": the tokenizer has " + std::to_string(tokenizer.size()) +
                  " tokens, the model's vocabulary only " + std::to_string(transformer.config().n_vocab));
  }
  return LanguageModel(std::move(transformer), std::move(tokenizer));
}

}  // namespace saycan::lm
