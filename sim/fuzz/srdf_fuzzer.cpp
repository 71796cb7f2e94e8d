// libFuzzer entry for the SRDF reader: any input must either load or be refused with a
// SimError; an SRDF that loads is written out and read back.
#include "sim/error.hpp"
#include "sim/fuzz/fuzz_input_file.hpp"
#include "sim/srdf.hpp"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto srdf = saycan::sim::Srdf::load(saycan::fuzz::input_file(data, size, "robot.srdf"));
    const auto again = saycan::sim::Srdf::parse(srdf.to_xml());
    if (again.disabled.size() != srdf.disabled.size() || again.states.size() != srdf.states.size() ||
        again.digest != srdf.digest) {
      std::abort();
    }
  } catch (const saycan::sim::SimError&) {
  }
  return 0;
}
