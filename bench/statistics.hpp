// The order statistics every benchmark and measuring command reports its timings by.
#pragma once

#include <vector>

namespace saycan::bench {

// Both are 0 for no values.
double median(std::vector<double> values);
// p in [0, 1], interpolated linearly between the two nearest ranks.
double percentile(std::vector<double> values, double p);

}  // namespace saycan::bench
