// OMPL geometric planners by name, so a command line or a config can choose one.
#pragma once

#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>

#include <string>
#include <vector>

namespace saycan::sim {

// Throws SimError listing the known names when `name` is not one of them.
ompl::base::PlannerPtr make_planner(const std::string& name, const ompl::base::SpaceInformationPtr& si);
const std::vector<std::string>& planner_names();
// Throws the same error as make_planner for an unknown name, before any work is done.
void require_planner(const std::string& name);

}  // namespace saycan::sim
