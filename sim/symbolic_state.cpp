#include "sim/symbolic_state.hpp"

namespace saycan::sim {

nlohmann::json SymbolicState::to_json() const {
  nlohmann::json j;
  j["robot_at"] = robot_at ? nlohmann::json(*robot_at) : nlohmann::json(nullptr);
  j["holding"] = holding ? nlohmann::json(*holding) : nlohmann::json(nullptr);
  for (const auto& [name, open] : drawers_open) j[name] = open ? "open" : "closed";
  j["objects"] = objects;
  return j;
}

}  // namespace saycan::sim
