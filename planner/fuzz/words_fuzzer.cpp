// libFuzzer entry for words files (planner/learned_words_json.hpp), without a model: each text is
// read for two, the shipped model as the seeds were written for it (its digest then, width 256)
// and a made-up one of width 4, so that small hand-written seeds reach the rows too. Any text must
// either be read or be refused with a WordsFileError; the rows of one that is read are applied to
// logits over a vocabulary just big enough for their tokens. The text is parsed from the bytes:
// reading the file in front of it is the bounded read of every reader (sim/regular_file.hpp),
// which the other targets fuzz.
#include "planner/learned_words_json.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace planner = saycan::planner;
  static const planner::WordsModel models[] = {{"ffe6612293adb1f0", 256}, {"00000000feedf00d", 4}};
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const auto& model : models) {
    try {
      const auto words = planner::parse_words(text, "fuzz.words", model);
      const auto& rows = words.rows;
      if (rows.n_embd() != model.n_embd || rows.rows().size() != rows.tokens().size() * rows.width() ||
          rows.shifts().size() != rows.shifted().size() * rows.context_width()) {
        __builtin_trap();
      }
      saycan::lm::Token top = -1;
      for (const auto t : rows.tokens()) top = std::max(top, t);
      for (const auto t : rows.shifted()) top = std::max(top, t);
      if (top < 0 || top >= (1 << 16)) continue;
      const auto n_vocab = static_cast<std::size_t>(top) + 1;
      const std::vector<float> features(2 * rows.width(), 0.5f);
      std::vector<float> logits(2 * n_vocab, 0.0f);
      rows.apply(features.data(), 2, logits.data(), n_vocab);
    } catch (const planner::WordsFileError&) {
    }
  }
  return 0;
}
