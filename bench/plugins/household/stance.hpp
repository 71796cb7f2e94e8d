// What a household skill needs before it moves, in the words its failure gives a person:
// where the robot must stand and what the gripper must hold.
#pragma once

#include "sim/kitchen.hpp"

#include <optional>
#include <string>

namespace saycan::household {

// "the robot must be at the user (it is at the table)"; nothing when it is there.
std::optional<std::string> not_at(sim::Kitchen& kitchen, const std::string& location);

// "the gripper must hold the orange (it holds the apple)"; nothing when it holds it.
std::optional<std::string> not_holding(const sim::Kitchen& kitchen, const std::string& object);

// "the gripper is empty" or "it holds the apple", for a reason's parenthesis.
std::string what_is_held(const sim::Kitchen& kitchen);

}  // namespace saycan::household
