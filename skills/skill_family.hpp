// The families of the built-in skills, as their goals name them (GoalDescriptor::family): what
// the planner, the oracle, the value function's features and the evaluation tell skills apart by.
#pragma once

namespace saycan::skills::family {

inline constexpr char kFind[] = "find";
inline constexpr char kGoTo[] = "go to";
inline constexpr char kPick[] = "pick";
inline constexpr char kPutDown[] = "put down";
inline constexpr char kOpenDrawer[] = "open drawer";
inline constexpr char kCloseDrawer[] = "close drawer";
inline constexpr char kDone[] = "done";

}  // namespace saycan::skills::family
