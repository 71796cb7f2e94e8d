#include "dashboard/instruction_body.hpp"

#include <nlohmann/json.hpp>

#include <stdexcept>

namespace saycan::dashboard {
namespace {

constexpr std::size_t kMaxTextBytes = 1000;  // what the service accepts
constexpr std::size_t kMaxModeBytes = 64;

}  // namespace

InstructionBody parse_instruction_body(const std::string& body) {
  const auto j = nlohmann::json::parse(body, nullptr, false);
  if (j.is_discarded()) throw std::invalid_argument("the body is not JSON");
  if (!j.is_object()) throw std::invalid_argument("the body must be a JSON object {\"text\": ...}");
  InstructionBody out;
  for (const auto& [key, value] : j.items()) {
    if (key == "text") {
      if (!value.is_string()) throw std::invalid_argument("\"text\" must be a string");
      out.text = value.get<std::string>();
    } else if (key == "mode") {
      if (!value.is_string() || value.get_ref<const std::string&>().size() > kMaxModeBytes) {
        throw std::invalid_argument("\"mode\" must be a string of at most 64 bytes");
      }
      out.mode = value.get<std::string>();
    } else if (key == "step_limit") {
      if (!value.is_number_integer() || value.get<long long>() < 1 || value.get<long long>() > 100) {
        throw std::invalid_argument("\"step_limit\" must be a whole number from 1 to 100");
      }
      out.step_limit = value.get<int>();
    } else {
      throw std::invalid_argument("unknown key \"" + key.substr(0, 64) + "\" (known: text, mode, step_limit)");
    }
  }
  if (!j.contains("text")) throw std::invalid_argument("\"text\" is missing");
  if (out.text.empty()) throw std::invalid_argument("\"text\" is empty");
  if (out.text.size() > kMaxTextBytes) {
    throw std::invalid_argument("\"text\" is " + std::to_string(out.text.size()) +
                                " bytes, over the 1000 a service accepts");
  }
  return out;
}

}  // namespace saycan::dashboard
