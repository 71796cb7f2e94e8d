// libFuzzer entry for the robot profile reader (the JSON beside the URDF): any input must
// either load or be refused with a SimError. The URDF it names is not read; urdf_fuzzer
// covers that.
#include "sim/error.hpp"
#include "sim/fuzz/fuzz_input_file.hpp"
#include "sim/robot.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)saycan::sim::RobotProfile::load(saycan::fuzz::input_file(data, size, "robot.json"));
  } catch (const saycan::sim::SimError&) {
  }
  return 0;
}
