#include "sim/json_reader.hpp"

#include <cmath>
#include <fstream>

namespace saycan::sim {

nlohmann::json JsonReader::parse_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw SimError("'" + file.string() + "' cannot be opened");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {  // parse_error, and out_of_range for 1e999
    throw SimError("'" + file.string() + "' is not valid JSON: " + e.what());
  } catch (const std::exception& e) {  // a read error, e.g. the path is a folder
    throw SimError("'" + file.string() + "' cannot be read: " + e.what());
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
