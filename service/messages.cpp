#include "service/messages.hpp"

#include <array>
#include <utility>

namespace saycan::service {
namespace {

constexpr std::array<std::pair<RequestState, const char*>, 6> kStateNames = {{
    {RequestState::accepted, "ACCEPTED"},
    {RequestState::running, "RUNNING"},
    {RequestState::succeeded, "SUCCEEDED"},
    {RequestState::failed, "FAILED"},
    {RequestState::rejected, "REJECTED"},
    {RequestState::canceled, "CANCELED"},
}};

}  // namespace

std::string state_name(RequestState state) {
  for (const auto& [s, name] : kStateNames) {
    if (s == state) return name;
  }
  return "UNKNOWN";
}

std::optional<RequestState> parse_state(std::string_view name) {
  for (const auto& [s, n] : kStateNames) {
    if (name == n) return s;
  }
  return std::nullopt;
}

bool is_final(RequestState state) { return state != RequestState::accepted && state != RequestState::running; }

std::string status_text(const Status& status) {
  return state_name(status.state) + (status.message.empty() ? "" : ": " + status.message);
}

}  // namespace saycan::service
