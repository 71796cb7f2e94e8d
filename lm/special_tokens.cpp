#include "lm/special_tokens.hpp"

namespace saycan::lm {

namespace {

// isspace() in the C locale, whatever the process's locale is.
bool is_space(char c) { return c == ' ' || (c >= '\t' && c <= '\r'); }

// Cuts every occurrence of `special` out of `text`, left to right, into `out`.
void cut(std::string_view text, Token special, const Vocabulary& vocabulary, std::vector<Fragment>& out) {
  const std::string& needle = vocabulary.text(special);
  const std::uint32_t attributes = vocabulary.attributes(special);
  for (std::size_t at = text.find(needle); at != std::string_view::npos; at = text.find(needle)) {
    std::string_view left = text.substr(0, at);
    if (attributes & kAttrLeftStrip) {
      while (!left.empty() && is_space(left.back())) left.remove_suffix(1);
    }
    if (!left.empty()) out.push_back({left, std::nullopt});
    out.push_back({{}, special});
    text.remove_prefix(at + needle.size());
    if (attributes & kAttrRightStrip) {
      while (!text.empty() && is_space(text.front())) text.remove_prefix(1);
    }
  }
  if (!text.empty()) out.push_back({text, std::nullopt});
}

}  // namespace

std::vector<Fragment> split_special_tokens(std::string_view text, const Vocabulary& vocabulary, bool parse_special) {
  std::vector<Fragment> fragments;
  if (text.empty()) return fragments;
  fragments.push_back({text, std::nullopt});
  std::vector<Fragment> next;
  for (const Token special : vocabulary.special_tokens()) {
    if (!parse_special && (vocabulary.attributes(special) & (kAttrControl | kAttrUnknown))) continue;
    next.clear();
    for (const Fragment& f : fragments) {
      if (f.token) {
        next.push_back(f);
      } else {
        cut(f.text, special, vocabulary, next);
      }
    }
    fragments.swap(next);
  }
  return fragments;
}

}  // namespace saycan::lm
