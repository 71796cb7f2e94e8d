// Strict reading of the JSON files of robots and scenes: every key is known, every value has
// the expected type and range, and an error names the file and the path of the entry, e.g.
// "kitchen.json: objects[3].size: expected 3 numbers".
#pragma once

#include "sim/error.hpp"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

namespace saycan::sim {

// Arrays and objects nested deeper than this are refused in every JSON file saycan reads: no
// file of its formats needs a tenth of it, and a limit keeps what walks the document (the
// manifest's line tracking, the success predicates) from going as deep as a hostile file.
inline constexpr int kMaxJsonDepth = 64;

// Why a text is not JSON, for a reader that names its file (and, from `byte`, the line)
// itself: nlohmann's message without its "[json.exception.parse_error.101] parse error at line
// L, column C: " prefix ("syntax error while parsing value - unexpected end of input; ...",
// "number overflow parsing '1e999'"), or the depth limit's.
class NotJsonError : public SimError {
 public:
  NotJsonError(const std::string& why, std::optional<std::size_t> byte) : SimError(why), byte(byte) {}
  // Where a syntax error is, counted from 1 as nlohmann counts; none for a number past a
  // double or nesting past the limit, which have no one place.
  std::optional<std::size_t> byte;
};

// nlohmann::json::parse, refusing nesting deeper than kMaxJsonDepth; every way the text can
// fail to be JSON is one NotJsonError, so that a reader has one thing to catch.
nlohmann::json parse_json(std::string_view text);
// The same, or none for text that is not JSON or nests too deeply.
std::optional<nlohmann::json> try_parse_json(std::string_view text);

class JsonReader {
 public:
  JsonReader(const nlohmann::json& value, std::string file, std::string path = "")
      : value_(value), file_(std::move(file)), path_(std::move(path)) {}

  // Parses a regular file of at most `max_bytes` (regular_file.hpp); throws SimError naming it
  // and `what` ("a scene file") when it cannot be read, is too big or is not JSON.
  static nlohmann::json parse_file(const std::filesystem::path& file, std::uint64_t max_bytes, std::string_view what);

  const nlohmann::json& value() const { return value_; }
  // "kitchen.json: objects[3].size", or the file alone at the root.
  std::string path() const { return path_.empty() ? file_ : file_ + ": " + path_; }
  [[noreturn]] void fail(const std::string& what) const;

  void require_object(std::initializer_list<std::string_view> allowed_keys) const;
  bool has(std::string_view key) const { return value_.is_object() && value_.contains(key); }
  JsonReader at(std::string_view key) const;  // a required member
  JsonReader at(std::size_t index) const;     // an element of an array
  std::size_t size() const;                   // of an array; fails on anything else

  std::string string() const;
  double number() const;
  double positive() const;
  Eigen::VectorXd numbers(int count = -1) const;  // -1: any length

 private:
  const nlohmann::json& value_;
  std::string file_;
  std::string path_;
};

}  // namespace saycan::sim
