#include "sim/rectangle_overlap.hpp"

#include <algorithm>
#include <map>

namespace saycan::sim {

std::optional<std::pair<std::size_t, std::size_t>> find_overlap(const std::vector<Rectangle>& rectangles) {
  struct Event {
    double x;
    bool opens;
    std::size_t index;
  };
  std::vector<Event> events;
  events.reserve(2 * rectangles.size());
  for (std::size_t i = 0; i < rectangles.size(); ++i) {
    events.push_back({rectangles[i].min.x(), true, i});
    events.push_back({rectangles[i].max.x(), false, i});
  }
  // At the same x a rectangle ends before another begins: touching is no overlap.
  std::sort(events.begin(), events.end(), [](const Event& a, const Event& b) {
    return a.x != b.x ? a.x < b.x : (a.opens != b.opens ? !a.opens : a.index < b.index);
  });
  // The rectangles the sweep line crosses, by their lower y. Until an overlap is found their
  // y intervals are disjoint, so the one starting last below a new rectangle's top is the
  // only one that can reach into it.
  std::map<double, std::size_t> crossed;
  const auto ordered = [](std::size_t a, std::size_t b) { return std::make_pair(std::min(a, b), std::max(a, b)); };
  for (const Event& e : events) {
    const Rectangle& r = rectangles[e.index];
    if (!e.opens) {
      crossed.erase(r.min.y());
      continue;
    }
    auto above = crossed.lower_bound(r.max.y());
    if (above != crossed.begin()) {
      const std::size_t below = std::prev(above)->second;
      if (rectangles[below].max.y() > r.min.y()) return ordered(below, e.index);
    }
    crossed.emplace(r.min.y(), e.index);
  }
  return std::nullopt;
}

}  // namespace saycan::sim
