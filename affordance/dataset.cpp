#include "affordance/dataset.hpp"

#include "affordance/seeded_random.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <unordered_set>

namespace saycan::affordance {

void Dataset::check_consistent() const {
  const auto n = labels.size();
  auto check = [n](const char* what, Eigen::Index rows) {
    if (rows != n)
      throw std::invalid_argument(std::string("dataset: ") + what + " has " + std::to_string(rows) + " rows, labels " +
                                  std::to_string(n));
  };
  check("states", states.rows());
  check("goals", goals.rows());
  check("durations", durations.size());
  check("goal_ids", static_cast<Eigen::Index>(goal_ids.size()));
  check("state_ids", static_cast<Eigen::Index>(state_ids.size()));
}

Dataset select_rows(const Dataset& data, std::span<const Eigen::Index> rows) {
  data.check_consistent();
  Dataset out;
  const auto n = static_cast<Eigen::Index>(rows.size());
  out.states.resize(n, data.states.cols());
  out.goals.resize(n, data.goals.cols());
  out.labels.resize(n);
  out.durations.resize(n);
  out.goal_ids.resize(rows.size());
  out.state_ids.resize(rows.size());
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index r = rows[static_cast<std::size_t>(i)];
    if (r < 0 || r >= data.size())
      throw std::out_of_range("dataset: row " + std::to_string(r) + " of " + std::to_string(data.size()));
    out.states.row(i) = data.states.row(r);
    out.goals.row(i) = data.goals.row(r);
    out.labels(i) = data.labels(r);
    out.durations(i) = data.durations(r);
    out.goal_ids[static_cast<std::size_t>(i)] = data.goal_ids[static_cast<std::size_t>(r)];
    out.state_ids[static_cast<std::size_t>(i)] = data.state_ids[static_cast<std::size_t>(r)];
  }
  return out;
}

std::pair<Dataset, Dataset> split_by_state(const Dataset& data, double fraction, std::uint64_t seed) {
  data.check_consistent();
  // Distinct ids in order of first appearance, so the split depends on the data and the seed
  // only, not on hashing.
  std::vector<std::int64_t> ids;
  std::unordered_set<std::int64_t> seen;
  for (auto id : data.state_ids)
    if (seen.insert(id).second) ids.push_back(id);
  SeededRandom rng(seed);
  rng.shuffle(ids);
  const auto held = static_cast<std::size_t>(std::clamp(fraction, 0.0, 1.0) * static_cast<double>(ids.size()) + 0.5);
  const std::unordered_set<std::int64_t> second(ids.begin(), ids.begin() + static_cast<std::ptrdiff_t>(held));
  std::vector<Eigen::Index> a, b;
  for (Eigen::Index i = 0; i < data.size(); ++i)
    (second.count(data.state_ids[static_cast<std::size_t>(i)]) ? b : a).push_back(i);
  return {select_rows(data, a), select_rows(data, b)};
}

}  // namespace saycan::affordance
