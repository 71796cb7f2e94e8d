#include "lm/pre_tokenizer.hpp"

#include <array>
#include <cstddef>
#include <utility>

#include "lm/unicode_data.hpp"
#include "lm/utf8.hpp"

namespace saycan::lm {

namespace {

struct NamedPreset {
  std::string_view name;
  BpePreset preset;
};

// The names llama.cpp maps onto these pre-tokenizers, with the flags it sets for each.
constexpr std::array kPresets{
    NamedPreset{"default", {PreTokenizer::bpe_default}},
    NamedPreset{"gpt-2", {PreTokenizer::gpt2}},
    NamedPreset{"phi-2", {PreTokenizer::gpt2}},
    NamedPreset{"mpt", {PreTokenizer::gpt2}},
    NamedPreset{"olmo", {PreTokenizer::gpt2}},
    NamedPreset{"llama-bpe", {PreTokenizer::llama3, true, true}},
    NamedPreset{"llama3", {PreTokenizer::llama3, true, true}},
    NamedPreset{"llama-v3", {PreTokenizer::llama3, true, true}},
    NamedPreset{"qwen2", {PreTokenizer::qwen2, false, false, false}},
    NamedPreset{"deepseek-r1-qwen", {PreTokenizer::qwen2, false, false, false}},
    NamedPreset{"smollm", {PreTokenizer::starcoder, false, false, false}},
    NamedPreset{"starcoder", {PreTokenizer::starcoder}},
    NamedPreset{"refact", {PreTokenizer::starcoder}},
    NamedPreset{"command-r", {PreTokenizer::starcoder, false, false, false}},
};

constexpr char32_t kNone = 0xFFFFFFFF;  // what a scanner sees past the end of its piece

// The text being split: its codepoints and their flags, and the split so far as piece
// lengths in codepoints. Every pass refines each piece on its own, as llama.cpp's
// unicode_regex_split applies one regex after another: a match never crosses a piece.
struct Splitting {
  std::vector<char32_t> cpts;
  std::vector<CodepointFlags> flags;
  std::vector<std::size_t> pieces;
};

// One piece, [begin, end) of the text, as a scanner sees it, and the pieces it cuts it into.
class Scan {
 public:
  Scan(const Splitting& text, std::size_t begin, std::size_t end, std::vector<std::size_t>& out)
      : text_(text), end_(end), cut_(begin), out_(out) {}

  std::size_t end() const { return end_; }
  char32_t cpt(std::size_t at) const { return at < end_ ? text_.cpts[at] : kNone; }
  CodepointFlags flags(std::size_t at) const { return at < end_ ? text_.flags[at] : CodepointFlags{}; }
  // Ends the current piece at `at` (nothing if it would be empty).
  void cut(std::size_t at) {
    if (at > cut_) out_.push_back(at - cut_);
    cut_ = at;
  }

 private:
  const Splitting& text_;
  std::size_t end_;
  std::size_t cut_;
  std::vector<std::size_t>& out_;
};

char32_t ascii_lower(char32_t c) { return c >= 'A' && c <= 'Z' ? c + ('a' - 'A') : c; }

// 's|'t|'re|'ve|'m|'ll|'d at `pos`: the length matched, or 0. Only ASCII letters lower-case
// to these letters (U+0130 and U+212A lower-case to i and k), so case folding is ASCII's.
std::size_t contraction(const Scan& s, std::size_t pos, bool any_case) {
  if (s.cpt(pos) != '\'' || pos + 1 >= s.end()) return 0;
  const auto at = [&](std::size_t i) { return any_case ? ascii_lower(s.cpt(i)) : s.cpt(i); };
  const char32_t next = at(pos + 1);
  if (next == 's' || next == 't' || next == 'm' || next == 'd') return 2;
  if (pos + 2 >= s.end()) return 0;
  const char32_t after = at(pos + 2);
  if ((next == 'r' && after == 'e') || (next == 'v' && after == 'e') || (next == 'l' && after == 'l')) return 3;
  return 0;
}

bool word_like(CodepointFlags f) { return f.whitespace() || f.letter() || f.number(); }

// \s+(?!\S)|\s+ at `pos`, where a run of `n` whitespace codepoints starts: a run followed
// by more text leaves its last space to the next word.
std::size_t whitespace_run_end(const Scan& s, std::size_t pos, std::size_t n) {
  return n > 1 && s.cpt(pos + n) != kNone ? pos + n - 1 : pos + n;
}

// 's|'t|'re|'ve|'m|'ll|'d| ?\p{L}+| ?\p{N}+| ?[^\s\p{L}\p{N}]+|\s+(?!\S)|\s+
void scan_gpt2(Scan& s, std::size_t pos) {
  while (pos < s.end()) {
    const char32_t c = s.cpt(pos);
    if (const std::size_t n = contraction(s, pos, false)) {
      s.cut(pos += n);
      continue;
    }
    // What follows an optional leading space decides the class of the word.
    CodepointFlags f = c == ' ' ? s.flags(pos + 1) : s.flags(pos);
    if (f.letter() || f.number() || (!word_like(f) && f.any())) {
      const bool letters = f.letter();
      const bool numbers = f.number();
      pos += c == ' ';
      while (letters ? f.letter() : numbers ? f.number() : (!word_like(f) && f.any())) f = s.flags(++pos);
      s.cut(pos);
      continue;
    }
    std::size_t n = 0;
    while (s.flags(pos + n).whitespace()) ++n;
    if (n > 0) {
      s.cut(pos = whitespace_run_end(s, pos, n));
      continue;
    }
    s.cut(++pos);
  }
}

// (?i:'s|'t|'re|'ve|'m|'ll|'d)|[^\r\n\p{L}\p{N}]?\p{L}+|\p{N}{1,max_digits}|
//  ?[^\s\p{L}\p{N}]+[\r\n]*|\s*[\r\n]+|\s+(?!\S)|\s+
void scan_llama3(Scan& s, std::size_t pos, std::size_t max_digits) {
  const auto newline = [](char32_t c) { return c == '\r' || c == '\n'; };
  while (pos < s.end()) {
    const char32_t c = s.cpt(pos);
    const CodepointFlags f = s.flags(pos);
    if (const std::size_t n = contraction(s, pos, true)) {
      s.cut(pos += n);
      continue;
    }
    if (!newline(c) && !f.number() && (f.letter() || s.flags(pos + 1).letter())) {
      ++pos;
      while (s.flags(pos).letter()) ++pos;
      s.cut(pos);
      continue;
    }
    if (f.number()) {
      std::size_t group = 0;
      while (s.flags(pos).number()) {
        ++pos;
        if (++group == max_digits) {
          s.cut(pos);
          group = 0;
        }
      }
      s.cut(pos);
      continue;
    }
    CodepointFlags f2 = c == ' ' ? s.flags(pos + 1) : f;
    if (!word_like(f2) && f.any()) {
      pos += c == ' ';
      while (!word_like(f2) && f2.any()) f2 = s.flags(++pos);
      while (newline(s.cpt(pos))) ++pos;
      s.cut(pos);
      continue;
    }
    std::size_t n = 0;
    std::size_t after_last_newline = 0;
    for (; s.flags(pos + n).whitespace(); ++n) {
      if (newline(s.cpt(pos + n))) after_last_newline = pos + n + 1;
    }
    if (after_last_newline > 0) {
      s.cut(pos = after_last_newline);
      continue;
    }
    if (n > 0) {
      s.cut(pos = whitespace_run_end(s, pos, n));
      continue;
    }
    s.cut(++pos);
  }
}

// A regex of the form [class]+ or class{n} (match_at gives the length matched at a position,
// 0 for none): every leftmost match is a piece of its own, and so is the text between.
template <class MatchAt> void scan_matches(Scan& s, std::size_t pos, MatchAt match_at) {
  while (pos < s.end()) {
    if (const std::size_t n = match_at(s, pos)) {
      s.cut(pos);
      s.cut(pos += n);
    } else {
      ++pos;
    }
  }
  s.cut(s.end());
}

template <class Predicate> auto run_of(Predicate in_class) {
  return [in_class](const Scan& s, std::size_t pos) {
    std::size_t n = 0;
    while (pos + n < s.end() && in_class(s.cpt(pos + n), s.flags(pos + n))) ++n;
    return n;
  };
}

bool is_digit(char32_t c) { return c >= '0' && c <= '9'; }

// [\p{P}\$\+<=>\^~\|]+
const auto kPunctuationRun = run_of([](char32_t c, CodepointFlags f) {
  return f.punctuation() || c == '$' || c == '+' || c == '<' || c == '=' || c == '>' || c == '^' || c == '~' ||
         c == '|';
});
// \p{N}+
const auto kNumberRun = run_of([](char32_t, CodepointFlags f) { return f.number(); });
// \p{N}
std::size_t one_number(const Scan& s, std::size_t pos) { return s.flags(pos).number() ? 1 : 0; }
// [0-9][0-9][0-9]
std::size_t three_digits(const Scan& s, std::size_t pos) {
  return is_digit(s.cpt(pos)) && is_digit(s.cpt(pos + 1)) && is_digit(s.cpt(pos + 2)) ? 3 : 0;
}

template <class Scanner> void refine(Splitting& text, Scanner scanner) {
  std::vector<std::size_t> pieces;
  pieces.reserve(text.pieces.size());
  std::size_t begin = 0;
  for (const std::size_t length : text.pieces) {
    Scan scan(text, begin, begin + length, pieces);
    scanner(scan, begin);
    begin += length;
  }
  text.pieces = std::move(pieces);
}

}  // namespace

std::optional<BpePreset> bpe_preset(std::string_view name) {
  if (name.empty()) name = "default";  // what llama.cpp assumes (with a warning) for old files
  for (const auto& p : kPresets) {
    if (p.name == name) return p.preset;
  }
  return std::nullopt;
}

std::string bpe_preset_names() {
  std::string names;
  for (const auto& p : kPresets) {
    if (!names.empty()) names += ", ";
    names += p.name;
  }
  return names;
}

std::vector<std::string> pre_tokenize(std::string_view text, PreTokenizer kind) {
  Splitting s;
  s.cpts = decode_utf8(text);
  s.flags.reserve(s.cpts.size());
  for (const char32_t c : s.cpts) s.flags.push_back(codepoint_flags(c));
  s.pieces = {s.cpts.size()};

  const auto gpt2 = [](Scan& scan, std::size_t pos) { scan_gpt2(scan, pos); };
  const auto matches = [](auto match_at) {
    return [match_at](Scan& scan, std::size_t pos) { scan_matches(scan, pos, match_at); };
  };
  switch (kind) {
    case PreTokenizer::bpe_default:
      refine(s, matches(kPunctuationRun));
      refine(s, gpt2);
      refine(s, matches(kNumberRun));
      refine(s, matches(three_digits));
      break;
    case PreTokenizer::gpt2: refine(s, gpt2); break;
    case PreTokenizer::llama3: refine(s, [](Scan& scan, std::size_t pos) { scan_llama3(scan, pos, 3); }); break;
    case PreTokenizer::qwen2: refine(s, [](Scan& scan, std::size_t pos) { scan_llama3(scan, pos, 1); }); break;
    case PreTokenizer::starcoder:
      refine(s, matches(one_number));
      refine(s, gpt2);
      break;
  }

  std::vector<std::string> words;
  words.reserve(s.pieces.size());
  std::size_t at = 0;
  for (const std::size_t length : s.pieces) {
    std::string& word = words.emplace_back();
    for (const std::size_t end = at + length; at < end; ++at) append_utf8(word, s.cpts[at]);
  }
  return words;
}

}  // namespace saycan::lm
