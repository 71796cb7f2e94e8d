#include "sim/ompl_solver.hpp"

#include "sim/planner_factory.hpp"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>
#include <deque>
#include <mutex>
#include <sstream>

namespace saycan::sim {
namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace {

// AddressSanitizer makes every state check about ten times dearer: there the planners get ten
// times the wall-clock time asked, so that the build that looks for memory errors plans what
// the release build plans, on a loaded machine too.
#if defined(__SANITIZE_ADDRESS__)
constexpr double kInstrumentedSlowdown = 10.0;
#else
constexpr double kInstrumentedSlowdown = 1.0;
#endif

// Checks a motion at the resolution `segments` asks for, midpoints first: a collision in the
// middle of a long step is found after a few checks instead of after half of them.
class DenseMotionValidator : public ob::MotionValidator {
 public:
  DenseMotionValidator(const ob::SpaceInformationPtr& si,
                       std::function<int(const ob::State*, const ob::State*)> segments)
      : ob::MotionValidator(si), segments_(std::move(segments)) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    if (!si_->isValid(s2)) return reject();
    const int n = segments_(s1, s2);
    if (n > 1) {
      ob::State* probe = si_->allocState();
      std::deque<std::pair<int, int>> ranges{{0, n}};
      bool ok = true;
      while (ok && !ranges.empty()) {
        auto [lo, hi] = ranges.front();
        ranges.pop_front();
        if (hi - lo < 2) continue;
        const int mid = (lo + hi) / 2;
        si_->getStateSpace()->interpolate(s1, s2, static_cast<double>(mid) / n, probe);
        ok = si_->isValid(probe);
        ranges.emplace_back(lo, mid);
        ranges.emplace_back(mid, hi);
      }
      si_->freeState(probe);
      if (!ok) return reject();
    }
    ++valid_;
    return true;
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const override {
    const int n = segments_(s1, s2);
    ob::State* probe = si_->allocState();
    for (int i = 1; i <= n; ++i) {
      const double t = static_cast<double>(i) / n;
      si_->getStateSpace()->interpolate(s1, s2, t, probe);
      if (!si_->isValid(probe)) {
        last_valid.second = static_cast<double>(i - 1) / n;
        if (last_valid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, last_valid.second, last_valid.first);
        si_->freeState(probe);
        return reject();
      }
    }
    si_->freeState(probe);
    ++valid_;
    return true;
  }

 private:
  bool reject() const {
    ++invalid_;
    return false;
  }
  std::function<int(const ob::State*, const ob::State*)> segments_;
};

// Samplers handed out in the order they were made under the seeding lock, so that a query's
// random numbers depend on its seed alone, not on what other threads were doing.
struct SamplerPool {
  std::deque<ob::StateSamplerPtr> samplers;
  std::mutex mutex;
};

std::mutex& seeding_mutex() {
  static std::mutex m;
  return m;
}

// -1 when the first waypoint is valid and every step to the next passes the dense check.
int first_invalid_segment(const ob::SpaceInformation& si, const std::vector<std::vector<double>>& path) {
  ob::ScopedState<> a(si.getStateSpace()), b(si.getStateSpace());
  for (std::size_t i = 0; i < path.size(); ++i) {
    b = path[i];
    const bool ok = i == 0 ? si.isValid(b.get()) : si.checkMotion(a.get(), b.get());
    if (!ok) return static_cast<int>(i);
    a = b;
  }
  return -1;
}

ob::SpaceInformationPtr checked_space(const OmplProblem& problem, int& checks) {
  auto si = std::make_shared<ob::SpaceInformation>(problem.space);
  si->setStateValidityChecker([&problem, &checks](const ob::State* s) {
    ++checks;
    return problem.valid(s);
  });
  si->setMotionValidator(std::make_shared<DenseMotionValidator>(si, problem.segments));
  return si;
}

// check_path_dense, counting its checks into `checks`.
int counted_path_check(const OmplProblem& problem, const std::vector<std::vector<double>>& path, int& checks) {
  auto si = checked_space(problem, checks);
  si->setup();
  return first_invalid_segment(*si, path);
}

}  // namespace

int check_path_dense(const OmplProblem& problem, const std::vector<std::vector<double>>& path) {
  int checks = 0;
  return counted_path_check(problem, path, checks);
}

Plan<std::vector<double>> solve_ompl(const OmplProblem& problem, const std::vector<double>& start,
                                     const std::vector<std::vector<double>>& goals, const MotionOptions& options,
                                     const OmplProblem* final_check) {
  using Clock = std::chrono::steady_clock;
  const auto began = Clock::now();
  Plan<std::vector<double>> plan;
  int checks = 0;

  auto si = checked_space(problem, checks);

  ob::PlannerPtr planner;
  std::unique_ptr<og::PathSimplifier> simplifier;
  auto pool = std::make_shared<SamplerPool>();
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  {
    // OMPL seeds every RNG from one process-wide generator at construction, the planner's
    // nearest-neighbour structures' included, which its setup() makes. Reseeding it and making
    // every RNG this query will use while holding the lock makes the query repeatable, however
    // many threads plan at once.
    std::lock_guard lock(seeding_mutex());
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);  // failures are reported as results
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(options.seed % 1000000000ULL) + 1U);
    si->setup();
    for (int i = 0; i < 4; ++i) pool->samplers.push_back(problem.space->allocDefaultStateSampler());
    planner = make_planner(options.planner, si);
    simplifier = std::make_unique<og::PathSimplifier>(si);
    problem.space->setStateSamplerAllocator([pool](const ob::StateSpace* space) {
      std::lock_guard lock(pool->mutex);
      if (pool->samplers.empty()) return space->allocDefaultStateSampler();
      auto s = pool->samplers.front();
      pool->samplers.pop_front();
      return s;
    });

    ob::ScopedState<> start_state(problem.space);
    start_state = start;
    pdef->addStartState(start_state);
    auto goal = std::make_shared<ob::GoalStates>(si);
    for (const auto& g : goals) {
      ob::ScopedState<> s(problem.space);
      s = g;
      goal->addState(s);
    }
    pdef->setGoal(goal);
    // Optimising planners stop at their first solution; the simplifier shortens it after.
    auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
    pdef->setOptimizationObjective(objective);
    planner->setProblemDefinition(pdef);
    planner->setup();
  }

  const double budget = options.time_limit * kInstrumentedSlowdown;
  const auto status = planner->solve(ob::timedPlannerTerminationCondition(budget));
  auto seconds = [&] { return std::chrono::duration<double>(Clock::now() - began).count(); };
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    std::ostringstream reason;
    reason << "no plan within " << budget << " s (" << options.planner << ")";
    plan.status = PlanStatus::Timeout;
    plan.reason = reason.str();
    plan.planning_seconds = seconds();
    plan.states_checked = checks;
    return plan;
  }
  og::PathGeometric path(*pdef->getSolutionPath()->as<og::PathGeometric>());
  if (options.simplify) {
    simplifier->reduceVertices(path);
    simplifier->shortcutPath(path);
    simplifier->smoothBSpline(path, 2);
  }

  for (std::size_t i = 0; i < path.getStateCount(); ++i) {
    std::vector<double> reals;
    problem.space->copyToReals(reals, path.getState(i));
    plan.waypoints.push_back(std::move(reals));
  }
  // The accepted path is checked again, segment by segment, at the dense resolution: the
  // simplifier's output is not trusted blindly, nor an approximation the search checked.
  const int bad = final_check ? counted_path_check(*final_check, plan.waypoints, checks)
                              : first_invalid_segment(*si, plan.waypoints);
  if (bad >= 0) {
    plan.waypoints.clear();
    plan.status = PlanStatus::InvalidPath;
    plan.reason = "the planned path failed dense validation at segment " + std::to_string(bad);
    plan.planning_seconds = seconds();
    plan.states_checked = checks;
    return plan;
  }
  plan.status = PlanStatus::Success;
  plan.planning_seconds = seconds();
  plan.states_checked = checks;
  return plan;
}

}  // namespace saycan::sim
