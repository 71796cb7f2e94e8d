#include "sim/planner_factory.hpp"

#include "sim/error.hpp"

#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/sbl/SBL.h>

#include <functional>
#include <map>

namespace saycan::sim {
namespace {

using Maker = std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr&)>;

template <class P> Maker maker() {
  return [](const ompl::base::SpaceInformationPtr& si) { return std::make_shared<P>(si); };
}

const std::map<std::string, Maker>& makers() {
  namespace og = ompl::geometric;
  static const std::map<std::string, Maker> table = {
      {"RRTConnect", maker<og::RRTConnect>()},
      {"RRT", maker<og::RRT>()},
      {"RRTstar", maker<og::RRTstar>()},
      {"PRM", maker<og::PRM>()},
      {"PRMstar", maker<og::PRMstar>()},
      {"BITstar", maker<og::BITstar>()},
      {"KPIECE1", maker<og::KPIECE1>()},
      {"BKPIECE1", maker<og::BKPIECE1>()},
      {"LBKPIECE1", maker<og::LBKPIECE1>()},
      {"EST", maker<og::EST>()},
      {"SBL", maker<og::SBL>()},
  };
  return table;
}

}  // namespace

const std::vector<std::string>& planner_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& [name, m] : makers()) n.push_back(name);
    return n;
  }();
  return names;
}

void require_planner(const std::string& name) {
  if (makers().count(name)) return;
  std::string known;
  for (const auto& n : planner_names()) known += (known.empty() ? "" : ", ") + n;
  throw SimError("unknown planner '" + name + "' (known: " + known + ")");
}

ompl::base::PlannerPtr make_planner(const std::string& name, const ompl::base::SpaceInformationPtr& si) {
  require_planner(name);
  return makers().at(name)(si);
}

}  // namespace saycan::sim
