// libFuzzer entry for the URDF reader: any input must either load or be refused with a
// SimError; a model that loads has the forward kinematics of its neutral pose computed.
#include "sim/error.hpp"
#include "sim/fuzz/fuzz_input_file.hpp"
#include "sim/robot_model.hpp"

#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto model = saycan::sim::RobotModel::from_urdf_file(saycan::fuzz::input_file(data, size, "robot.urdf"));
    std::vector<Eigen::Isometry3d> poses;
    model.link_transforms(model.neutral_positions(), poses);
  } catch (const saycan::sim::SimError&) {
    // Refusing the input is the expected outcome for almost all of them.
  }
  return 0;
}
