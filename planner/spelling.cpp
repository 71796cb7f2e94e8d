#include "planner/spelling.hpp"

#include "lm/utf8.hpp"

#include <algorithm>

namespace saycan::planner {
namespace {

constexpr std::size_t kShortest = 4;      // shorter words are left alone: "cam" may well be meant
constexpr std::size_t kTwoEditsFrom = 7;  // "engery" -> "energy" is two edits, too many for short words
constexpr std::size_t kLongest = 40;      // longer runs of letters are no word worth mending

bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }

// The word a token holds whole, lower case: "▁apple" and "Ġapple" hold "apple"; a piece that
// only ends or continues a word ("ing") holds none.
std::string whole_word(std::string_view token) {
  for (std::string_view prefix : {std::string_view("\xE2\x96\x81"), std::string_view("\xC4\xA0")}) {
    if (token.size() > prefix.size() + 1 && token.substr(0, prefix.size()) == prefix) {
      const auto word = token.substr(prefix.size());
      if (std::all_of(word.begin(), word.end(), is_letter)) return lm::ascii_lower_case(word);
    }
  }
  return {};
}

void add_by_length(std::vector<std::vector<std::string>>& buckets, std::string word) {
  const std::size_t length = word.size();
  if (buckets.size() <= length) buckets.resize(length + 1);
  buckets[length].push_back(std::move(word));
}

}  // namespace

int edit_distance(std::string_view a, std::string_view b, int limit) {
  const int n = static_cast<int>(a.size()), m = static_cast<int>(b.size());
  if (std::abs(n - m) > limit) return limit + 1;
  // Three rows of the optimal-string-alignment table: the one before last for swaps.
  std::vector<int> before(static_cast<std::size_t>(m) + 1), last(before.size()), row(before.size());
  for (int j = 0; j <= m; ++j) last[static_cast<std::size_t>(j)] = j;
  for (int i = 1; i <= n; ++i) {
    row[0] = i;
    int smallest = i;
    for (int j = 1; j <= m; ++j) {
      const auto J = static_cast<std::size_t>(j);
      const int cost = a[static_cast<std::size_t>(i - 1)] == b[J - 1] ? 0 : 1;
      int d = std::min({last[J] + 1, row[J - 1] + 1, last[J - 1] + cost});
      if (i > 1 && j > 1 && a[static_cast<std::size_t>(i - 1)] == b[J - 2] &&
          a[static_cast<std::size_t>(i - 2)] == b[J - 1]) {
        d = std::min(d, before[J - 2] + 1);
      }
      row[J] = d;
      smallest = std::min(smallest, d);
    }
    if (smallest > limit) return limit + 1;
    std::swap(before, last);
    std::swap(last, row);
  }
  return std::min(last[static_cast<std::size_t>(m)], limit + 1);
}

std::string corrections_text(std::span<const Correction> corrections) {
  std::string out;
  for (const auto& c : corrections) out += (out.empty() ? "" : ", ") + c.typed + " -> " + c.read;
  return out;
}

std::string read_as_text(std::string_view read, std::span<const Correction> corrections) {
  if (corrections.empty()) return {};
  return "read as \"" + std::string(read) + "\" (" + corrections_text(corrections) + ")";
}

SpellingCorrector::SpellingCorrector(const lm::Vocabulary& vocabulary, std::span<const std::string> kitchen_texts) {
  std::unordered_set<std::string> kitchen;
  for (const auto& text : kitchen_texts) {
    for (std::size_t i = 0; i < text.size();) {
      if (!is_letter(text[i])) {
        ++i;
        continue;
      }
      std::size_t j = i;
      while (j < text.size() && is_letter(text[j])) ++j;
      kitchen.insert(lm::ascii_lower_case(std::string_view(text).substr(i, j - i)));
      i = j;
    }
  }
  for (const auto& word : kitchen) {
    known_.insert(word);
    if (word.size() >= kShortest - 1) add_by_length(kitchen_, word);
  }
  // A fixed order of equally near words, whatever order the hash set gave.
  for (auto& bucket : kitchen_) std::sort(bucket.begin(), bucket.end());
  for (lm::Token id = 0; static_cast<std::size_t>(id) < vocabulary.size(); ++id) {
    if (auto word = whole_word(vocabulary.text(id)); !word.empty()) known_.insert(std::move(word));
  }
}

std::string SpellingCorrector::read_as(std::string_view typed) const {
  if (typed.size() < kShortest || typed.size() > kLongest || known_.count(std::string(typed))) return {};
  const int limit = typed.size() >= kTwoEditsFrom ? 2 : 1;
  // The nearest of the kitchen's words, unless two are equally near.
  int best = limit + 1;
  std::string chosen;
  bool tied = false;
  const std::size_t lo = typed.size() - static_cast<std::size_t>(limit),
                    hi = typed.size() + static_cast<std::size_t>(limit);
  for (std::size_t length = lo; length <= hi && length < kitchen_.size(); ++length) {
    for (const auto& word : kitchen_[length]) {
      const int d = edit_distance(typed, word, best);
      if (d < best) {
        best = d;
        chosen = word;
        tied = false;
      } else if (d == best && d <= limit) {
        tied = true;
      }
    }
  }
  return tied ? std::string() : chosen;
}

std::string SpellingCorrector::correct(std::string_view text, std::vector<Correction>* corrections) const {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    if (!is_letter(text[i])) {
      out += text[i++];
      continue;
    }
    std::size_t j = i;
    while (j < text.size() && is_letter(text[j])) ++j;
    const auto typed = lm::ascii_lower_case(text.substr(i, j - i));
    // A word run into bytes past ASCII ("café") is not an English word to mend.
    const bool whole = j == text.size() || static_cast<unsigned char>(text[j]) < 0x80;
    const bool starts = i == 0 || static_cast<unsigned char>(text[i - 1]) < 0x80;
    const std::string read = whole && starts ? read_as(typed) : std::string();
    if (read.empty()) {
      out += typed;
    } else {
      out += read;
      if (corrections != nullptr) corrections->push_back({typed, read});
    }
    i = j;
  }
  return out;
}

}  // namespace saycan::planner
