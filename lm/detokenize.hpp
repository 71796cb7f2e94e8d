#pragma once
// Token ids back to text, as llama.cpp's llama_detokenize(remove_special = false,
// unparse_special = false) does it: control and unknown tokens print nothing, byte tokens
// their byte, and byte-level BPE tokens the bytes their characters stand for.
#include <string>
#include <string_view>

#include "lm/vocabulary.hpp"

namespace saycan::lm {

// The bytes of one token. `byte_level`: the vocabulary is in GPT-2's byte alphabet, else
// it writes spaces as U+2581.
std::string token_piece(const Vocabulary& vocabulary, Token id, bool byte_level);

// Hugging Face's clean_up_tokenization_spaces: " ." -> ".", " 's" -> "'s", " ' " -> "'" ...
void clean_up_tokenization_spaces(std::string& text);

}  // namespace saycan::lm
