#pragma once
// SentencePiece-style BPE (tokenizer.ggml.model = "llama"), as llama.cpp runs it: split the
// text into UTF-8 characters, then keep merging the adjacent pair whose concatenation is the
// highest-scoring token (leftmost on ties). What ends up as no token is spelled in byte
// tokens <0xNN>, which also covers bytes that are not valid UTF-8.
#include <string_view>
#include <vector>

#include "lm/vocabulary.hpp"

namespace saycan::lm {

// `text` has its spaces already escaped as U+2581 ("▁"). Appends to `out`.
void spm_encode(std::string_view text, const Vocabulary& vocabulary, std::vector<Token>& out);

}  // namespace saycan::lm
