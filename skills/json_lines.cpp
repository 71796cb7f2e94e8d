#include "skills/json_lines.hpp"

#include <algorithm>
#include <sstream>
#include <vector>

namespace saycan::skills {
namespace {

using json = nlohmann::json;

// Follows the parse event by event, naming each value by its JSON pointer. The parser reads
// the text through a streambuf, so the streambuf's position at an event is just past the
// value's first token: past a string's closing quote, an object's '{', a number's one
// character of look-ahead.
class LineRecorder : public json::json_sax_t {
 public:
  LineRecorder(std::string_view text, std::streambuf& source, std::map<std::string, int>& lines)
      : source_(source), lines_(lines) {
    for (std::size_t i = text.find('\n'); i != std::string_view::npos; i = text.find('\n', i + 1))
      newlines_.push_back(i);
  }

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return open(false); }
  bool start_array(std::size_t) override { return open(true); }
  bool key(string_t& name) override {
    frames_.back().key = name;
    return true;
  }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override { return false; }

 private:
  struct Frame {
    bool array = false;
    std::size_t next_index = 0;
    std::string key;
  };

  json::json_pointer slot() {
    if (frames_.empty()) return here_;
    Frame& f = frames_.back();
    return f.array ? here_ / f.next_index++ : here_ / f.key;
  }

  bool value() {
    lines_[slot().to_string()] = current_line();
    return true;
  }

  bool open(bool array) {
    json::json_pointer at = slot();
    lines_[at.to_string()] = current_line();
    here_ = std::move(at);
    frames_.push_back({array, 0, ""});
    return true;
  }

  bool close() {
    frames_.pop_back();
    if (!here_.empty()) here_.pop_back();
    return true;
  }

  int current_line() {
    const auto read = static_cast<std::size_t>(source_.pubseekoff(0, std::ios::cur, std::ios::in));
    // The last character read may be a number's look-ahead, already on the next line.
    const std::size_t offset = read == 0 ? 0 : read - 1;
    // Counting the newlines before it afresh at every value made a long manifest quadratic.
    return 1 + static_cast<int>(std::lower_bound(newlines_.begin(), newlines_.end(), offset) - newlines_.begin());
  }

  std::vector<std::size_t> newlines_;  // their offsets, in order
  std::streambuf& source_;
  std::map<std::string, int>& lines_;
  json::json_pointer here_;
  std::vector<Frame> frames_;
};

}  // namespace

JsonLines::JsonLines(const std::string& text) {
  std::istringstream in(text);
  LineRecorder recorder(text, *in.rdbuf(), lines_);
  json::sax_parse(in, &recorder);
}

int JsonLines::line(const json::json_pointer& where) const {
  const auto it = lines_.find(where.to_string());
  return it == lines_.end() ? 1 : it->second;
}

int JsonLines::line_at(std::string_view text, std::size_t offset) {
  const auto end = text.begin() + static_cast<long>(std::min(offset, text.size()));
  return 1 + static_cast<int>(std::count(text.begin(), end, '\n'));
}

}  // namespace saycan::skills
