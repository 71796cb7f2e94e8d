#pragma once
// Before a text is tokenized, the special tokens written in it are cut out, longest first,
// so that "<|im_start|>user" is one token and then the word; the pieces between are
// tokenized on their own. User-defined tokens are always cut out; control and unknown
// tokens ("<s>", "<|endoftext|>") only when the caller parses special tokens.
#include <optional>
#include <string_view>
#include <vector>

#include "lm/vocabulary.hpp"

namespace saycan::lm {

// A piece of plain text (a view into the text that was split), or a special token.
struct Fragment {
  std::string_view text;
  std::optional<Token> token;
};

std::vector<Fragment> split_special_tokens(std::string_view text, const Vocabulary& vocabulary, bool parse_special);

}  // namespace saycan::lm
