// A step's score table as the command line prints it: a heading with the chosen skill and its
// outcome, then the best rows aligned, each number with a small bar, the chosen row marked.
//
//   step 1  find a kettle chips: ok, 2.4 s (decided in 18.2 ms)
//        #  skill                   p_LM             V                p_LM × V
//     ▶  1  find a kettle chips     0.612 ██████▏    0.998 █████████▉ 0.611 ██████
//        2  find a jalapeno chips   0.201 ██         0.997 █████████▉ 0.200 ██
#pragma once

#include "planner/run_result.hpp"

#include <cstddef>
#include <string>

namespace saycan::planner {

// `value` in [0, 1] as `width` cells of unicode blocks, in eighths of a cell, padded with spaces.
std::string bar(double value, int width);

// The `top` best rows (every row when 0), under the heading of the combined score for `mode`.
std::string step_text(const StepRecord& step, Mode mode, std::size_t top);

// How many characters a terminal shows for UTF-8 text (one per code point).
std::size_t display_width(const std::string& text);

}  // namespace saycan::planner
