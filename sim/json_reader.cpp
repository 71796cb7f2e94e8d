#include "sim/json_reader.hpp"

#include "sim/regular_file.hpp"

#include <algorithm>
#include <cmath>

namespace saycan::sim {

namespace {

std::string complaint(const nlohmann::json::exception& e) {
  std::string why = e.what();
  if (why.starts_with("[json.exception.")) {
    if (const auto end = why.find("] "); end != std::string::npos) why.erase(0, end + 2);
  }
  // "parse error at line L, column C: ", "parse error at byte B: " or "parse error: ".
  if (why.starts_with("parse error")) {
    if (const auto colon = why.find(": "); colon != std::string::npos) why.erase(0, colon + 2);
  }
  return why;
}

}  // namespace

nlohmann::json parse_json(std::string_view text) {
  // A scan of its own, before the parser: nlohmann's callback for the depth makes its
  // end_object walk the enclosing container, which is quadratic in an array of objects (a
  // scene of 20,000 objects took seconds). Brackets inside strings are no nesting; what is
  // not JSON is left to the parser to refuse.
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) {
        throw NotJsonError(
            "arrays and objects nested more than " + std::to_string(kMaxJsonDepth) + " deep (the limit for JSON)",
            std::nullopt);
      }
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw NotJsonError(complaint(e), std::max<std::size_t>(e.byte, 1));
  } catch (const nlohmann::json::exception& e) {  // out_of_range for 1e999
    throw NotJsonError(complaint(e), std::nullopt);
  }
}

std::optional<nlohmann::json> try_parse_json(std::string_view text) {
  try {
    return parse_json(text);
  } catch (const NotJsonError&) {
    return std::nullopt;
  }
}

nlohmann::json JsonReader::parse_file(const std::filesystem::path& file, std::uint64_t max_bytes,
                                      std::string_view what) {
  const std::string text = read_regular_file(file, max_bytes, what);
  try {
    return parse_json(text);
  } catch (const NotJsonError& e) {
    throw SimError("'" + file.string() + "' is not valid JSON: " + e.what() +
                   (e.byte ? " (at byte " + std::to_string(*e.byte) + ")" : ""));
  }
}

void JsonReader::fail(const std::string& what) const { throw SimError(path() + ": " + what); }

void JsonReader::require_object(std::initializer_list<std::string_view> allowed_keys) const {
  if (!value_.is_object()) fail("expected an object");
  for (const auto& [key, v] : value_.items()) {
    bool known = false;
    for (auto allowed : allowed_keys) known = known || key == allowed;
    if (!known) {
      std::string list;
      for (auto allowed : allowed_keys) list += (list.empty() ? "" : ", ") + std::string(allowed);
      fail("unknown key '" + key + "' (known: " + list + ")");
    }
  }
}

JsonReader JsonReader::at(std::string_view key) const {
  if (!value_.is_object()) fail("expected an object");
  auto it = value_.find(key);
  if (it == value_.end()) fail("missing key '" + std::string(key) + "'");
  return JsonReader(*it, file_, path_.empty() ? std::string(key) : path_ + "." + std::string(key));
}

JsonReader JsonReader::at(std::size_t index) const {
  if (!value_.is_array() || index >= value_.size()) fail("no element " + std::to_string(index));
  return JsonReader(value_[index], file_, path_ + "[" + std::to_string(index) + "]");
}

std::size_t JsonReader::size() const {
  if (!value_.is_array()) fail("expected an array");
  return value_.size();
}

std::string JsonReader::string() const {
  if (!value_.is_string()) fail("expected a string");
  return value_.get<std::string>();
}

double JsonReader::number() const {
  if (!value_.is_number()) fail("expected a number");
  const double v = value_.get<double>();
  if (!std::isfinite(v)) fail("expected a finite number");
  return v;
}

double JsonReader::positive() const {
  const double v = number();
  if (!(v > 0.0)) fail("expected a positive number, got " + std::to_string(v));
  return v;
}

Eigen::VectorXd JsonReader::numbers(int count) const {
  if (!value_.is_array() || (count >= 0 && static_cast<int>(value_.size()) != count)) {
    fail(count >= 0 ? "expected " + std::to_string(count) + " numbers" : "expected an array of numbers");
  }
  Eigen::VectorXd out(value_.size());
  for (std::size_t i = 0; i < value_.size(); ++i) out[static_cast<Eigen::Index>(i)] = at(i).number();
  return out;
}

}  // namespace saycan::sim
